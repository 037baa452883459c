#include "pod/orbit_fit.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "attitude/nominal_yaw.hpp"
#include "core/error.hpp"
#include "estim/normal_equations.hpp"
#include "force/eclipse.hpp"
#include "frames/orbit_frame.hpp"

namespace michi::pod {

namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

// Velocity at sample i from a Lagrange polynomial through the nearest 9 samples (the derivative
// of the interpolant at its node): good to ~1e-5 m/s at 15 min spacing, ample as a start value.
Eigen::Vector3d velocityAt(const std::vector<OrbitSample>& s, std::size_t i) {
  const std::size_t n = std::min<std::size_t>(9, s.size());
  std::size_t first = i >= n / 2 ? i - n / 2 : 0;
  first = std::min(first, s.size() - n);
  const double t0 = s[i].epoch.taiSeconds();
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  for (std::size_t j = first; j < first + n; ++j) {
    // d/dt L_j(t) at t = t_i.
    const double tj = s[j].epoch.taiSeconds();
    double d = 0.0;
    if (j == i) {
      for (std::size_t k = first; k < first + n; ++k)
        if (k != j) d += 1.0 / (t0 - s[k].epoch.taiSeconds());
    } else {
      d = 1.0 / (tj - t0);
      for (std::size_t k = first; k < first + n; ++k)
        if (k != j && k != i)
          d *= (t0 - s[k].epoch.taiSeconds()) / (tj - s[k].epoch.taiSeconds());
      // L_j'(t_i) = prod_{k != i, j}(t_i - t_k) / prod_{k != j}(t_j - t_k)
    }
    v += d * s[j].position;
  }
  return v;
}

struct Design {
  std::vector<Eigen::Index> columns;  // indices of estimated parameters in [x0 (6), force]
  std::vector<std::string> names;
};

Design estimatedColumns(const force::ForceModelSet& forces) {
  Design d;
  const char* x0[] = {"x0.x", "x0.y", "x0.z", "x0.vx", "x0.vy", "x0.vz"};
  for (Eigen::Index i = 0; i < 6; ++i) {
    d.columns.push_back(i);
    d.names.push_back(x0[i]);
  }
  for (Eigen::Index i = 0; i < forces.parameterCount(); ++i)
    if (forces.parameter(i).estimated) {
      d.columns.push_back(6 + i);
      d.names.push_back(forces.parameter(i).name);
    }
  return d;
}

double rms(double sumSquares, std::size_t n) { return n ? std::sqrt(sumSquares / n) : 0.0; }

// Residual statistics in R/A/C of the fitted orbit, beta angle, attitude modes, eclipse time.
void summarise(OrbitFitResult& r, const std::vector<OrbitSample>& samples,
               const SatelliteDynamics& dyn, const force::EnvironmentProvider& environment,
               double interval_s) {
  r.residuals.clear();
  r.used = r.rejected = 0;
  double betaSum = 0.0;
  r.betaMin_deg = 90.0;
  r.betaMax_deg = -90.0;
  bool ys = false, on = false;
  r.eclipse_s = 0.0;
  std::vector<std::shared_ptr<force::ForceModel>> radial;
  for (const auto& m : dyn.forces.models())
    if (m->name().starts_with("AntennaThrust") || m->name().starts_with("EarthRadiation"))
      radial.push_back(m);
  std::vector<double> radialSum(radial.size(), 0.0);
  for (const auto& s : samples) {
    const orbit::State st = r.trajectory.at(s.epoch, false);
    const frames::OrbitFrame frame(st.position, st.velocity);
    OrbitResidual res{s.epoch, frame.toRac(s.position - st.position), false};
    r.residuals.push_back(res);
    const force::Environment env = environment.at(s.epoch);
    const auto g = attitude::orbitGeometry(st.position, st.velocity, env.sun);
    const double beta = g.beta_rad * kRadToDeg;
    betaSum += beta;
    r.betaMin_deg = std::min(r.betaMin_deg, beta);
    r.betaMax_deg = std::max(r.betaMax_deg, beta);
    const attitude::Attitude att = dyn.attitude->at(s.epoch, st.position, st.velocity, env.sun);
    (att.mode == attitude::Mode::OrbitNormal ? on : ys) = true;
    const force::SatelliteState state{s.epoch, st.position, st.velocity, r.mass_kg, &att};
    for (std::size_t k = 0; k < radial.size(); ++k) {
      force::Acceleration a;
      radial[k]->accelerate(state, env, false, 0, a);
      radialSum[k] += a.a.dot(st.position.normalized());
    }
    if (force::shadowFactor(st.position, env) < 1.0) r.eclipse_s += interval_s;
  }
  r.betaMean_deg = samples.empty() ? 0.0 : betaSum / static_cast<double>(samples.size());
  r.mode = ys && on ? "YS+ON" : on ? "ON" : "YS";
  r.meanRadial_mps2.clear();
  for (std::size_t k = 0; k < radial.size() && !samples.empty(); ++k)
    r.meanRadial_mps2.emplace_back(radial[k]->name(),
                                   radialSum[k] / static_cast<double>(samples.size()));
}

// The conditions under which ECOM-type fits are known to degrade (Arnold et al. 2015; eclipse
// season: the attitude in the shadow and the SRP switch-off; small |beta|: noon and midnight
// turns), so a large RMS in the report carries its reason.
void flag(OrbitFitResult& r) {
  if (r.eclipse_s > 0.0)
    r.flags.push_back(fmt::format("eclipse season ({:.0f} min in shadow)", r.eclipse_s / 60.0));
  const double minAbsBeta = r.betaMin_deg * r.betaMax_deg <= 0.0
                                ? 0.0
                                : std::min(std::abs(r.betaMin_deg), std::abs(r.betaMax_deg));
  if (minAbsBeta < 4.0) r.flags.push_back("|beta| < 4 deg: noon/midnight turns");
  if (r.mode == "YS+ON") r.flags.push_back("attitude mode switch YS/ON in the arc");
  if (r.rejected > 0) r.flags.push_back(fmt::format("{} positions rejected", r.rejected));
}

}  // namespace

OrbitFitOptions OrbitFitOptions::fromConfig(const Config& root) {
  const Config f = root.section("fit");
  OrbitFitOptions o;
  o.maxIterations = static_cast<int>(f.getInt("max_iterations"));
  o.sigma_m = f.getDouble("sigma_m");
  o.outlierFactor = f.getDouble("outlier_factor");
  o.outlierFloor_m = f.getDouble("outlier_floor_m");
  o.minSamples = static_cast<std::size_t>(f.getInt("min_samples"));
  o.propagation.rtol = f.getDouble("rtol");
  o.parameterSigmas = parseParameterSigmas(f.getStrings("parameter_sigmas"));
  return o;
}

Eigen::MatrixXd positionPartials(const orbit::State& st, const std::vector<Eigen::Index>& columns) {
  Eigen::MatrixXd a(3, static_cast<Eigen::Index>(columns.size()));
  for (std::size_t c = 0; c < columns.size(); ++c) {
    const Eigen::Index k = columns[c];
    a.col(static_cast<Eigen::Index>(c)) = k < 6 ? Eigen::Vector3d(st.phi.block<3, 1>(0, k))
                                                : Eigen::Vector3d(st.s.block<3, 1>(0, k - 6));
  }
  return a;
}

OrbitFitResult fitOrbit(const std::string& sat, const std::vector<OrbitSample>& samples,
                        SatelliteDynamics& dyn, const force::EnvironmentProvider& environment,
                        const time::Epoch& start, const time::Epoch& end,
                        const OrbitFitOptions& options) {
  OrbitFitResult r;
  r.sat = sat;
  r.block = dyn.info.block;
  r.satellite = dyn.info.satellite;
  r.mass_kg = dyn.info.massKnown() ? dyn.info.mass_kg : 0.0;
  for (const auto& m : dyn.forces.models()) r.models.push_back(m->name());
  if (samples.size() < options.minSamples) {
    r.skipReason = fmt::format("only {} precise positions in the arc (at least {} needed)",
                               samples.size(), options.minSamples);
    return r;
  }
  const double interval_s =
      (samples.back().epoch - samples.front().epoch) / static_cast<double>(samples.size() - 1);
  // The initial epoch in the middle of the arc halves the lever arm of x0 errors.
  const std::size_t mid = samples.size() / 2;
  orbit::InitialState x0{samples[mid].epoch, samples[mid].position, velocityAt(samples, mid),
                         dyn.info.massKnown() ? dyn.info.mass_kg : 1000.0, sat};
  orbit::Propagator propagator(dyn.forces, environment, options.propagation);
  propagator.setAttitude(attitudeFunction(dyn));
  const Design design = estimatedColumns(dyn.forces);
  // A priori values and constraint sigmas of the estimated columns (x0: none).
  std::vector<double> apriori(design.columns.size(), 0.0), constraint(design.columns.size(), 0.0);
  for (std::size_t c = 0; c < design.columns.size(); ++c) {
    const Eigen::Index k = design.columns[c];
    apriori[c] = k < 3 ? x0.position(k) : k < 6 ? x0.velocity(k - 3) : dyn.forces.parameter(k - 6).value;
    if (k >= 6) constraint[c] = constraintSigma(design.names[c], options.parameterSigmas, sat);
  }
  r.designColumns.assign(design.columns.begin(), design.columns.end());
  std::vector<bool> rejected(samples.size(), false);
  double threshold = std::numeric_limits<double>::infinity();
  const Eigen::Matrix3d weight = Eigen::Matrix3d::Identity() / (options.sigma_m * options.sigma_m);
  try {
    for (r.iterations = 1; r.iterations <= options.maxIterations; ++r.iterations) {
      r.trajectory = propagator.propagate(x0, std::min(start, samples.front().epoch),
                                          std::max(end, samples.back().epoch));
      estim::NormalEquations ne(design.names);
      double ss = 0.0;
      std::size_t used = 0;
      for (std::size_t i = 0; i < samples.size(); ++i) {
        const orbit::State st = r.trajectory.at(samples[i].epoch, true);
        const Eigen::Vector3d l = samples[i].position - st.position;
        rejected[i] = l.norm() > threshold;
        if (rejected[i]) continue;
        ne.add(positionPartials(st, r.designColumns), l, weight);
        ss += l.squaredNorm();
        ++used;
      }
      // Pseudo-observations dx = a priori - current value, weight 1/sigma^2 (same unit weight
      // as the positions: sigma_m).
      for (std::size_t c = 6; c < design.columns.size(); ++c)
        if (constraint[c] > 0.0)
          ne.constrain(static_cast<Eigen::Index>(c),
                       apriori[c] - dyn.forces.parameter(design.columns[c] - 6).value,
                       1.0 / (constraint[c] * constraint[c]));
      const estim::Solution sol = ne.solve();
      r.normalInverse = sol.normalInverse;
      x0.position += sol.dx.segment<3>(0);
      x0.velocity += sol.dx.segment<3>(3);
      for (std::size_t c = 6; c < design.columns.size(); ++c)
        dyn.forces.parameter(design.columns[c] - 6).value += sol.dx(static_cast<Eigen::Index>(c));
      r.parameters.clear();
      for (std::size_t c = 0; c < design.columns.size(); ++c) {
        const Eigen::Index k = design.columns[c];
        const double value = k < 3 ? x0.position(k) : k < 6 ? x0.velocity(k - 3)
                                                            : dyn.forces.parameter(k - 6).value;
        r.parameters.push_back({design.names[c], value, sol.sigma(static_cast<Eigen::Index>(c)),
                                apriori[c], constraint[c]});
      }
      // Screening from the second iteration on, when the orbit is close.
      if (r.iterations >= 2)
        threshold = std::max(options.outlierFloor_m, options.outlierFactor * rms(ss, used));
      if (sol.dx.segment<3>(0).cwiseAbs().maxCoeff() < options.convergence_m && r.iterations >= 2) break;
    }
    r.iterations = std::min(r.iterations, options.maxIterations);
    r.trajectory = propagator.propagate(x0, std::min(start, samples.front().epoch),
                                        std::max(end, samples.back().epoch));
  } catch (const Error& e) {
    r.skipReason = std::string("fit failed: ") + e.what();
    return r;
  }
  summarise(r, samples, dyn, environment, interval_s);
  Eigen::Vector3d ss = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < samples.size(); ++i) {
    r.residuals[i].rejected = rejected[i];
    if (rejected[i]) {
      ++r.rejected;
      continue;
    }
    ss += r.residuals[i].rac.cwiseAbs2();
    ++r.used;
  }
  r.rmsRadial_m = rms(ss(0), r.used);
  r.rmsAlong_m = rms(ss(1), r.used);
  r.rmsCross_m = rms(ss(2), r.used);
  r.rms3d_m = rms(ss.sum(), r.used);
  r.fitted = true;
  flag(r);
  return r;
}

}  // namespace michi::pod
