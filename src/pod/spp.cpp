#include "pod/spp.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <set>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "io/broadcast_orbit.hpp"
#include "io/rinex_obs.hpp"
#include "obs/gnss_signals.hpp"
#include "obs/light_time.hpp"
#include "obs/relativistic_corrections.hpp"
#include "obs/signal_selection.hpp"
#include "obs/troposphere.hpp"

namespace michi::pod {

namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kC = obs::kSpeedOfLight;

using EphemerisTable = std::map<std::string, std::vector<io::NavEphemeris>>;

// One satellite observation of an epoch offered to the solution.
struct Candidate {
  std::string sat;
  char system = 'G';
  const io::NavEphemeris* eph = nullptr;          // broadcast, or
  const detail::SatelliteSource* precise = nullptr;  // precise orbits + clocks
  double code_m = 0.0;
  bool ionosphereFree = true;
  bool excluded = false;   // by the screening
  // Model at the current state.
  bool inMask = true;
  double elevation = M_PI / 2, azimuth = 0.0;
  double residual = 0.0, sigma = 1.0;
  Eigen::Vector3d unit = Eigen::Vector3d::UnitZ();
};

// The epoch's state: antenna position and one receiver clock (c dt, m) per system.
struct State {
  Eigen::Vector3d r = Eigen::Vector3d::Zero();
  std::map<char, double> clock_m;
};

// The linearised system of the active candidates.
struct Linear {
  std::vector<std::size_t> rows;     // candidate index per row
  std::map<char, int> column;        // system -> clock column (3 + k)
  Eigen::MatrixXd a;
  Eigen::VectorXd v, p;
  int unknowns() const { return 3 + static_cast<int>(column.size()); }
};

struct Ctx {
  const SppOptions& opt;
  const std::optional<KlobucharCoefficients>& klobuchar;
  double mjd = 0.0;
  double gpsSow = 0.0;
};

// Troposphere a priori at a station (m): Saastamoinen ZHD from GPT pressure, Saastamoinen's
// wet zenith delay 0.002277 (1255/T + 0.05) e (Saastamoinen 1972) from GPT temperature and the
// relative humidity, both mapped with GMF (obs/troposphere.hpp).
struct Troposphere {
  double zhd = 0.0, zwd = 0.0;
  Troposphere(const Ctx& ctx, const frames::Geodetic& g) {
    const obs::GptResult met = obs::gpt(ctx.mjd, g.lat_rad, g.lon_rad, g.h_m);
    zhd = obs::saastamoinenZhd(met.pressure_hPa, g.lat_rad, g.h_m);
    const double tK = met.temperature_C + 273.15;
    // Water vapour pressure (hPa) at saturation times the humidity (as RTKLIB tropmodel).
    const double e = ctx.opt.relativeHumidity * 6.108 * std::exp((17.15 * tK - 4684.0) / (tK - 38.45));
    zwd = 0.002277 * (1255.0 / tK + 0.05) * e;
  }
  double slant(const Ctx& ctx, const frames::Geodetic& g, double elevation) const {
    const obs::GmfResult m = obs::gmf(ctx.mjd, g.lat_rad, g.lon_rad, g.h_m, elevation);
    return m.hydrostatic * zhd + m.wet * zwd;
  }
};

double elevationSigma(const SppOptions& opt, double sigmaZenith, double elevation) {
  const double s = std::max(std::sin(elevation), 0.05);
  if (opt.weighting == "rtklib") return sigmaZenith * std::sqrt(0.5 * (1.0 + 1.0 / (s * s)));
  return sigmaZenith / s;
}

// A position is "near the surface" once the iterations have brought it there: only then are
// elevation, mask and troposphere meaningful (the first epoch may start at the geocentre).
std::optional<frames::Geodetic> nearSurface(const Eigen::Vector3d& r) {
  if (r.norm() < 6.0e6) return std::nullopt;
  const frames::Geodetic g = frames::ecefToGeodetic(r);
  if (g.h_m < -2000.0 || g.h_m > 20000.0) return std::nullopt;
  return g;
}

obs::LightTimeSolution broadcastLightTime(const Candidate& c, const time::Epoch& t, const Eigen::Vector3d& r) {
  const auto pos = [&eph = *c.eph](const time::Epoch& te) {
    const auto p = io::broadcastPosition(eph, te);
    return Eigen::Vector3d(p[0], p[1], p[2]);
  };
  return obs::solveLightTimeEcef(pos, t, r);
}

// IS-GPS-200 20.3.3.3.3.1 (with the relativistic term); 20.3.3.3.3.2: a single-frequency L1
// user applies dtsv - TGD, the IF P1/P2 user dtsv as broadcast.
double broadcastClock(const Candidate& c, const time::Epoch& emission) {
  const double dts = io::broadcastClock(*c.eph, emission, true);
  return c.ionosphereFree ? dts : dts - c.eph->tgd_s;
}

// ITRS position of the satellite at t (availability checked when the candidate was made).
Eigen::Vector3d preciseItrs(const Candidate& c, const time::Epoch& t) {
  std::vector<std::optional<Eigen::Vector3d>> r;
  c.precise->positionsItrs(t, {c.sat}, r);
  return r.front().value_or(Eigen::Vector3d::Zero());
}

obs::LightTimeSolution preciseLightTime(const Candidate& c, const time::Epoch& t, const Eigen::Vector3d& r) {
  return obs::solveLightTimeEcef([&c](const time::Epoch& te) { return preciseItrs(c, te); }, t, r);
}

// The product's clock (it refers to the IF P1/P2 code) plus the periodic relativistic term
// (model-reference 5.2, obs/relativistic_corrections.hpp); r.v is the same in ITRS and GCRS,
// the velocity here a central difference over 1 s.
double preciseClock(const Candidate& c, const time::Epoch& emission) {
  const Eigen::Vector3d v = preciseItrs(c, emission + 0.5) - preciseItrs(c, emission - 0.5);
  return c.precise->clock_s(c.sat, emission).value_or(0.0) +
         obs::satelliteClockRelativity_s(preciseItrs(c, emission), v);
}

// O - C of one candidate at the state. The reception instant is the epoch (receiver time)
// minus the receiver clock of the satellite's system.
void modelCandidate(const Ctx& ctx, const time::Epoch& tObs, const State& st,
                    const std::optional<frames::Geodetic>& g,
                    const std::optional<Troposphere>& trop, Candidate& c) {
  const double clk = st.clock_m.count(c.system) ? st.clock_m.at(c.system) : 0.0;
  const obs::LightTimeSolution lt = c.precise ? preciseLightTime(c, tObs - clk / kC, st.r)
                                              : broadcastLightTime(c, tObs - clk / kC, st.r);
  const double dts = c.precise ? preciseClock(c, lt.emission) : broadcastClock(c, lt.emission);
  double model = lt.range_m + clk - kC * dts;
  c.unit = lt.unitRcvToSat;
  c.inMask = true;
  c.elevation = M_PI / 2;
  if (g && trop) {
    const frames::AzimuthElevation ae = frames::azimuthElevation(*g, lt.satellitePosition - st.r);
    c.elevation = ae.elevation_rad;
    c.azimuth = ae.azimuth_rad;
    c.inMask = c.elevation >= ctx.opt.elevationMask_deg * kDeg;
    if (c.elevation > 0.0) model += trop->slant(ctx, *g, c.elevation);
    if (!c.ionosphereFree && ctx.klobuchar)
      model += klobucharDelayL1(*ctx.klobuchar, *g, c.azimuth, c.elevation, ctx.gpsSow);
  }
  const double sz = c.ionosphereFree ? ctx.opt.codeSigma_m : ctx.opt.singleFrequencySigma_m;
  c.sigma = g ? elevationSigma(ctx.opt, sz, c.elevation) : sz;
  c.residual = c.code_m - model;
}

void modelAll(const Ctx& ctx, const time::Epoch& tObs, const State& st,
              std::vector<Candidate>& cand) {
  const auto g = nearSurface(st.r);
  std::optional<Troposphere> trop;
  if (g) trop.emplace(ctx, *g);
  for (auto& c : cand)
    if (!c.excluded) modelCandidate(ctx, tObs, st, g, trop, c);
}

// Design matrix rows [-u^T, 1 in the clock column of the system], in the order of `systems`.
Linear linearise(const SppOptions& opt, const std::vector<Candidate>& cand) {
  Linear l;
  std::set<char> present;
  for (std::size_t i = 0; i < cand.size(); ++i)
    if (!cand[i].excluded && cand[i].inMask) {
      l.rows.push_back(i);
      present.insert(cand[i].system);
    }
  for (char s : opt.systems)
    if (present.count(s) && !l.column.count(s)) l.column[s] = 3 + static_cast<int>(l.column.size());
  const auto n = static_cast<Eigen::Index>(l.rows.size());
  l.a = Eigen::MatrixXd::Zero(n, l.unknowns());
  l.v.resize(n);
  l.p.resize(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const Candidate& c = cand[l.rows[static_cast<std::size_t>(k)]];
    l.a.block<1, 3>(k, 0) = -c.unit.transpose();
    l.a(k, l.column.at(c.system)) = 1.0;
    l.v(k) = c.residual;
    l.p(k) = 1.0 / (c.sigma * c.sigma);
  }
  return l;
}

Eigen::MatrixXd normalMatrix(const Linear& l) {
  return l.a.transpose() * l.p.asDiagonal() * l.a;
}

// Adds the correction dx to the state; a system new in this solution starts from the clock of
// the first system (its inter-system offset from 0).
double applyCorrection(const Linear& l, const Eigen::VectorXd& dx, State& st) {
  st.r += dx.head<3>();
  for (const auto& [sys, col] : l.column) {
    if (!st.clock_m.count(sys))
      st.clock_m[sys] = st.clock_m.empty() ? 0.0 : st.clock_m.begin()->second;
    st.clock_m[sys] += dx(col);
  }
  return dx.head<3>().norm();
}

// Gauss-Newton to convergence; "" on success (l then holds the final linearisation), else the
// reason of the failure.
std::string iterate(const Ctx& ctx, const time::Epoch& tObs, std::vector<Candidate>& cand,
                    State& st, Linear& l, int& iterations) {
  const SppOptions& opt = ctx.opt;
  bool converged = false;
  for (int it = 0; it < opt.maxIterations && !converged; ++it) {
    modelAll(ctx, tObs, st, cand);
    l = linearise(opt, cand);
    if (static_cast<int>(l.rows.size()) < l.unknowns()) return "too few satellites";
    const Eigen::LDLT<Eigen::MatrixXd> ldlt(normalMatrix(l));
    if (ldlt.info() != Eigen::Success || !(ldlt.rcond() > 1e-14)) return "singular geometry";
    const Eigen::VectorXd dx = ldlt.solve(l.a.transpose() * l.p.asDiagonal() * l.v);
    converged = applyCorrection(l, dx, st) < opt.convergence_m;
    ++iterations;
  }
  if (!converged) return "no convergence";
  modelAll(ctx, tObs, st, cand);  // residuals at the converged state
  l = linearise(opt, cand);
  if (static_cast<int>(l.rows.size()) < l.unknowns()) return "too few satellites";
  return "";
}

// Normalised residuals w_i = |v_i| / sqrt(Q_vv,ii), Q_vv = P^-1 - A N^-1 A^T (Baarda's w-test
// with the a priori variance factor 1).
Eigen::VectorXd normalisedResiduals(const Linear& l) {
  const Eigen::MatrixXd nInv = normalMatrix(l).inverse();
  Eigen::VectorXd w(l.v.size());
  for (Eigen::Index k = 0; k < l.v.size(); ++k) {
    const double q = 1.0 / l.p(k) - l.a.row(k) * nInv * l.a.row(k).transpose();
    w(k) = q > 1e-12 / l.p(k) ? std::abs(l.v(k)) / std::sqrt(q) : 0.0;
  }
  return w;
}

// The number of unknowns after excluding candidate i (its system's clock goes if it was alone).
int unknownsWithout(const Linear& l, const std::vector<Candidate>& cand, std::size_t i) {
  int same = 0;
  for (std::size_t r : l.rows) same += cand[r].system == cand[i].system ? 1 : 0;
  return l.unknowns() - (same == 1 ? 1 : 0);
}

void fillEpoch(const Linear& l, const std::vector<Candidate>& cand, const Eigen::VectorXd& w,
               const State& st, SppEpoch& ep) {
  std::map<std::size_t, double> wOf;
  for (std::size_t k = 0; k < l.rows.size(); ++k) wOf[l.rows[k]] = w.size() ? w(static_cast<Eigen::Index>(k)) : 0.0;
  for (std::size_t i = 0; i < cand.size(); ++i) {
    const Candidate& c = cand[i];
    SppSatelliteResidual r;
    r.sat = c.sat;
    r.elevation_deg = c.elevation / kDeg;
    r.azimuth_deg = c.azimuth / kDeg;
    r.residual_m = c.residual;
    r.ionosphereFree = c.ionosphereFree;
    r.used = !c.excluded && c.inMask;
    r.flag = c.excluded ? "raim" : (c.inMask ? "" : "below mask");
    if (wOf.count(i)) r.w = wOf[i];
    ep.residuals.push_back(r);
  }
  ep.satellites = static_cast<int>(l.rows.size());
  const Eigen::MatrixXd q = (l.a.transpose() * l.a).inverse();  // geometry only
  ep.pdop = std::sqrt(q.topLeftCorner<3, 3>().trace());
  const Eigen::Index red = l.v.size() - l.unknowns();
  ep.sigma0 = red > 0 ? std::sqrt(l.v.dot(l.p.asDiagonal() * l.v) / static_cast<double>(red)) : 0.0;
  // Clock of the first system of `systems` in the solution; ISB = J - G when both are present.
  const auto first = std::min_element(l.column.begin(), l.column.end(),
                                      [](const auto& x, const auto& y) { return x.second < y.second; });
  ep.clock_m = st.clock_m.at(first->first);
  if (l.column.count('G') && l.column.count('J')) {
    ep.hasIsb = true;
    ep.isb_m = st.clock_m.at('J') - st.clock_m.at('G');
    ep.clock_m = st.clock_m.at('G');
  }
}

// One epoch: iterations, then the screening loop (exclude the worst w above the threshold and
// re-solve while enough satellites remain).
void solveEpoch(const Ctx& ctx, std::vector<Candidate>& cand, State st, SppEpoch& ep) {
  const SppOptions& opt = ctx.opt;
  Linear l;
  Eigen::VectorXd w;
  std::string status;
  for (;;) {
    status = iterate(ctx, ep.epoch, cand, st, l, ep.iterations);
    if (!status.empty()) break;
    if (static_cast<int>(l.rows.size()) <= l.unknowns()) {
      status = "no redundancy";
      break;
    }
    w = normalisedResiduals(l);
    Eigen::Index worst = 0;
    if (w.maxCoeff(&worst) <= opt.outlierThreshold) break;
    const std::size_t i = l.rows[static_cast<std::size_t>(worst)];
    const int left = static_cast<int>(l.rows.size()) - 1;
    if (left < opt.minSatellites || left <= unknownsWithout(l, cand, i)) {
      status = "outlier, too few satellites to exclude";
      break;
    }
    cand[i].excluded = true;
    ep.excluded.push_back(cand[i].sat);
  }
  // Residuals and geometry of the last linearisation whenever it determined the unknowns.
  if (!l.rows.empty() && static_cast<int>(l.rows.size()) >= l.unknowns()) fillEpoch(l, cand, w, st, ep);
  if (status.empty() && ep.pdop > opt.maxPdop) status = "pdop";
  ep.solved = status.empty();
  ep.status = ep.solved ? "ok" : status;
  ep.position_m = st.r;  // the ARP here; the caller subtracts the antenna offset
}

// Ephemerides of all files by satellite (G and J only: the reader's selection).
EphemerisTable readNavigation(const SppInputs& in, std::optional<KlobucharCoefficients>& klob,
                              SppResult& res) {
  EphemerisTable table;
  if (in.precise) return table;
  for (const auto& f : in.navigation) {
    const io::RinexNavData nav = io::readRinexNav(f);
    if (!klob) klob = klobucharFromHeader(nav.header);
    for (const auto& e : nav.ephemerides) table[e.sat].push_back(e);
  }
  if (table.empty()) throw Error("spp: no GPS/QZSS ephemerides in the navigation files");
  if (!klob) res.warnings.push_back("no Klobuchar coefficients in the nav headers: single-frequency observations unused");
  return table;
}

// The candidates of an epoch: satellites of the selected systems with an ephemeris and a code.
// A precise orbit and clock at the epoch and 1 s before it (the signal's emission).
bool preciseAvailable(const detail::SatelliteSource& e, const std::string& sat, const time::Epoch& t) {
  if (!e.has(sat) || !e.clock_s(sat, t - 0.1) || !e.clock_s(sat, t)) return false;
  std::vector<std::optional<Eigen::Vector3d>> r;
  for (const double dt : {0.0, -1.0}) {
    e.positionsItrs(t + dt, {sat}, r);
    if (!r.front()) return false;
  }
  return true;
}

std::vector<Candidate> candidates(const SppOptions& opt, const obs::SelectedEpoch& se,
                                  const EphemerisTable& table, const detail::SatelliteSource* precise,
                                  bool haveKlobuchar,
                                  std::set<std::string>& noEph, SppResult& res) {
  std::vector<Candidate> out;
  for (const auto& o : se.sats) {
    if (opt.systems.find(o.sat[0]) == std::string::npos) {
      ++res.skipped["system not used"];
      continue;
    }
    const io::NavEphemeris* eph = nullptr;
    if (!precise) {
      const auto it = table.find(o.sat);
      eph = it == table.end() ? nullptr : io::selectEphemeris(it->second, o.sat, se.epoch);
    }
    if (precise ? !preciseAvailable(*precise, o.sat, se.epoch) : !eph) {
      ++res.skipped["no ephemeris"];
      noEph.insert(o.sat);
      continue;
    }
    Candidate c;
    c.sat = o.sat;
    c.system = o.sat[0];
    c.eph = eph;
    c.precise = precise;
    const bool p1 = std::isfinite(o.p1_m), p2 = std::isfinite(o.p2_m);
    if (p1 && p2 && opt.ionosphere != "klobuchar") {
      c.code_m = obs::IonosphereFree{o.f1_Hz, o.f2_Hz}.combine(o.p1_m, o.p2_m);
    } else if (p1 && opt.ionosphere != "if" && haveKlobuchar) {
      c.code_m = o.p1_m;
      c.ionosphereFree = false;
    } else {
      ++res.skipped[p1 ? "single frequency" : "no L1 code"];
      continue;
    }
    out.push_back(c);
  }
  return out;
}

// Counts of the epoch's observations, per-satellite sums.
void accumulate(const SppEpoch& ep, SppResult& res, std::map<std::string, double>& sum2,
                double& all2, std::size_t& nAll) {
  for (const auto& r : ep.residuals) {
    if (r.flag == "below mask") ++res.skipped["below elevation mask"];
    if (r.flag == "raim") ++res.skipped["excluded by screening"];
    if (!ep.solved) continue;
    auto& s = res.perSatellite[r.sat];
    if (r.flag == "raim") ++s.excluded;
    if (!r.used) continue;
    ++s.used;
    sum2[r.sat] += r.residual_m * r.residual_m;
    all2 += r.residual_m * r.residual_m;
    ++nAll;
    ++(r.ionosphereFree ? res.ifObservations : res.singleFrequencyObservations);
  }
  if (ep.solved) res.exclusions += ep.excluded.size();
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

// Robust mean of the solved epochs: component-wise median, MAD sigma per ENU component
// (1.4826 MAD, at least 1 cm), epochs beyond staticOutlierFactor sigmas in any component out,
// the mean and the scatter of the others.
void staticEstimate(const SppOptions& opt, SppResult& res) {
  std::vector<Eigen::Vector3d> p;
  for (const auto& e : res.epochs)
    if (e.solved) p.push_back(e.position_m);
  if (p.empty()) throw Error("spp: no epoch solved");
  Eigen::Vector3d med;
  for (int k = 0; k < 3; ++k) {
    std::vector<double> c;
    for (const auto& x : p) c.push_back(x(k));
    med(k) = median(c);
  }
  const frames::Geodetic g = frames::ecefToGeodetic(med);
  std::vector<Eigen::Vector3d> d;
  for (const auto& x : p) d.push_back(frames::ecefToEnu(g, x - med));
  Eigen::Vector3d sig;
  for (int k = 0; k < 3; ++k) {
    std::vector<double> c;
    for (const auto& x : d) c.push_back(std::abs(x(k)));
    sig(k) = std::max(1.4826 * median(c), 0.01);
  }
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> kept;
  for (const auto& x : d)
    if ((x.cwiseAbs().array() <= opt.staticOutlierFactor * sig.array()).all()) kept.push_back(x);
  for (const auto& x : kept) sum += x;
  const Eigen::Vector3d mean = sum / static_cast<double>(kept.size());
  Eigen::Vector3d s2 = Eigen::Vector3d::Zero();
  for (const auto& x : kept) s2 += (x - mean).cwiseProduct(x - mean);
  const double n = static_cast<double>(kept.size());
  res.scatterEnu_m = Eigen::Vector3d::Zero();
  if (kept.size() > 1) res.scatterEnu_m = (s2 / (n - 1.0)).cwiseSqrt();
  res.sigmaMeanEnu_m = res.scatterEnu_m / std::sqrt(n);
  res.position_m = med + frames::enuToEcef(g, mean);
  res.staticEpochs = kept.size();
  res.staticOutliers = p.size() - kept.size();
}

void summarise(SppResult& res, const std::map<std::string, double>& sum2, double all2,
               std::size_t nAll) {
  double pdop = 0, sats = 0, isb = 0;
  for (const auto& e : res.epochs) {
    if (!e.solved) {
      ++res.epochsRejected[e.status];
      continue;
    }
    ++res.epochsSolved;
    pdop += e.pdop;
    sats += e.satellites;
    if (e.hasIsb) {
      isb += e.isb_m;
      ++res.isbEpochs;
    }
  }
  const double n = std::max<double>(1.0, static_cast<double>(res.epochsSolved));
  res.meanPdop = pdop / n;
  res.meanSatellites = sats / n;
  res.isbMean_m = res.isbEpochs ? isb / static_cast<double>(res.isbEpochs) : 0.0;
  res.residualRms_m = nAll ? std::sqrt(all2 / static_cast<double>(nAll)) : 0.0;
  for (auto& [sat, s] : res.perSatellite)
    if (s.used) s.rms_m = std::sqrt(sum2.at(sat) / static_cast<double>(s.used));
}

obs::SignalSelectionOptions sppSignals(const SppOptions& opt) {
  obs::SignalSelectionOptions signals;
  // GPS L1: P(Y) (C1W) first, as the broadcast af0 refers to the P1/P2 IF combination
  // (IS-GPS-200 20.3.3.3.3.2); C/A (C1C) where C1W is absent.
  if (auto it = signals.systems.find('G'); it != signals.systems.end())
    it->second.code1 = {"C1W", "P1", "C1C", "C1"};
  for (auto it = signals.systems.begin(); it != signals.systems.end();)
    it = opt.systems.find(it->first) == std::string::npos ? signals.systems.erase(it) : std::next(it);
  return signals;
}

// The epochs at multiples of the interval in the GPS week (as the reader's decimation).
bool onInterval(const SppOptions& opt, const time::Epoch& t) {
  if (opt.interval_s <= 0) return true;
  return std::fabs(std::remainder(time::TimeScales::gpsWeek(t).sow, opt.interval_s)) < 1e-3;
}

// The solution of the station (runSpp after the ephemerides are read).
SppResult solveStation(const io::RinexObsData& data, const SppInputs& in, const SppOptions& opt,
                       const time::TimeScales& scales, const EphemerisTable& table,
                       const std::optional<KlobucharCoefficients>& klob, SppResult res,
                       const std::function<void(const std::string&)>& say) {
  const auto wall0 = std::chrono::steady_clock::now();
  res.station = data.header.markerName;
  if (data.header.timeScale != time::TimeScale::GPST)
    res.warnings.push_back(fmt::format("observation epochs in {}, taken as GPST", data.header.timeSystem));
  res.apriori_m = data.header.approxPosition_m;
  const bool haveApriori = res.apriori_m.norm() > 6.0e6;
  const std::vector<obs::SelectedEpoch> sel = obs::selectSignals(data, sppSignals(opt));

  // ARP = marker + ANTENNA: DELTA H/E/N (an east-north-up vector at the station).
  const Eigen::Vector3d& hen = data.header.antennaDeltaHEN_m;
  const frames::Geodetic g0 = frames::ecefToGeodetic(haveApriori ? res.apriori_m : Eigen::Vector3d(6378137.0, 0, 0));
  const Eigen::Vector3d arpOffset = frames::enuToEcef(g0, Eigen::Vector3d(hen(1), hen(2), hen(0)));

  say(fmt::format("{} epochs", sel.size()));
  std::set<std::string> noEph, withEph;
  std::map<std::string, double> sum2;
  double all2 = 0;
  std::size_t nAll = 0;
  State last;
  bool haveLast = false;
  for (const auto& se : sel) {
    if (!onInterval(opt, se.epoch)) continue;
    if (opt.from && se.epoch < *opt.from) continue;
    if (opt.to && !(se.epoch < *opt.to)) continue;
    SppEpoch ep;
    ep.epoch = se.epoch;
    std::vector<Candidate> cand = candidates(opt, se, table, in.precise, klob.has_value(), noEph, res);
    for (const auto& c : cand) withEph.insert(c.sat);
    State st;
    if (haveLast) st = last;
    else if (haveApriori) st.r = res.apriori_m + arpOffset;
    const Ctx ctx{opt, klob, scales.julianDate(se.epoch, time::TimeScale::TT).mjd(),
                  time::TimeScales::gpsWeek(se.epoch).sow};
    if (cand.empty()) ep.status = "too few satellites";
    else solveEpoch(ctx, cand, st, ep);
    if (ep.solved) {
      last.r = ep.position_m;
      last.clock_m.clear();
      haveLast = true;
    }
    ep.position_m -= arpOffset;
    accumulate(ep, res, sum2, all2, nAll);
    res.epochs.push_back(std::move(ep));
  }
  res.epochsTotal = res.epochs.size();
  if (res.epochs.empty()) throw Error(in.observations.string() + ": no observation epochs in the window");
  res.first = res.epochs.front().epoch;
  res.last = res.epochs.back().epoch;
  for (const auto& s : noEph)
    if (!withEph.count(s)) res.satellitesWithoutEphemeris.push_back(s);
  summarise(res, sum2, all2, nAll);
  say("static estimate");
  staticEstimate(opt, res);
  res.antennaPosition_m = res.position_m + arpOffset;
  res.geodetic = frames::ecefToGeodetic(res.position_m);
  if (haveApriori) res.differenceEnu_m = frames::ecefToEnu(res.geodetic, res.position_m - res.apriori_m);
  for (const auto& w : res.warnings) spdlog::warn("spp: {}", w);
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return res;
}

}  // namespace

std::optional<KlobucharCoefficients> klobucharFromHeader(const io::RinexNavHeader& header) {
  std::optional<std::array<double, 4>> a, b;
  std::vector<std::array<double, 4>> unlabeled;  // RINEX 2: ION ALPHA, then ION BETA
  for (const auto& line : header.ionosphericCorr) {
    const bool v3 = line.rfind("GPSA", 0) == 0 || line.rfind("GPSB", 0) == 0;
    if (!v3 && (line.size() < 4 || std::isalpha(static_cast<unsigned char>(line[0])))) continue;
    std::array<double, 4> x{};
    const std::size_t start = v3 ? 5 : 2;
    for (std::size_t k = 0; k < 4; ++k) {
      std::string f = line.size() > start + 12 * k ? line.substr(start + 12 * k, 12) : std::string();
      std::replace(f.begin(), f.end(), 'D', 'E');
      std::replace(f.begin(), f.end(), 'd', 'e');
      x[k] = std::strtod(f.c_str(), nullptr);
    }
    if (!v3) unlabeled.push_back(x);
    else if (line[3] == 'A') a = x;
    else b = x;
  }
  if (!a && unlabeled.size() >= 2) {
    a = unlabeled[0];
    b = unlabeled[1];
  }
  if (!a || !b) return std::nullopt;
  return KlobucharCoefficients{*a, *b};
}

double klobucharDelayL1(const KlobucharCoefficients& k, const frames::Geodetic& station,
                        double azimuth_rad, double elevation_rad, double gpsSecondsOfWeek) {
  // IS-GPS-200 20.3.3.5.2.5 and Figure 20-4; angles in semicircles.
  const double e = elevation_rad / M_PI;
  const double psi = 0.0137 / (e + 0.11) - 0.022;  // Earth's central angle
  const double phiI = std::clamp(station.lat_rad / M_PI + psi * std::cos(azimuth_rad), -0.416, 0.416);
  const double lamI = station.lon_rad / M_PI + psi * std::sin(azimuth_rad) / std::cos(phiI * M_PI);
  const double phiM = phiI + 0.064 * std::cos((lamI - 1.617) * M_PI);  // geomagnetic latitude
  double t = std::fmod(4.32e4 * lamI + gpsSecondsOfWeek, 86400.0);
  if (t < 0) t += 86400.0;
  const double f = 1.0 + 16.0 * std::pow(0.53 - e, 3);  // obliquity factor
  double amp = 0, per = 0;
  for (int n = 3; n >= 0; --n) {
    amp = amp * phiM + k.alpha[static_cast<std::size_t>(n)];
    per = per * phiM + k.beta[static_cast<std::size_t>(n)];
  }
  amp = std::max(amp, 0.0);
  per = std::max(per, 72000.0);
  const double x = 2.0 * M_PI * (t - 50400.0) / per;
  const double tIono = std::abs(x) < 1.57 ? f * (5e-9 + amp * (1.0 - x * x / 2.0 + x * x * x * x / 24.0))
                                          : f * 5e-9;
  return kC * tIono;
}

SppOptions SppOptions::fromConfig(const Config& root) {
  const Config s = root.section("spp");
  SppOptions o;
  o.interval_s = s.getDouble("interval_s");
  o.elevationMask_deg = s.getDouble("elevation_mask_deg");
  o.systems = s.getString("systems");
  o.ionosphere = s.getChoice("ionosphere", {"auto", "if", "klobuchar"});
  o.codeSigma_m = s.getDouble("code_sigma_m");
  o.singleFrequencySigma_m = s.getDouble("single_frequency_sigma_m");
  o.weighting = s.getChoice("weighting", {"sin2", "rtklib"});
  o.relativeHumidity = s.getDouble("relative_humidity");
  o.maxIterations = static_cast<int>(s.getInt("max_iterations"));
  o.convergence_m = s.getDouble("convergence_m");
  o.outlierThreshold = s.getDouble("outlier_threshold");
  o.minSatellites = static_cast<int>(s.getInt("min_satellites"));
  o.maxPdop = s.getDouble("max_pdop");
  o.staticOutlierFactor = s.getDouble("static_outlier_factor");
  return o;
}

SppResult runSpp(const io::RinexObsData& data, const SppInputs& in, const SppOptions& opt,
                 const time::TimeScales& scales, const SppProgress& progress) {
  const auto say = [&progress](const std::string& s) {
    if (progress) progress(s);
  };
  SppResult res;
  res.ionosphere = opt.ionosphere;
  if (in.precise && !in.navigation.empty())
    throw Error("spp: give navigation files or a precise ephemeris, not both");
  if (in.precise && opt.ionosphere == "klobuchar")
    throw Error("spp: ionosphere klobuchar needs navigation files (their GPSA/GPSB)");
  say(in.precise ? "precise orbits and clocks" : "reading navigation files");
  std::optional<KlobucharCoefficients> klob;
  const EphemerisTable table = readNavigation(in, klob, res);
  if (opt.ionosphere == "klobuchar" && !klob)
    throw Error("spp: ionosphere klobuchar but no GPSA/GPSB (ION ALPHA/BETA) in the nav headers");

  return solveStation(data, in, opt, scales, table, klob, std::move(res), say);
}

SppResult runSpp(const SppInputs& in, const SppOptions& opt, const time::TimeScales& scales,
                 const SppProgress& progress) {
  const auto say = [&progress](const std::string& s) {
    if (progress) progress(s);
  };
  say("reading " + in.observations.filename().string());
  io::RinexObsOptions ro;
  for (char s : opt.systems) ro.systems.insert(s);
  ro.decimation_s = opt.interval_s;
  return runSpp(io::readRinexObs(in.observations, scales, ro), in, opt, scales, progress);
}

void writeSppEpochs(const std::filesystem::path& path, const SppResult& r,
                    const time::TimeScales& scales) {
  std::string text =
      "# michi spp epochs: epoch(GPST) status nsat X_m Y_m Z_m dE_m dN_m dU_m (vs the static "
      "estimate) clock_m isb_m pdop excluded\n";
  for (const auto& e : r.epochs) {
    const Eigen::Vector3d d = e.solved ? frames::ecefToEnu(r.geodetic, e.position_m - r.position_m)
                                       : Eigen::Vector3d::Zero();
    std::string ex;
    for (const auto& s : e.excluded) ex.append(ex.empty() ? "" : ",").append(s);
    std::string status = e.status;
    std::replace(status.begin(), status.end(), ' ', '_');
    text.append(fmt::format("{} {} {:2d} {:14.3f} {:14.3f} {:14.3f} {:8.3f} {:8.3f} {:8.3f} {:14.3f} {:8.3f} {:6.2f} {}\n",
                            scales.iso(e.epoch, time::TimeScale::GPST, 0), status, e.satellites,
                            e.position_m.x(), e.position_m.y(), e.position_m.z(), d.x(), d.y(), d.z(),
                            e.clock_m, e.isb_m, e.pdop, ex.empty() ? "-" : ex));
  }
  writeFileAtomically(path, text);
}

}  // namespace michi::pod
