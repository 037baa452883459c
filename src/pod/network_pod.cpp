#include "pod/network_pod.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <sys/resource.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <functional>
#include <cmath>

#include "attitude/satellite_catalogue.hpp"
#include "core/error.hpp"
#include "core/parallel.hpp"
#include "frames/earth_rotation.hpp"
#include "io/antex.hpp"
#include "io/ngs_antenna.hpp"
#include "io/blq.hpp"
#include "io/sinex.hpp"
#include "io/sinex_writer.hpp"
#include "pod/ambiguity_resolution.hpp"
#include "pod/arc_inputs.hpp"
#include "pod/network_apriori.hpp"
#include "pod/network_normals.hpp"
#include "pod/network_orbits.hpp"
#include "pod/network_biases.hpp"
#include "pod/network_products.hpp"
#include "pod/ppp_solve.hpp"
#include "pod/ppp_station.hpp"
#include "pod/step_cache.hpp"
#include "pod/step_results.hpp"
#include "pod/station_apriori.hpp"
#include "pod/step_timer.hpp"
#include "time/calendar.hpp"

namespace michi::pod {

namespace {

using detail::NetworkStation;
using detail::StepTimer;
using Clock = std::chrono::steady_clock;

double peakRssMb() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return static_cast<double>(ru.ru_maxrss) / 1024.0;
}


// "2016-044" -> (year, doy).
std::pair<int, int> parseDay(const std::string& day) {
  int y = 0, d = 0;
  if (std::sscanf(day.c_str(), "%d-%d", &y, &d) != 2 || y < 1980 || d < 1 || d > 366)
    throw Error(fmt::format("--day '{}': expected YYYY-DDD", day));
  return {y, d};
}

// The 4-character station of a RINEX file name ("badg0440.16d.Z", "ESBC00DNK_R_...").
std::string stationOfFile(const std::filesystem::path& p) {
  std::string n = p.filename().string().substr(0, 4);
  std::transform(n.begin(), n.end(), n.begin(), [](unsigned char c) { return std::toupper(c); });
  return n;
}

struct Tables {
  io::AntennaCatalogue antennas;
  std::optional<attitude::SatelliteCatalogue> catalogue;
  std::optional<io::SinexData> sinex;
  std::optional<std::map<std::string, io::OceanLoadingCoefficients>> blq;
};

// Reads and preprocesses every station (2 threads); stations that cannot be used are reported
// and left out.
std::vector<NetworkStation> prepareStations(const std::vector<std::vector<std::filesystem::path>>& files,
                                            const PodOptions& opt, const Tables& tables,
                                            const PodInputs& in, const NetworkOrbits& orbits,
                                            const force::EnvironmentProvider& env, PodResult& res,
                                            StepTimer& step) {
  detail::StationTables st{tables.antennas, *tables.catalogue,
                           tables.sinex ? &*tables.sinex : nullptr, in.sinex.string(),
                           tables.blq ? &*tables.blq : nullptr, in.blq.string(), nullptr, {}};
  // The stations the SINEX lacks: an SPP with the --navigation files or the a priori orbits.
  const detail::StationApriori notInSinex(opt.stationsNotInSinex, opt.spp, in.navigation, orbits,
                                          env.timeScales(), *opt.station.from, *opt.station.to);
  st.notInSinex = std::cref(notInSinex);
  std::vector<NetworkStation> all(files.size());
  std::vector<std::string> errors(files.size());
  const PppProgress quiet;
  std::atomic<int> done{0};
  parallelFor(files.size(), opt.threads, [&](std::size_t i) {
    NetworkStation& ns = all[i];
    const detail::Reporter rep{quiet, ns.report};
    try {
      ns.prepared = std::make_unique<detail::PreparedStation>(
          detail::readStation(files[i], opt.station, env.timeScales(), orbits, st, rep));
      detail::setGeometry(env, opt.station, *ns.prepared);
      ns.fiducial = ns.report.aprioriSource == "sinex";
      for (const auto& e : ns.prepared->epochs) {
        const auto k = orbits.grid().index(e.t);
        if (!k) throw Error(fmt::format("epoch off the {} s grid of the arc", orbits.grid().interval_s));
        ns.grid.push_back(*k);
      }
    } catch (const std::exception& e) {
      errors[i] = e.what();
      ns.prepared.reset();
    }
    step.say(fmt::format("  station {} ({}/{}){}", stationOfFile(files[i].front()), ++done, files.size(),
                         errors[i].empty() ? "" : ": left out: " + errors[i]));
  });
  // The same station (4-character marker name) in two files: the first is used.
  std::map<std::string, std::size_t> firstOf;
  for (std::size_t i = 0; i < files.size(); ++i) {
    if (!all[i].prepared) continue;
    const auto [it, inserted] = firstOf.emplace(all[i].name(), i);
    if (inserted) continue;
    errors[i] = fmt::format("station {} is already given by {}", all[i].name(), files[it->second].front().filename().string());
    all[i].prepared.reset();
  }
  std::vector<NetworkStation> out;
  for (std::size_t i = 0; i < files.size(); ++i) {
    if (!all[i].prepared) {
      PodStationResult r;
      r.station.station = stationOfFile(files[i].front());
      r.skip = fmt::format("{}: {}", files[i].front().filename().string(), errors[i]);
      res.stations.push_back(r);
      res.warnings.push_back(fmt::format("station {} left out: {}", r.station.station, r.skip));
      continue;
    }
    out.push_back(std::move(all[i]));
  }
  step.count("stations", static_cast<double>(out.size()));
  step.count("left out", static_cast<double>(files.size() - out.size()));
  return out;
}

// Satellites whose phase observations (all stations) span less than minHours of the arc are
// left out: their initial state and force parameters are not separable by the data (a satellite
// in the a priori that the stations saw for 3 h only, e.g. missing from the next day's truth).
void leaveOutWeakSatellites(double minHours, NetworkOrbits& orbits,
                            const std::vector<NetworkStation>& stations, PodResult& res, StepTimer& step) {
  std::map<std::string, std::pair<time::Epoch, time::Epoch>> span;
  for (const auto& ns : stations) {
    const auto& p = *ns.prepared;
    for (const auto& c : p.cand) {
      const time::Epoch t = p.epochs[c.epoch].t;
      auto [it, fresh] = span.try_emplace(p.sats[c.sat].prn, t, t);
      if (!fresh) it->second = {std::min(it->second.first, t), std::max(it->second.second, t)};
    }
  }
  int n = 0;
  for (auto& [prn, s] : orbits.satellites()) {
    if (!s.skip.empty()) continue;
    const auto it = span.find(prn);
    const double h = it == span.end() ? 0.0 : (it->second.second - it->second.first) / 3600.0;
    if (h >= minHours) continue;
    s.skip = fmt::format("observed over {:.1f} h of the arc only (pod.min_satellite_hours {})", h, minHours);
    res.warnings.push_back(fmt::format("{}: left out: {}", prn, s.skip));
    ++n;
  }
  step.count("satellites left out (short span)", n);
}

// The observation model of every station at the current orbits and clocks (2 threads).
void modelStations(const PodOptions& opt, const NetworkOrbits& orbits,
                   const force::EnvironmentProvider& env, std::vector<NetworkStation>& stations) {
  parallelFor(stations.size(), opt.threads, [&](std::size_t i) {
    detail::PreparedStation& p = *stations[i].prepared;
    const detail::ModelContext ctx = detail::modelContext(opt.station, orbits, env, p);
    detail::modelAll(ctx, detail::ModelData{p.epochs, p.sats, p.cand, p.state}, stations[i].report);
  });
}

// Orbits propagated and every station modelled at the current parameters; returns the wall time.
double relinearise(const PodOptions& opt, NetworkOrbits& orbits, const force::EnvironmentProvider& env,
                   std::vector<NetworkStation>& stations) {
  const auto t0 = Clock::now();
  orbits.propagate(opt.threads);
  modelStations(opt, orbits, env, stations);
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// One solution of the normal equations, recorded as an iteration.
detail::NetworkSolveStats solveRecorded(detail::NetworkNormals& normals, bool withSigmas, PodIteration rec,
                                        PodResult& res, StepTimer& step) {
  const detail::NetworkSolveStats st = normals.solveOnce(withSigmas);
  rec.number = static_cast<int>(res.iterations.size()) + 1;
  rec.sigma0 = st.sigma0;
  rec.maxOrbitCorrection_m = st.maxOrbit_m;
  rec.maxStationCorrection_m = st.maxStation_m;
  rec.parameters = st.parameters;
  rec.observations = st.observations;
  rec.normals_s = st.normals_s;
  rec.solve_s = st.solve_s;
  res.iterations.push_back(rec);
  res.sigma0 = st.sigma0;
  res.observations = st.observations;
  res.parameters = st.parameters;
  res.epochParameters = st.epochParameters;
  step.say(fmt::format("  iteration {}: sigma0 {:.3f}, orbit correction {:.4f} m, station {:.4f} m{} "
                       "(model {:.1f} s, normals {:.1f} s, solve {:.1f} s)",
                       rec.number, st.sigma0, st.maxOrbit_m, st.maxStation_m,
                       rec.rejected ? fmt::format(", {} rejected", rec.rejected) : "", rec.model_s, rec.normals_s,
                       rec.solve_s));
  return st;
}

// The screening of a fixed solution: none (later rounds add integers to a screened solution, and
// their screening rejected 2-8 of 766 656 observations of the 133-station day, each costing a
// whole solution), the rounds until nothing is rejected (the first ambiguity round when it is the
// last), or one round whose rejections the next round's solution takes up (`deferred`: the first
// round when another follows; that saves a whole solution, 20-60 s of the 133-station day).
enum class FixedScreening { none, full, deferred };

// pod.screening_last_fraction: a screening round whose rejections are a negligible tail of the
// last solution's observations is solved once more and is the last.
bool negligibleTail(const PodOptions& opt, std::size_t rejected, std::size_t observations) {
  return static_cast<double>(rejected) <= opt.screeningLastFraction * static_cast<double>(observations);
}

// The fixed solution and its screening, from the current linearisation. Returns true where the
// model is current (at the last solution); *pending is set where a deferred screening rejected
// observations that no solution has left out yet.
bool solveFixed(const PodOptions& opt, NetworkOrbits& orbits, const force::EnvironmentProvider& env,
                std::vector<NetworkStation>& stations, detail::NetworkNormals& normals, PodResult& res,
                StepTimer& step, FixedScreening screen, bool* pending = nullptr) {
  const int rounds = screen == FixedScreening::none ? 0 : opt.station.maxScreeningRounds;
  std::size_t observations = 0;  // of the last solution
  bool last = false;
  for (int round = 0; round <= rounds; ++round) {
    PodIteration rec;
    if (round > 0) {
      rec.model_s = relinearise(opt, orbits, env, stations);
      for (auto& s : stations) rec.rejected += detail::screenOnce(opt.station, s.prepared->cand);
      if (rec.rejected == 0) return true;
      if (screen == FixedScreening::deferred) {
        step.say(fmt::format("  screening: {} rejected, left out from the next round's solution", rec.rejected));
        if (pending) *pending = true;
        return true;
      }
      last = negligibleTail(opt, rec.rejected, observations);
    }
    observations = solveRecorded(normals, true, rec, res, step).observations;
    if (last) break;  // a negligible tail solved: the last round (as in iterate)
  }
  return false;
}

void sayFixing(const PodOptions& opt, int round, const PodAmbiguityReport& a, StepTimer& step) {
  step.say(fmt::format("  ambiguities (round {}): {} arcs >= {:.0f} min, wide-lane fixed {}, narrow-lane fixed {} ({} conditions, "
                       "float scatter {:.3f} cycle, {:.3f} in the middle 24 h){}",
                       round, a.arcs, opt.ambiguity.minArc_s / 60.0, a.wideLaneFixed, a.narrowLaneFixed, a.constraints,
                       a.narrowLaneScatter_cycles, a.narrowLaneCoreScatter_cycles,
                       a.truthArcs >= 0 ? fmt::format(", wrong vs truth: wide-lane {}, narrow-lane {}",
                                                      a.wideLaneWrong, a.narrowLaneWrong) : ""));
}

// pod.ar_rounds rounds: each resolves the ambiguities on the solution of the round before (the
// first on the converged float solution), its integers as conditions in the same normal
// equations, then the fixed solution and its screening. A later round fixes what the better
// orbits of the fixed solution make tell apart; it is kept only where it fixes more.
// Returns true where the model is current at the end (as solveFixed).
bool fixedIterations(const PodOptions& opt, NetworkOrbits& orbits, const force::EnvironmentProvider& env,
                     std::vector<NetworkStation>& stations, detail::NetworkNormals& normals,
                     PodResult& res, StepTimer& step) {
  detail::AmbiguityFixing fx = detail::resolveAmbiguities(opt, stations, env.timeScales());
  sayFixing(opt, 1, fx.report, step);
  double seconds = fx.report.seconds;
  int kept = 1;
  bool current = false;
  for (int round = 1;; ++round) {
    res.ambiguity = fx.report;
    normals.setAmbiguityConstraints(fx.constraints, opt.ambiguity.constraintSigma_m);
    // Later rounds build on this round's integers: only where the float solution was strong
    // enough (40 simulated stations at 10 min, scatter 0.155: wrong fixes 2 -> 24 -> 50 over
    // 4 rounds; 50 stations at 5 min, 0.106-0.12: none in 4 rounds). Judged on the middle 24 h:
    // the ends of a 30 h arc are weak in any network (67 stations from 30 s files, 2019-104:
    // 0.140 in all, 0.11 in the middle).
    const bool later = round < opt.ambiguity.rounds &&
                       !(round == 1 && fx.report.narrowLaneCoreScatter_cycles > opt.ambiguity.laterRoundsMaxScatter_cycles);
    bool pending = false;
    current = solveFixed(opt, orbits, env, stations, normals, res, step,
                         round > 1 ? FixedScreening::none : later ? FixedScreening::deferred : FixedScreening::full,
                         &pending);
    if (!later) break;
    if (!current) relinearise(opt, orbits, env, stations);
    current = true;
    detail::AmbiguityFixing next = detail::resolveAmbiguities(opt, stations, env.timeScales(), &fx);
    sayFixing(opt, round + 1, next.report, step);
    seconds += next.report.seconds;
    if (next.report.narrowLaneFixed <= fx.report.narrowLaneFixed) {  // the solution stands,
      if (pending)  // solved again without the observations its screening rejected
        current = solveFixed(opt, orbits, env, stations, normals, res, step, FixedScreening::full);
      break;
    }
    // A round that adds fewer than 2 % of the arcs is solved, and is the last.
    const bool last = next.report.narrowLaneFixed - fx.report.narrowLaneFixed < next.report.arcs / 50;
    fx = std::move(next);
    kept = round + 1;
    if (last) {
      res.ambiguity = fx.report;
      normals.setAmbiguityConstraints(fx.constraints, opt.ambiguity.constraintSigma_m);
      current = solveFixed(opt, orbits, env, stations, normals, res, step, FixedScreening::none);
      break;
    }
  }
  res.ambiguity.seconds = seconds;
  res.ambiguity.rounds = kept;
  step.count("wide-lane fixed", static_cast<double>(res.ambiguity.wideLaneFixed));
  step.count("narrow-lane fixed", static_cast<double>(res.ambiguity.narrowLaneFixed));
  return current;
}

// Gauss-Newton iterations until the corrections are below convergence_m, then screening rounds
// (PPP's per-station rule on the converged linearisation) until none is rejected.
// Returns the joint covariance of the station coordinates of the last solution.
Eigen::MatrixXd iterate(const PodOptions& opt, NetworkOrbits& orbits, const force::EnvironmentProvider& env,
                        std::vector<NetworkStation>& stations, PodResult& res, StepTimer& step) {
  detail::NetworkNormals normals(opt, stations, orbits);
  bool converged = false, current = false;  // current: the model at the last solution
  int rounds = 0;
  std::size_t observations = 0;  // of the last solution
  for (int it = 1; it <= opt.maxIterations + opt.station.maxScreeningRounds; ++it) {
    PodIteration rec;
    rec.model_s = relinearise(opt, orbits, env, stations);
    rec.number = it;
    std::size_t splits = 0;
    if (converged) {
      for (auto& s : stations) {
        detail::PreparedStation& p = *s.prepared;
        // A station with a split is screened after the next solution (its residuals still
        // hold the step).
        const std::size_t n = detail::splitArcsAtPhaseSteps(p.cand, p.state, &p.arcs);
        splits += n;
        if (n == 0) rec.rejected += detail::screenOnce(opt.station, p.cand);
      }
      if (splits) step.say(fmt::format("  {} arcs split at a phase step (undetected cycle slips)", splits));
      res.arcSplits += splits;
      rec.rejected += splits;
      if (rec.rejected == 0) {
        current = true;
        break;
      }
      ++rounds;
    }
    // A round that rejects a negligible tail is solved and is the last (the WUM campaign's 30 h
    // arcs of 67 stations rejected 121, 22, 6, 3, 2, 2 of 535 000: a whole solution each).
    const bool last = converged && splits == 0 && negligibleTail(opt, rec.rejected, observations);
    const detail::NetworkSolveStats st = solveRecorded(normals, converged, rec, res, step);
    observations = st.observations;
    if (last) break;
    if (!converged && (std::max(st.maxOrbit_m, st.maxStation_m) < opt.convergence_m ||
                       it >= opt.maxIterations))
      converged = true;
  }
  if (opt.ambiguity.mode == "fixed") {
    if (!current) relinearise(opt, orbits, env, stations);
    current = fixedIterations(opt, orbits, env, stations, normals, res, step);
  }
  // The final linearisation (corrections applied) for the residuals and products, unless the
  // model already is at the last solution (its screening round rejected nothing).
  if (!current) relinearise(opt, orbits, env, stations);
  step.count("iterations", static_cast<double>(res.iterations.size()));
  step.count("screening rounds", rounds);
  step.count("observations", static_cast<double>(res.observations));
  step.count("parameters", static_cast<double>(res.parameters));
  res.eop = normals.eop();
  return normals.stationCovariance();
}

// Per-station and per-satellite statistics of the final residuals.
void statistics(const PodOptions& opt, const NetworkOrbits& orbits,
                std::vector<NetworkStation>& stations, PodResult& res) {
  std::map<std::string, std::array<double, 4>> bySat;  // sum p2, n p, sum c2, n c
  double p2 = 0, c2 = 0;
  std::size_t np = 0, nc = 0;
  for (auto& s : stations) {
    detail::PreparedStation& p = *s.prepared;
    PppResult& r = s.report;
    detail::stationStatistics(opt.station, p.sats, p.cand, p.epochs, r);
    r.position_m = p.state.position;
    r.geodetic = frames::ecefToGeodetic(p.state.position);
    r.differenceEnu_m = frames::ecefToEnu(r.geodetic, p.state.position - p.apriori);
    r.isb_m = p.state.isb_m;
    r.ztd.clear();
    for (std::size_t b = 0; b < p.state.zwd_m.size(); ++b) {
      PppZtd z;
      z.start = z.end = p.epochs.front().t + static_cast<double>(b) * opt.station.ztdInterval_s;
      z.wet_m = p.state.zwd_m[b];
      z.value_m = p.zhd + z.wet_m;
      r.ztd.push_back(z);
    }
    for (const auto& c : p.cand) {
      if (!c.modelled) continue;
      auto& a = bySat[p.sats[c.sat].prn];
      if (c.phaseUsed) { a[0] += c.lPhase * c.lPhase; a[1] += 1; p2 += c.lPhase * c.lPhase; ++np; }
      if (c.codeUsed) { a[2] += c.lCode * c.lCode; a[3] += 1; c2 += c.lCode * c.lCode; ++nc; }
    }
    PodStationResult out;
    out.used = true;
    out.fiducial = s.fiducial;
    out.station = r;
    out.station.residuals.clear();
    res.stations.push_back(std::move(out));
  }
  res.phaseRms_m = np ? std::sqrt(p2 / static_cast<double>(np)) : 0.0;
  res.codeRms_m = nc ? std::sqrt(c2 / static_cast<double>(nc)) : 0.0;
  for (const auto& [prn, s] : orbits.satellites()) {
    PodSatelliteResult r;
    r.prn = prn;
    r.block = s.dynamics.info.block;
    r.skip = s.skip;
    r.aprioriFitRms_m = s.aprioriFit.rms3d_m;
    if (const auto it = bySat.find(prn); it != bySat.end() && s.skip.empty()) {
      const auto& a = it->second;
      r.used = a[1] > 0;
      r.observations = static_cast<std::size_t>(a[1]);
      r.phaseRms_m = a[1] > 0 ? std::sqrt(a[0] / a[1]) : 0.0;
      r.codeRms_m = a[3] > 0 ? std::sqrt(a[2] / a[3]) : 0.0;
      if (!s.aprioriFit.trajectory.segments().empty())
        r.x0Sigma_m = s.x0Sigma.head<3>().norm();
      r.x0Correction_m = (s.x0.position - s.aprioriFit.trajectory.at(s.x0.epoch, false).position).norm();
      double la2 = 0.0;
      for (const OrbitSample& o : s.longArcSamples) la2 += (o.position - s.trajectory.at(o.epoch, false).position).squaredNorm();
      r.longArcSamples = s.longArcSamples.size();
      r.longArcRms_m = r.longArcSamples ? std::sqrt(la2 / static_cast<double>(r.longArcSamples)) : 0.0;
      for (std::size_t j = 0; j < s.estimated.size(); ++j) {
        const auto& fp = s.dynamics.forces.parameter(static_cast<Eigen::Index>(s.estimated[j]));
        r.forceParameters[fp.name] = fp.value;
      }
    } else if (r.skip.empty()) {
      r.skip = "no observation";
    }
    res.satellites.push_back(r);
  }
}

}  // namespace

PodOptions PodOptions::fromConfig(const Config& root) {
  PodOptions o;
  o.station = PppOptions::fromConfig(root);
  const Config p = root.section("pod");
  o.station.interval_s = p.getDouble("interval_s");
  o.station.elevationMask_deg = p.getDouble("elevation_mask_deg");
  o.station.codeSigma_m = p.getDouble("code_sigma_m");
  o.station.phaseSigma_m = p.getDouble("phase_sigma_m");
  o.station.systems = p.getString("systems");
  o.station.maxScreeningRounds = static_cast<int>(p.getInt("max_screening_rounds"));
  o.screeningLastFraction = p.getDouble("screening_last_fraction");
  if (o.screeningLastFraction < 0 || o.screeningLastFraction >= 1)
    throw Error(fmt::format("pod.screening_last_fraction {}: expected 0 <= f < 1", o.screeningLastFraction));
  o.arc_h = p.getDouble("arc_h");
  o.srpGps = p.getString("srp_gps");
  o.srpQzss = p.getString("srp_qzss");
  o.parameterSigmas = p.getStrings("parameter_sigmas");
  o.forceApriori = p.getChoice("force_apriori", {"model", "fit"});
  o.longArc_h = p.getDouble("long_arc_h");
  o.longArcSigma_m = p.getDouble("long_arc_sigma_m");
  if (o.longArc_h < 0 || o.longArc_h > 36 || !(o.longArcSigma_m > 0))
    throw Error(fmt::format("pod.long_arc_h {} / pod.long_arc_sigma_m {}: expected 0 <= hours <= 36 and sigma > 0",
                            o.longArc_h, o.longArcSigma_m));
  o.estimateEop = p.getBool("estimate_eop");
  o.eopContinuitySigma_mas = p.getDouble("eop_continuity_sigma_mas");
  if (o.eopContinuitySigma_mas < 0)
    throw Error(fmt::format("pod.eop_continuity_sigma_mas {}: expected >= 0 (0: off)", o.eopContinuitySigma_mas));
  o.datum = p.getChoice("datum", {"nnr", "nnt+nnr", "fiducial"});
  o.datumSigma_m = p.getDouble("datum_sigma_m");
  o.looseSigma_m = p.getDouble("loose_sigma_m");
  o.stationsNotInSinex = p.getChoice("stations_not_in_sinex", {"spp", "header", "leave_out"});
  o.spp = SppOptions::fromConfig(root);
  o.spp.interval_s = o.station.interval_s;
  o.spp.systems = o.station.systems;
  o.convergence_m = p.getDouble("convergence_m");
  o.maxIterations = static_cast<int>(p.getInt("max_iterations"));
  o.minSatelliteHours = p.getDouble("min_satellite_hours");
  o.threads = static_cast<int>(p.getInt("threads"));
  o.centre = p.getString("centre");
  o.project = p.getString("project");
  o.solution = p.getString("solution");
  o.stepCache = p.getBool("step_cache");
  o.ambiguity.mode = p.getChoice("ambiguities", {"float", "fixed"});
  o.ambiguity.minArc_s = p.getDouble("ar_min_arc_s");
  o.ambiguity.wlMaxFraction = p.getDouble("ar_wl_max_fraction");
  o.ambiguity.wlMaxSigma_cycles = p.getDouble("ar_wl_max_sigma_cycles");
  o.ambiguity.ratio = p.getDouble("ar_ratio");
  o.ambiguity.successRate = p.getDouble("ar_success_rate");
  o.ambiguity.nlMaxScatter_cycles = p.getDouble("ar_nl_max_scatter_cycles");
  o.ambiguity.rounds = static_cast<int>(p.getInt("ar_rounds"));
  o.ambiguity.laterRoundsMaxScatter_cycles = p.getDouble("ar_rounds_max_scatter_cycles");
  o.ambiguity.scatterCalibration = p.getChoice("ar_scatter_calibration", {"network", "time_satellite"});
  if (o.ambiguity.rounds < 1) throw Error("pod.ar_rounds must be at least 1");
  o.ambiguity.constraintSigma_m = p.getDouble("ar_constraint_sigma_m");
  o.ambiguity.truth = p.getString("ar_truth");
  if (o.centre.size() != 3 || o.project.size() != 3 || o.solution.size() != 3)
    throw Error("pod.centre, pod.project and pod.solution must have 3 characters each (IGS long names)");
  return o;
}

PodResult runPod(const PodInputs& in, const PodOptions& opt, const Config& config,
                 const std::filesystem::path& dataDir, const force::EnvironmentProvider& env,
                 const PodProgress& progress) {
  PodResult res;
  res.day = in.day;
  const auto [year, doy] = parseDay(in.day);
  const auto& scales = env.timeScales();
  if (opt.arc_h < 24.0 || opt.arc_h > 48.0) throw Error(fmt::format("pod.arc_h {}: expected 24 .. 48 h (3+24+3: 30)", opt.arc_h));
  if (in.observations.empty()) throw Error("pod: no observation files");
  const time::Epoch dayStart = scales.fromYearDoy(year, doy, 0.0, time::TimeScale::GPST);
  // The arc the files cover (pod/arc_inputs.hpp): 24 h, or 3+24+3 h with the neighbour days.
  const ArcSelection arc = selectArcFiles(in.observations, dayStart, opt.arc_h, opt.station.interval_s, scales);
  EpochGrid grid;
  grid.t0 = arc.start;
  grid.interval_s = opt.station.interval_s;
  grid.count = static_cast<std::size_t>(std::llround((arc.end - arc.start) / grid.interval_s));
  res.start = grid.t0;
  res.end = grid.at(grid.count - 1);
  res.arc_h = arc.hours();
  res.longArc_h = opt.longArc_h;
  res.longArcSigma_m = opt.longArcSigma_m;
  PodOptions o = opt;
  o.station.from = arc.start;
  o.station.to = arc.end;
  o.station.preprocessWindowOnly = false;
  if (in.previousEop && in.previousEop->estimated && o.estimateEop && o.eopContinuitySigma_mas > 0)
    res.eopJoin = o.eopJoin = EopJoin::of(*in.previousEop, dayStart, o.eopContinuitySigma_mas);
  orbit::PropagationOptions prop;
  prop.rtol = config.section("fit").getDouble("rtol");
  NetworkOrbits orbits(grid, env, prop);
  orbits.setLongArc(o.longArc_h * 3600.0, dayStart);
  Tables tables;
  std::vector<std::vector<std::filesystem::path>> files;
  {
    StepTimer step(res, "inputs", progress);
    if (in.apriori.empty()) throw Error("pod: no a priori orbits (--apriori SP3 or RINEX navigation files)");
    for (const auto& [sta, f] : arc.stations) files.push_back(f);
    res.warnings.insert(res.warnings.end(), arc.warnings.begin(), arc.warnings.end());
    step.count("arc hours", res.arc_h);
    for (const auto& f : in.antennas) tables.antennas.add(io::readAntennaFile(f));
    tables.catalogue = attitude::SatelliteCatalogue::fromFile(attitude::SatelliteCatalogue::defaultPath(), scales);
    if (!in.sinex.empty()) tables.sinex = io::readSinex(in.sinex);
    if (!in.blq.empty()) tables.blq = io::readBlq(in.blq);
    std::size_t nfiles = 0;
    for (const auto& f : files) nfiles += f.size();
    step.count("observation files", static_cast<double>(nfiles));
    step.count("antennas", static_cast<double>(tables.antennas.size()));
  }
  // Saved steps (OUT/steps) and the temporaries a killed run left (OUT, OUT/products).
  removeStaleTemporaries(in.out);
  removeStaleTemporaries(in.out / "products");
  const StepCache cache(in.out / "steps", opt.stepCache);
  const StepKey aprioriKey = detail::aprioriKey(in, o);
  {
    StepTimer step(res, "a priori orbits", progress);
    if (const auto saved = cache.load("apriori_orbits", aprioriKey)) {
      const DynamicsFactory factory(DynamicsOptions::fromConfig(config, dataDir), dataDir, env);
      detail::restoreAprioriOrbits(*saved, factory, o, orbits, res.warnings);
      step.cached();
    } else {
      const std::size_t w0 = res.warnings.size();
      detail::aprioriOrbits(in, o, config, dataDir, env, tables.antennas, orbits, res, step);
      cache.save("apriori_orbits", aprioriKey,
                 detail::saveAprioriOrbits(orbits, {res.warnings.begin() + static_cast<std::ptrdiff_t>(w0), res.warnings.end()}));
    }
  }
  std::vector<NetworkStation> stations;
  {
    StepTimer step(res, "preprocessing", progress);
    stations = prepareStations(files, o, tables, in, orbits, env, res, step);
    if (stations.empty()) throw Error("pod: no usable station");
    leaveOutWeakSatellites(o.minSatelliteHours, orbits, stations, res, step);
  }
  Eigen::MatrixXd stationCov;
  {
    StepTimer step(res, "iterations", progress);
    std::vector<std::filesystem::path> all;
    for (const auto& station : files) all.insert(all.end(), station.begin(), station.end());
    const StepKey key = detail::solutionKey(aprioriKey, all, in);
    const auto saved = cache.load("solution", key);
    if (saved && detail::restoreSolution(*saved, orbits, stations, res, stationCov)) {
      step.cached();
      orbits.propagate(o.threads);  // the final linearisation, as after the iterations
      modelStations(o, orbits, env, stations);
    } else {
      stationCov = iterate(o, orbits, env, stations, res, step);
      cache.save("solution", key, detail::saveSolution(orbits, stations, res, stationCov));
    }
  }
  {
    StepTimer step(res, "products", progress);
    statistics(o, orbits, stations, res);
    res.orbits = detail::orbitProduct(o, orbits, env, res, dayStart, dayStart + 86400.0);
    res.clocks = detail::clockProduct(o, orbits, stations, dayStart, dayStart + 86400.0);
    // Written into a staging folder that replaces products/ whole (no half-written product).
    const std::filesystem::path dir = in.out / "products";
    StagedFolder staged(dir);
    // The sampling code of the long name: "05M", "30S" (IGS guidelines).
    const int iv = static_cast<int>(std::lround(grid.interval_s));
    const std::string smp = iv % 60 == 0 ? fmt::format("{:02d}M", iv / 60) : fmt::format("{:02d}S", iv);
    res.sp3File = dir / detail::productName(o, year, doy, smp, "ORB", "SP3");
    res.clockFile = dir / detail::productName(o, year, doy, smp, "CLK", "CLK");
    res.sinexFile = dir / detail::productName(o, year, doy, "01D", "SOL", "SNX");
    res.erpFile = dir / detail::productName(o, year, doy, "01D", "ERP", "ERP");
    const auto staging = [&](const std::filesystem::path& f) { return staged.staging() / f.filename(); };
    io::writeSp3(staging(res.sp3File), res.orbits, scales);
    io::writeRinexClock(staging(res.clockFile), res.clocks, scales, 3.04);
    io::writeSinex(staging(res.sinexFile), detail::sinexProduct(o, stations, stationCov, res, res.end));
    if (o.ambiguity.mode == "fixed" && res.ambiguity.narrowLaneFixed > 0) {
      // The satellites' code and phase OSBs for PPP-AR with these clocks (pod/network_biases.hpp);
      // without a narrow-lane fix their narrow-lane biases rest on nothing: not written.
      res.biasFile = dir / detail::productName(o, year, doy, "01D", "OSB", "BIA");
      io::writeBiasSinex(staging(res.biasFile),
                         detail::phaseBiasProduct(o, res.ambiguity, *tables.catalogue, scales, dayStart, res.end));
    }
    io::writeIgsErp(staging(res.erpFile), erpProduct(res.eop, env, static_cast<int>(stations.size()),
                                                     static_cast<int>(res.orbits.header.satellites.size()),
                                                     o.centre));
    if (arc.start < dayStart || dayStart + 86400.0 < arc.end) {
      // The whole arc, for overlaps with the neighbour days' arcs (IGS long name of its start
      // and length, e.g. MIC0OPSFIN_20201762100_30H_05M_ORB.SP3).
      const time::CivilTime c0 = scales.toCivil(arc.start, time::TimeScale::GPST);
      const std::string name = fmt::format("{}0{}{}_{:04d}{:03d}{:02d}{:02d}_{:02d}H_{}_ORB.SP3", o.centre, o.project,
                                           o.solution, c0.year, time::dayOfYear(c0.year, c0.month, c0.day),
                                           c0.hour, c0.minute, static_cast<int>(std::lround(res.arc_h)), smp);
      res.arcSp3File = dir / "arc" / name;
      res.arcOrbits = detail::orbitProduct(o, orbits, env, res, arc.start, arc.end);
      std::filesystem::create_directories(staged.staging() / "arc");
      io::writeSp3(staged.staging() / "arc" / name, res.arcOrbits, scales);
    } else {
      res.arcOrbits = res.orbits;
    }
    staged.commit();
    step.count("satellites", static_cast<double>(res.orbits.header.satellites.size()));
  }
  res.peakRss_MB = peakRssMb();
  for (const auto& w : res.warnings) spdlog::warn("pod: {}", w);
  return res;
}

}  // namespace michi::pod
