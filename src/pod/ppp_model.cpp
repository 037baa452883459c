#include "pod/ppp_model.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <utility>

#include "attitude/attitude_law.hpp"
#include "frames/geodetic.hpp"
#include "obs/antenna_correction.hpp"
#include "obs/gnss_signals.hpp"
#include "obs/light_time.hpp"
#include "obs/phase_windup.hpp"
#include "obs/relativistic_corrections.hpp"
#include "obs/troposphere.hpp"

namespace michi::pod::detail {

namespace {

constexpr double kC = obs::kSpeedOfLight;
constexpr double kDeg = M_PI / 180.0;

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

// The receiver at one epoch (current state): marker, ARP and the wind-up antenna axes.
struct Receiver {
  Eigen::Vector3d arp;
  frames::Geodetic geod;
  Eigen::Vector3d northG, westG;  // antenna x = north, y = west, GCRS
};

Receiver receiverAt(const ModelContext& ctx, const ModelData& d, std::size_t e) {
  const EpochGeometry& g = d.epochs[e];
  const Eigen::Vector3d marker = d.st.position + d.st.epochOffset[e] + g.displacement;
  Receiver r;
  r.arp = marker + ctx.arpOffset;
  r.geod = frames::ecefToGeodetic(marker);
  // Receiver antenna axes for the wind-up: x = north, y = west (ITRS -> GCRS).
  const Eigen::Matrix3d enu = frames::ecefToEnuRotation(r.geod);
  r.northG = g.env.itrsToGcrs * enu.row(1).transpose();
  r.westG = -(g.env.itrsToGcrs * enu.row(0).transpose());
  return r;
}

// The reception side of one pass: Environment at the true reception time, receiver in GCRS.
struct Reception {
  time::Epoch tr;
  force::Environment envR;
  Eigen::Vector3d rcvG;
};

// Elevation weighting: "sin2": sigma^2(e) = sigma_z^2 / sin^2 e; "rtklib":
// sigma^2(e) = sigma_z^2 (1 + 1/sin^2 e) / 2 (rtklib varerr with a = b, scaled so that
// sigma(90 deg) = sigma_z): low elevations keep more weight.
void setWeights(const PppOptions& opt, double sinE, Candidate& c) {
  const double f = opt.weighting == "rtklib" ? 0.5 * (1.0 + 1.0 / (sinE * sinE))
                                             : 1.0 / (sinE * sinE);
  c.pCode = 1.0 / (f * opt.codeSigma_m * opt.codeSigma_m);
  c.pPhase = 1.0 / (f * opt.phaseSigma_m * opt.phaseSigma_m);
}

// Antenna corrections (5.2), added to corr in this order: satellite PCV (the PCO is in the
// APC position), receiver PCO and PCV, all IF.
void addAntennaCorrections(const ModelContext& ctx, const Satellite& s,
                           const attitude::Attitude& att, const Eigen::Vector3d& apcG,
                           const Reception& rc, const frames::Geodetic& geod,
                           const Eigen::Vector3d& losI, const Eigen::Vector3d& e, double& corr) {
  if (s.antenna) {
    const obs::SatelliteLineOfSight sl = obs::satelliteLineOfSight(att, apcG, rc.rcvG);
    corr += obs::satellitePcvIf_m(*s.antenna, s.system, sl.nadir_rad, sl.azimuth_rad);
  }
  if (ctx.rcvAnt) {
    const obs::ReceiverLineOfSight rl = obs::receiverLineOfSight(geod, losI);
    corr += obs::receiverPcoRange_m(geod, obs::receiverPcoIf_neu(*ctx.rcvAnt, s.system), e);
    corr += obs::receiverPcvIf_m(*ctx.rcvAnt, s.system, rl.zenith_rad, rl.azimuth_rad);
  }
}

// Models one candidate in one pass (pass 1 also advances the satellite's wind-up). Leaves
// c.modelled false (with c.skip) when the products have no orbit/clock at the epoch.
void modelCandidate(const ModelContext& ctx, const EpochGeometry& g, const Receiver& rv,
                    const Reception& rc, int pass, Satellite& s, Candidate& c) {
  c.modelled = false;
  c.windupAdvanced = false;
  bool ok = true;
  const auto satG = [&](const time::Epoch& t) {
    Eigen::Vector3d r;
    if (!ctx.source.stateGcrs(s.prn, t, r)) {
      ok = false;
      return Eigen::Vector3d(0, 0, 0);
    }
    return r;
  };
  const obs::LightTimeSolution lt = obs::solveLightTimeGcrs(satG, rc.tr, rc.rcvG, 10, 1e-11);
  if (!ok) {
    c.skip = "no orbit at epoch";
    return;
  }
  const auto dts = ctx.source.clock_s(s.prn, lt.emission);
  if (!dts) {
    c.skip = "no clock at epoch";
    return;
  }
  Eigen::Vector3d rG, vG;
  ctx.source.stateGcrs(s.prn, lt.emission, rG, &vG);
  const force::Environment envE = ctx.env.at(lt.emission);
  c.emission = lt.emission;
  const Eigen::Vector3d comG = lt.satellitePosition;
  const attitude::Attitude att = s.law->at(lt.emission, comG, vG, envE.sun);
  const Eigen::Vector3d apcG = obs::satelliteAntennaPosition(att, comG, s.pcoBody);
  const Eigen::Vector3d losG = apcG - rc.rcvG;
  const double rho = losG.norm();
  const Eigen::Vector3d losI = rc.envR.itrsToGcrs.transpose() * losG;
  const frames::AzimuthElevation ae = frames::azimuthElevation(rv.geod, losI);
  c.elevation = ae.elevation_rad;
  c.e = losI / rho;
  c.eGcrs = losG / rho;
  double corr = 0.0;
  // Satellite clock with the relativistic eccentricity term (5.2): dt = dt_clk - 2 r.v/c^2
  // (r.v is the same in GCRS and ITRS: r.(omega x r) = 0).
  corr -= kC * (*dts + obs::satelliteClockRelativity_s(rG, vG));
  corr += obs::shapiroDelay_m(comG, rc.rcvG);
  addAntennaCorrections(ctx, s, att, apcG, rc, rv.geod, losI, c.e, corr);
  // Troposphere: T = m_h ZHD + m_w ZWD + m_g (G_N cos A + G_E sin A), GMF.
  const double elev = std::max(ae.elevation_rad, 1.0 * kDeg);
  const obs::GmfResult m = obs::gmf(g.mjd, rv.geod.lat_rad, rv.geod.lon_rad, rv.geod.h_m, elev);
  const double mg = obs::gradientMapping(elev);
  c.zhd = ctx.zhd;
  c.mw = m.wet;
  c.mgN = mg * std::cos(ae.azimuth_rad);
  c.mgE = mg * std::sin(ae.azimuth_rad);
  c.codeModel = rho + corr + m.hydrostatic * ctx.zhd;
  // Wind-up (5.2): continuous along the ambiguity arc, the same cycles on both carriers, i.e.
  // lambda_NL cycles in the IF phase. Each arc starts from the principal value (-0.5, 0.5], as
  // michi simulate's passes do: the integer part is the ambiguity's, and so the fixed integers
  // compare with the simulation truth (pod/ambiguity_resolution.cpp).
  if (pass == 1) {
    const bool continued = s.windupStarted && s.windupArc == c.arc;
    const double w = obs::phaseWindup_cycles(att.x, att.y, rv.northG, rv.westG, -losG / rho,
                                             continued ? s.windup : 0.0);
    s.windup = w;
    s.windupStarted = true;
    s.windupArc = c.arc;
    c.windupAdvanced = true;
  }
  c.phaseModel = c.codeModel + ctx.lambdaNl * s.windup;
  const double sinE = std::sin(ae.elevation_rad);
  setWeights(ctx.opt, sinE, c);
  c.modelled = sinE >= ctx.sinMask;
  c.skip = c.modelled ? "" : "elevation mask";
}

// Receiver clock bootstrap from the code (median of P - C), so that the reception time is
// right before the final pass of the epoch.
void bootstrapClock(const ModelData& d, std::size_t e, std::size_t i, std::size_t j) {
  std::vector<double> v;
  for (std::size_t k = i; k < j; ++k)
    if (d.cand[k].modelled)
      v.push_back(d.cand[k].code_m - d.cand[k].codeModel -
                  (d.sats[d.cand[k].sat].system == 'J' ? d.st.isb_m : 0.0));
  if (!d.st.clockSet[e] && !v.empty()) {
    d.st.clock_m[e] = median(v);
    d.st.clockSet[e] = true;
  }
}

// The candidates [i, j) of one epoch.
void modelEpoch(const ModelContext& ctx, const ModelData& d, std::size_t i, std::size_t j) {
  const std::size_t e = d.cand[i].epoch;
  const EpochGeometry& g = d.epochs[e];
  const Receiver rv = receiverAt(ctx, d, e);
  // Pass 0 (first iteration only): the geometry with the clock of the code bootstrap below;
  // pass 1: the model at the reception time of the current clock estimate.
  for (int pass = d.st.clockSet[e] ? 1 : 0; pass < 2; ++pass) {
    // True reception time: the observation epoch is in receiver time, t = t_obs - dt_r.
    Reception rc;
    rc.tr = g.t - d.st.clock_m[e] / kC;
    rc.envR = std::abs(d.st.clock_m[e]) > 1.0 ? ctx.env.at(rc.tr) : g.env;
    rc.rcvG = rc.envR.itrsToGcrs * rv.arp;
    for (std::size_t k = i; k < j; ++k)
      modelCandidate(ctx, g, rv, rc, pass, d.sats[d.cand[k].sat], d.cand[k]);
    if (pass == 0) bootstrapClock(d, e, i, j);
  }
}

// An arc that the elevation mask leaves with fewer than minArcEpochs observations only fits
// its own ambiguity (a zero phase residual): drop it rather than count it as kept.
void dropShortArcs(std::vector<Candidate>& cand, int minArcEpochs) {
  std::map<int, int> perArc;
  for (const auto& c : cand)
    if (c.modelled) ++perArc[c.arc];
  for (auto& c : cand)
    if (c.modelled && perArc[c.arc] < minArcEpochs) {
      c.modelled = false;
      c.skip = "short arc after elevation mask";
    }
}

// Ambiguities of new arcs: mean of (L - P) over the arc (the IF code-phase offset).
void initialiseAmbiguities(const std::vector<Candidate>& cand, State& st) {
  std::map<int, std::pair<double, int>> mean;
  for (const auto& c : cand)
    if (c.modelled && !st.ambiguity_m.count(c.arc)) {
      auto& m = mean[c.arc];
      m.first += c.phase_m - c.code_m;
      ++m.second;
    }
  for (const auto& [arc, m] : mean) st.ambiguity_m[arc] = m.first / m.second;
}

// O - C with the estimated terms: c dt_r + m_w ZWD + m_g gradients [+ ISB_J] [+ B_arc].
void computeOmc(const ModelContext& ctx, const ModelData& d) {
  const State& st = d.st;
  for (auto& c : d.cand) {
    if (!c.modelled) continue;
    const std::size_t gb = ctx.bins.gradBin(c.epoch);
    const ZtdWeights zw = ctx.bins.ztdWeights(c.epoch);
    const double est = st.clock_m[c.epoch] + c.mw * (zw.w0 * st.zwd_m[zw.k0] + zw.w1 * st.zwd_m[zw.k1]) + c.mgN * st.gradient_m[gb](0) +
                       c.mgE * st.gradient_m[gb](1);
    c.lCode = c.code_m - c.codeModel - est - (d.sats[c.sat].system == 'J' ? st.isb_m : 0.0);
    c.lPhase = c.phase_m - c.phaseModel - est - d.st.ambiguity_m[c.arc];
  }
}

}  // namespace

bool PreciseSatelliteSource::stateGcrs(const std::string& sat, const time::Epoch& t,
                                       Eigen::Vector3d& r, Eigen::Vector3d* v) const {
  Eigen::Vector3d rI, vI;
  if (!eph_.position(sat, t, rI, v ? &vI : nullptr)) return false;
  const Eigen::Matrix3d q = env_->itrsToGcrs(t);
  r = q * rI;
  // GCRS velocity: v = Q (v_rot + omega x r) (ITRS rates; polar-motion rate neglected).
  if (v) *v = q * (vI + Eigen::Vector3d(0, 0, obs::kEarthRotationRate).cross(rI));
  return true;
}

double secondsSince(Clock::time_point a) {
  return std::chrono::duration<double>(Clock::now() - a).count();
}

ParameterBins::ParameterBins(const std::vector<EpochGeometry>& epochs, const PppOptions& opt)
    : epochs_(epochs),
      ztdInterval_s_(opt.ztdInterval_s),
      gradientInterval_s_(opt.gradientInterval_s),
      ztdLinear_(opt.ztdModel == "linear") {
  const double span = since(epochs.size() - 1);
  nPieces_ = static_cast<std::size_t>(std::floor(span / ztdInterval_s_)) + 1;
  nZtd_ = ztdLinear_ ? nPieces_ + 1 : nPieces_;
  nGrad_ = static_cast<std::size_t>(std::floor(span / gradientInterval_s_)) + 1;
}

std::size_t ParameterBins::ztdBin(std::size_t e) const {
  return std::min(nPieces_ - 1, static_cast<std::size_t>(since(e) / ztdInterval_s_));
}

ZtdWeights ParameterBins::ztdWeights(std::size_t e) const {
  const std::size_t k = ztdBin(e);
  if (!ztdLinear_) return ZtdWeights{k, k, 1.0, 0.0};
  const double f = std::clamp(since(e) / ztdInterval_s_ - static_cast<double>(k), 0.0, 1.0);
  return ZtdWeights{k, k + 1, 1.0 - f, f};
}

std::size_t ParameterBins::gradBin(std::size_t e) const {
  return std::min(nGrad_ - 1, static_cast<std::size_t>(since(e) / gradientInterval_s_));
}

void modelAll(const ModelContext& ctx, const ModelData& d, PppResult& res) {
  const auto tm = Clock::now();
  for (auto& s : d.sats) s.windupStarted = false;
  forEachEpoch(d.cand, [&](std::size_t i, std::size_t j) { modelEpoch(ctx, d, i, j); });
  dropShortArcs(d.cand, ctx.opt.minArcEpochs);
  initialiseAmbiguities(d.cand, d.st);
  computeOmc(ctx, d);
  res.observationsModelled += d.cand.size();
  res.modelSeconds += secondsSince(tm);
}

}  // namespace michi::pod::detail
