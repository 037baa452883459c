#include "pod/network_orbits.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>

#include "core/error.hpp"
#include "core/parallel.hpp"
#include "obs/gnss_signals.hpp"

namespace michi::pod {

namespace {

constexpr double kC = obs::kSpeedOfLight;
// Integration margin beyond the arc: light time (< 0.1 s) and receiver clock errors.
constexpr double kMargin_s = 120.0;

// Least-squares line through (t - tRef, y): value at tRef and slope.
std::pair<double, double> lineFit(const ClockSamples& c, std::size_t from, const time::Epoch& tRef) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = static_cast<double>(c.t.size() - from);
  for (std::size_t i = from; i < c.t.size(); ++i) {
    const double x = c.t[i] - tRef;
    sx += x;
    sy += c.clock_s[i];
    sxx += x * x;
    sxy += x * c.clock_s[i];
  }
  const double det = n * sxx - sx * sx;
  if (n < 2 || std::abs(det) < 1e-9) return {c.clock_s.back(), 0.0};
  const double slope = (n * sxy - sx * sy) / det;
  return {(sy - slope * sx) / n, slope};
}

// The a priori clock (s) per grid epoch: linear between samples no more than 3 median spacings
// apart; beyond the last sample, a line fitted to the last 6 h, extrapolated (likewise before
// the first). Returns false when there are no samples.
bool aprioriClocks(const ClockSamples& c, const EpochGrid& g, std::vector<double>& out,
                   double& rate) {
  if (c.t.size() < 2) return false;
  std::vector<double> d;
  for (std::size_t i = 1; i < c.t.size(); ++i) d.push_back(c.t[i] - c.t[i - 1]);
  std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2), d.end());
  const double maxGap = 3.0 * d[d.size() / 2];
  std::size_t tail = c.t.size() - 1;
  while (tail > 0 && c.t.back() - c.t[tail - 1] <= 6 * 3600.0) --tail;
  const auto [lastValue, lastRate] = lineFit(c, tail, c.t.back());
  rate = lastRate;
  out.assign(g.count, 0.0);
  for (std::size_t k = 0; k < g.count; ++k) {
    const time::Epoch t = g.at(k);
    const auto it = std::lower_bound(c.t.begin(), c.t.end(), t);
    if (it == c.t.end()) {
      out[k] = lastValue + lastRate * (t - c.t.back());
      continue;
    }
    const std::size_t j = static_cast<std::size_t>(it - c.t.begin());
    if (c.t[j] == t) {
      out[k] = c.clock_s[j];
    } else if (j == 0) {
      const auto [v0, r0] = lineFit(ClockSamples{{c.t.begin(), c.t.begin() + std::min<std::size_t>(c.t.size(), 72)},
                                                 {c.clock_s.begin(), c.clock_s.begin() + std::min<std::size_t>(c.t.size(), 72)}},
                                    0, c.t.front());
      out[k] = v0 + r0 * (t - c.t.front());
    } else if (c.t[j] - c.t[j - 1] <= maxGap) {
      const double f = (t - c.t[j - 1]) / (c.t[j] - c.t[j - 1]);
      out[k] = (1.0 - f) * c.clock_s[j - 1] + f * c.clock_s[j];
    } else {
      out[k] = c.clock_s[j - 1] + lastRate * (t - c.t[j - 1]);
    }
  }
  return true;
}

}  // namespace

std::optional<std::size_t> EpochGrid::index(const time::Epoch& t) const {
  const double x = (t - t0) / interval_s;
  const double k = std::round(x);
  if (k < 0 || k >= static_cast<double>(count) || std::abs(x - k) * interval_s > 1.0) return std::nullopt;
  return static_cast<std::size_t>(k);
}

std::vector<std::string> NetworkSatellite::parameterNames() const {
  std::vector<std::string> n{"x0.x", "x0.y", "x0.z", "x0.vx", "x0.vy", "x0.vz"};
  for (std::size_t i : estimated) n.push_back(dynamics.forces.parameter(static_cast<Eigen::Index>(i)).name);
  return n;
}

void NetworkOrbits::addSatellite(const std::string& prn, SatelliteDynamics aprioriDynamics,
                                 const std::vector<OrbitSample>& samples,
                                 const ClockSamples& clocks, SatelliteDynamics arcDynamics,
                                 const OrbitFitOptions& fit,
                                 const std::vector<ParameterSigma>& sigmas, bool constrainToFit) {
  NetworkSatellite s;
  s.prn = prn;
  s.aprioriFit = fitOrbit(prn, samples, aprioriDynamics, env_, dynamicsStart() - kMargin_s,
                          arcEnd() + kMargin_s, fit);
  if (!s.aprioriFit.fitted) s.skip = "a priori orbit: " + s.aprioriFit.skipReason;
  if (longArc_s_ > 0.0)
    for (const OrbitSample& o : samples)
      if (!(o.epoch < dynamicsStart()) && o.epoch < longArcUntil_) s.longArcSamples.push_back(o);
  if (s.skip.empty() && !aprioriClocks(clocks, grid_, s.clock_m, s.clockRate))
    s.skip = "no a priori clock";
  if (s.skip.empty()) {
    for (double& c : s.clock_m) c *= kC;
    s.clockEstimated.assign(grid_.count, false);
    const time::Epoch mid = grid_.at(grid_.count / 2);
    const orbit::State st = s.aprioriFit.trajectory.at(mid, false);
    const auto& info = arcDynamics.info;
    s.x0 = orbit::InitialState{mid, st.position, st.velocity,
                               info.massKnown() ? info.mass_kg : 1000.0, prn};
    // Force parameters start from the fitted values of the a priori model where the names
    // agree. Their constraints pull to the force model's own a priori values (0 for ECOM
    // terms: paper Table 5 "constrained to a priori values"), unless constrainToFit: a fit
    // to a broadcast or perturbed orbit (metre errors the dynamics cannot explain) distorts
    // the periodic terms by tens of nm/s^2, and a constraint about them biases the orbit
    // (simulated network: QZSS 19-44 cm). Only a precise a priori (the previous day's
    // product) gives fitted values worth keeping.
    auto& fa = aprioriDynamics.forces;
    auto& fb = arcDynamics.forces;
    // Empirical accelerations are pieces in time: the fit's are the arc's only when the fit
    // covers the arc (a perturbed SP3 of the day, not the previous day's product).
    const bool sameSpan = std::abs(samples.front().epoch - arcStart()) < 3600.0 &&
                          std::abs(samples.back().epoch - arcEnd()) < 3600.0;
    for (Eigen::Index i = 0; i < fb.parameterCount(); ++i) {
      const double model = fb.parameter(i).value;
      const bool piecewise = fb.parameter(i).name.rfind("EMP.", 0) == 0;
      for (Eigen::Index j = 0; j < fa.parameterCount(); ++j)
        if (fa.parameter(j).name == fb.parameter(i).name && (sameSpan || !piecewise))
          fb.parameter(i).value = fa.parameter(j).value;
      if (!fb.parameter(i).estimated) continue;
      s.estimated.push_back(static_cast<std::size_t>(i));
      s.forceApriori.push_back(constrainToFit ? fb.parameter(i).value : model);
      s.forceSigma.push_back(constraintSigma(fb.parameter(i).name, sigmas, prn));
    }
  }
  s.dynamics = std::move(arcDynamics);
  sats_[prn] = std::move(s);
}

void NetworkOrbits::propagate(int threads) {
  std::vector<NetworkSatellite*> todo;
  for (auto& [prn, s] : sats_)
    if (s.skip.empty()) todo.push_back(&s);
  parallelFor(todo.size(), threads, [&](std::size_t i) {
    NetworkSatellite& s = *todo[i];
    try {
      orbit::Propagator prop(s.dynamics.forces, env_, propagation_);
      prop.setAttitude(attitudeFunction(s.dynamics));
      s.trajectory = prop.propagate(s.x0, dynamicsStart() - kMargin_s, arcEnd() + kMargin_s);
    } catch (const Error& e) {
      s.skip = fmt::format("propagation failed: {}", e.what());
    }
  });
}

const NetworkSatellite* NetworkOrbits::find(const std::string& sat) const {
  const auto it = sats_.find(sat);
  return it == sats_.end() ? nullptr : &it->second;
}

bool NetworkOrbits::has(const std::string& sat) const {
  const NetworkSatellite* s = find(sat);
  return s && s->skip.empty();
}

std::string NetworkOrbits::missing(const std::string& sat) const {
  const NetworkSatellite* s = find(sat);
  return s ? s->skip : "a priori orbit (not in the a priori files)";
}

bool NetworkOrbits::stateGcrs(const std::string& sat, const time::Epoch& t, Eigen::Vector3d& r,
                              Eigen::Vector3d* v) const {
  const NetworkSatellite* s = find(sat);
  if (!s || !s->skip.empty() || s->trajectory.segments().empty()) return false;
  if (t < s->trajectory.start() || s->trajectory.end() < t) return false;
  const orbit::State st = s->trajectory.at(t, false);
  r = st.position;
  if (v) *v = st.velocity;
  return true;
}

void NetworkOrbits::positionsItrs(const time::Epoch& t, const std::vector<std::string>& sats,
                                  std::vector<std::optional<Eigen::Vector3d>>& r) const {
  r.assign(sats.size(), std::nullopt);
  std::optional<Eigen::Matrix3d> toItrs;
  for (std::size_t i = 0; i < sats.size(); ++i) {
    const NetworkSatellite* s = find(sats[i]);
    if (!s || !s->skip.empty()) continue;
    // Before the first propagation of the arc, the a priori fit's trajectory.
    const auto& traj = s->trajectory.segments().empty() ? s->aprioriFit.trajectory : s->trajectory;
    if (traj.segments().empty() || t < traj.start() || traj.end() < t) continue;
    if (!toItrs) toItrs = env_.itrsToGcrs(t).transpose();
    r[i] = *toItrs * traj.at(t, false).position;
  }
}

std::optional<double> NetworkOrbits::clock_s(const std::string& sat, const time::Epoch& t) const {
  const NetworkSatellite* s = find(sat);
  if (!s || !s->skip.empty()) return std::nullopt;
  const auto k = static_cast<std::ptrdiff_t>(std::lround((t - grid_.t0) / grid_.interval_s));
  if (k < 0 || k >= static_cast<std::ptrdiff_t>(grid_.count)) return std::nullopt;
  // The clock parameter of epoch k, carried to t (the emission, ~0.07 s earlier) with the a
  // priori rate: 1e-10 s/s x 0.07 s would otherwise leave 2 mm.
  const std::size_t ku = static_cast<std::size_t>(k);
  return s->clock_m[ku] / kC + s->clockRate * (t - grid_.at(ku));
}

Eigen::MatrixXd NetworkOrbits::positionPartials(const std::string& sat, const time::Epoch& t) const {
  const NetworkSatellite& s = sats_.at(sat);
  const orbit::State st = s.trajectory.at(t, true);
  Eigen::MatrixXd a(3, static_cast<Eigen::Index>(6 + s.estimated.size()));
  a.leftCols<6>() = st.phi.topRows<3>();
  for (std::size_t j = 0; j < s.estimated.size(); ++j)
    a.col(static_cast<Eigen::Index>(6 + j)) = st.s.block<3, 1>(0, static_cast<Eigen::Index>(s.estimated[j]));
  return a;
}

double NetworkOrbits::correct(const std::string& sat, const Eigen::VectorXd& dx) {
  NetworkSatellite& s = sats_.at(sat);
  s.x0.position += dx.segment<3>(0);
  s.x0.velocity += dx.segment<3>(3);
  for (std::size_t j = 0; j < s.estimated.size(); ++j)
    s.dynamics.forces.parameter(static_cast<Eigen::Index>(s.estimated[j])).value += dx(static_cast<Eigen::Index>(6 + j));
  return dx.segment<3>(0).norm();
}

}  // namespace michi::pod
