#include "pod/ppp.hpp"

#include <Eigen/Geometry>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "attitude/attitude_law.hpp"
#include "attitude/satellite_catalogue.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "io/antex.hpp"
#include "io/bias_sinex.hpp"
#include "io/blq.hpp"
#include "io/ngs_antenna.hpp"
#include "io/rinex_obs.hpp"
#include "io/sinex.hpp"
#include "obs/antenna_correction.hpp"
#include "obs/gnss_signals.hpp"
#include "obs/observable_biases.hpp"
#include "obs/precise_ephemeris.hpp"
#include "obs/preprocessing.hpp"
#include "obs/station_displacement.hpp"
#include "obs/troposphere.hpp"
#include "pod/ppp_ambiguity.hpp"
#include "pod/ppp_model.hpp"
#include "pod/ppp_solve.hpp"
#include "pod/ppp_station.hpp"

namespace michi::pod {

namespace {

using detail::Candidate;
using detail::EpochGeometry;
using detail::Reporter;
using detail::Satellite;
using detail::State;

constexpr double kDeg = M_PI / 180.0;

std::string isoGpst(const time::TimeScales& s, const time::Epoch& e) {
  return s.iso(e, time::TimeScale::GPST, 0);
}

// Gauss-Newton iterations, then the screening rounds on the converged linearisation, and the
// final solution with the covariance and ZTD sigmas (corrections ~0 then) and its residuals.
void iterateAndScreen(const detail::ModelContext& mctx, const detail::ModelData& md,
                      const detail::SolveContext& sctx, const Reporter& rep,
                      const detail::FixedAmbiguities* fixed = nullptr) {
  const PppOptions& opt = mctx.opt;
  PppResult& res = rep.res;
  bool converged = false;
  int rounds = 0;
  const int maxLoops = opt.maxIterations + opt.maxScreeningRounds;
  for (int loop = 0; loop < maxLoops; ++loop) {
    detail::modelAll(mctx, md, res);
    if (converged) {
      const std::size_t rejectedNow = detail::screenOnce(opt, md.cand);
      if (rejectedNow == 0) break;
      ++rounds;
      rep.say(fmt::format("screening round {}: {} rejected", rounds, rejectedNow));
    }
    const double d = detail::solveOnce(sctx, md.sats, md.cand, md.st, false, res, fixed);
    ++res.iterations;
    rep.say(fmt::format("iteration {}: position correction {:.4f} m, sigma0 {:.3f}", res.iterations, d, res.sigma0));
    if (d < opt.convergence_m || res.iterations >= opt.maxIterations) converged = true;
  }
  res.screeningRounds = rounds;
  // Covariance and ZTD sigmas at the final linearisation (corrections ~0 now).
  detail::solveOnce(sctx, md.sats, md.cand, md.st, true, res, fixed);
  detail::modelAll(mctx, md, res);
}

// The estimated position (kinematic: the per-epoch positions and their mean), its geodetic
// coordinates, the difference to the a priori and the ENU sigmas.
void finalPosition(const PppOptions& opt, const std::vector<EpochGeometry>& epochs,
                   const Eigen::Vector3d& apriori, State& st, PppResult& res) {
  if (opt.kinematic) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    std::size_t n = 0;
    for (std::size_t e = 0; e < epochs.size(); ++e) {
      if (!st.clockSet[e]) continue;
      res.kinematicPositions.push_back({epochs[e].t, st.position + st.epochOffset[e]});
      sum += st.position + st.epochOffset[e];
      ++n;
    }
    if (n) st.position = sum / static_cast<double>(n);
  }
  res.position_m = st.position;
  res.geodetic = frames::ecefToGeodetic(st.position);
  res.differenceEnu_m = frames::ecefToEnu(res.geodetic, st.position - apriori);
  const Eigen::Matrix3d r = frames::ecefToEnuRotation(res.geodetic);
  res.sigmaEnu_m = (r * res.covariance * r.transpose()).diagonal().cwiseMax(0.0).cwiseSqrt();
}

// The float solution's position (a copy: the fixed solution continues from the state) into
// res.ar, then the ambiguity resolution and, with integers fixed, the solution again with them
// as conditions (the same iterations and screening).
void fixAmbiguities(const detail::ModelContext& mctx, const detail::ModelData& md, const detail::SolveContext& sctx,
                    const detail::PreparedStation& station, const Reporter& rep) {
  PppResult& res = rep.res;
  const PppOptions& opt = mctx.opt;
  PppResult fl;
  fl.covariance = res.covariance;
  State sf = md.st;
  finalPosition(opt, md.epochs, station.apriori, sf, fl);
  rep.say("ambiguity resolution");
  detail::PppAmbiguityFixing fix = detail::resolvePppAmbiguities(opt.ar, sctx, station);
  res.ar = std::move(fix.report);
  for (const auto& w : res.ar.warnings) rep.warn(w);
  res.ar.floatPosition_m = fl.position_m;
  res.ar.floatSigmaEnu_m = fl.sigmaEnu_m;
  res.ar.floatDifferenceEnu_m = fl.differenceEnu_m;
  res.ar.floatKinematic = std::move(fl.kinematicPositions);
  double p2 = 0.0;
  std::size_t np = 0;
  for (const auto& c : md.cand)
    if (c.modelled && c.phaseUsed) {
      p2 += c.lPhase * c.lPhase;
      ++np;
    }
  res.ar.floatPhaseRms_m = np ? std::sqrt(p2 / static_cast<double>(np)) : 0.0;
  rep.say(fmt::format("wide-lane {} / narrow-lane {} of {} ambiguities fixed ({} candidates), ratio {:.1f}",
                      res.ar.wideLaneFixed, res.ar.narrowLaneFixed, res.ar.ambiguities, res.ar.integerArcs,
                      res.ar.ratio));
  if (fix.fixed.conditions.empty()) return;
  // The fixed solution gets its own iteration budget.
  const int floatIterations = res.iterations, floatRounds = res.screeningRounds;
  res.iterations = 0;
  iterateAndScreen(mctx, md, sctx, rep, &fix.fixed);
  res.iterations += floatIterations;
  res.screeningRounds += floatRounds;
}

// Time to first fix: the PPP of growing windows [first, first + k step] until one has
// ttffMinFixed narrow-lane fixes (the batch analogue of a filter's first fix).
std::optional<double> timeToFirstFix(const PppInputs& in, const PppOptions& opt, const time::TimeScales& scales,
                                     const EnvironmentFactory& environment, const PppResult& full,
                                     const PppProgress& progress) {
  const double span = full.last - full.first;
  // The windows repeat the full run's warnings: errors only meanwhile.
  struct QuietLog {
    spdlog::level::level_enum level = spdlog::get_level();
    QuietLog() { spdlog::set_level(std::max(level, spdlog::level::err)); }
    ~QuietLog() { spdlog::set_level(level); }
  } quiet;
  for (double w = opt.ar.ttffStep_s; w < span; w += opt.ar.ttffStep_s) {
    PppOptions o = opt;
    o.from = full.first;
    o.to = full.first + (w + 1.0);
    o.ar.ttffStep_s = 0.0;
    if (progress) progress(fmt::format("time to first fix: window of {:.0f} s", w));
    try {
      const PppResult r = runPpp(in, o, scales, environment, {});
      if (r.ar.narrowLaneFixed >= static_cast<std::size_t>(opt.ar.ttffMinFixed)) return r.last - r.first;
    } catch (const Error&) {
      // Too short a window for a solution: the next.
    }
  }
  if (full.ar.narrowLaneFixed >= static_cast<std::size_t>(opt.ar.ttffMinFixed)) return span;
  return std::nullopt;
}

}  // namespace

PppOptions PppOptions::fromConfig(const Config& root) {
  const Config p = root.section("ppp");
  PppOptions o;
  o.kinematic = p.getChoice("mode", {"static", "kinematic"}) == "kinematic";
  o.interval_s = p.getDouble("interval_s");
  o.elevationMask_deg = p.getDouble("elevation_mask_deg");
  o.codeSigma_m = p.getDouble("code_sigma_m");
  o.phaseSigma_m = p.getDouble("phase_sigma_m");
  o.ztdInterval_s = p.getDouble("ztd_interval_h") * 3600.0;
  o.gradientInterval_s = p.getDouble("gradient_interval_h") * 3600.0;
  o.gradientSigma_m = p.getDouble("gradient_sigma_m");
  o.maxIterations = static_cast<int>(p.getInt("max_iterations"));
  o.outlierFactor = p.getDouble("outlier_factor");
  o.systems = p.getString("systems");
  o.ztdModel = p.getChoice("ztd_model", {"constant", "linear"});
  o.weighting = p.getChoice("weighting", {"sin2", "rtklib"});
  o.maxGap_s = p.getDouble("max_gap_s");
  o.minArcEpochs = static_cast<int>(p.getInt("min_arc_epochs"));
  o.ar.enabled = p.getChoice("ambiguities", {"float", "fixed"}) == "fixed";
  o.ar.minArc_s = p.getDouble("ar_min_arc_s");
  o.ar.wlMaxFraction = p.getDouble("ar_wl_max_fraction");
  o.ar.wlMaxSigma_cycles = p.getDouble("ar_wl_max_sigma_cycles");
  o.ar.ratio = p.getDouble("ar_ratio");
  o.ar.successRate = p.getDouble("ar_success_rate");
  o.ar.nlMaxScatter_cycles = p.getDouble("ar_nl_max_scatter_cycles");
  o.ar.constraintSigma_m = p.getDouble("ar_constraint_sigma_m");
  o.ar.ttffStep_s = p.getDouble("ar_ttff_step_s");
  o.ar.ttffMinFixed = static_cast<int>(p.getInt("ar_ttff_min_fixed"));
  return o;
}

PppResult runPpp(const PppInputs& in, const PppOptions& opt, const force::EnvironmentProvider& env,
                 const PppProgress& progress) {
  // Non-owning: the caller keeps env alive for the call.
  const std::shared_ptr<const force::EnvironmentProvider> p(&env, [](const force::EnvironmentProvider*) {});
  return runPpp(in, opt, env.timeScales(), [p](const time::Epoch&, const time::Epoch&) { return p; },
                progress);
}

PppResult runPpp(const PppInputs& in, const PppOptions& opt, const time::TimeScales& scales,
                 const EnvironmentFactory& environment, const PppProgress& progress) {
  PppResult res;
  res.kinematic = opt.kinematic;
  const Reporter rep{progress, res};

  // --- products and tables --------------------------------------------------------------
  rep.say("reading orbits and clocks");
  const obs::PreciseEphemeris eph(in.sp3, in.clocks, scales);
  io::AntennaCatalogue antennas;
  for (const auto& f : in.antennas) antennas.add(io::readAntennaFile(f));
  const auto catalogue = attitude::SatelliteCatalogue::fromFile(
      opt.satelliteCatalogue.empty() ? attitude::SatelliteCatalogue::defaultPath()
                                     : opt.satelliteCatalogue,
      scales);
  std::optional<io::SinexData> sinex;
  if (!in.sinex.empty()) sinex = io::readSinex(in.sinex);
  std::optional<std::map<std::string, io::OceanLoadingCoefficients>> blq;
  if (!in.blq.empty()) blq = io::readBlq(in.blq);
  obs::ObservableBiases biases;
  for (const auto& f : in.biases) biases.add(io::readBiasSinex(f), f.filename().string(), scales);
  if (opt.ar.enabled && in.biases.empty())
    throw Error("ppp: ambiguity resolution (--ar, ppp.ambiguities: fixed) needs the satellite OSBs (--bia)");
  const detail::StationTables tables{antennas,
                                     catalogue,
                                     sinex ? &*sinex : nullptr,
                                     in.sinex.string(),
                                     blq ? &*blq : nullptr,
                                     in.blq.string(),
                                     in.biases.empty() ? nullptr : &biases,
                                     {}};

  // --- observations, satellites, candidates and epochs -----------------------------------
  // The satellite source is only asked has() until the environment exists.
  detail::PreciseSatelliteSource source(eph);
  detail::PreparedStation station = detail::readStation(in.observations, opt, scales, source, tables, rep);

  // The environment over the processed epochs, with a margin for the light time and the
  // reception-time correction.
  const std::shared_ptr<const force::EnvironmentProvider> envHolder = environment(res.first - 600.0, res.last + 600.0);
  const force::EnvironmentProvider& envp = *envHolder;
  source.setEnvironment(&envp);
  rep.say(fmt::format("{} epochs, {} observations: environment and tides", station.epochs.size(),
                      station.cand.size()));
  detail::setGeometry(envp, opt, station);

  // --- parameters, model and estimation -------------------------------------------------
  const detail::ModelContext mctx = detail::modelContext(opt, source, envp, station);
  std::vector<Satellite>& sats = station.sats;
  std::vector<Candidate>& cand = station.cand;
  std::vector<EpochGeometry>& epochs = station.epochs;
  State& st = station.state;
  const Eigen::Vector3d apriori = station.apriori;
  const detail::ModelData md{epochs, sats, cand, st};
  const detail::SolveContext sctx{opt, res.station, epochs, *station.bins, station.zhd};
  iterateAndScreen(mctx, md, sctx, rep);
  if (opt.ar.enabled) fixAmbiguities(mctx, md, sctx, station, rep);

  // --- statistics -----------------------------------------------------------------------
  detail::stationStatistics(opt, sats, cand, epochs, res);
  res.isb_m = st.isb_m;
  res.gradientNE_m = st.gradient_m.front();
  finalPosition(opt, epochs, apriori, st, res);
  if (opt.ar.enabled && opt.ar.ttffStep_s > 0.0)
    res.ar.timeToFirstFix_s = timeToFirstFix(in, opt, scales, environment, res, progress);
  return res;
}

void writePppResiduals(const std::filesystem::path& path, const PppResult& result,
                       const time::TimeScales& scales) {
  std::string text = "# michi ppp residuals: epoch(GPST) sat elevation_deg code_res_m phase_res_m flag\n";
  for (const auto& r : result.residuals)
    text += fmt::format("{} {} {:6.2f} {:9.4f} {:9.5f} {}\n", isoGpst(scales, r.epoch), r.sat,
                        r.elevation_deg, r.code_m, r.phase_m, r.flag.empty() ? "ok" : r.flag);
  writeFileAtomically(path, text);
}

}  // namespace michi::pod
