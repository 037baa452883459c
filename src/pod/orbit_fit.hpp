#pragma once
// Fitting the dynamic model to a precise orbit (Arnold et al. 2015's validation of ECOM2): the
// initial state and the force-model parameters of one satellite are estimated by iterated
// least squares (Gauss-Newton on the normal equations) from its SP3 positions, with the
// variational partials; outliers are screened.
#include <map>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "orbit/propagator.hpp"
#include "pod/dynamics.hpp"
#include "pod/parameter_selection.hpp"
#include "pod/precise_orbit.hpp"

namespace michi::pod {

struct OrbitFitOptions {
  int maxIterations = 10;
  double sigma_m = 0.01;            // a priori std of an SP3 coordinate
  double outlierFactor = 5.0;       // reject |residual| > factor * RMS (3D, after iteration 2)
  double outlierFloor_m = 0.05;     // never reject below this
  double convergence_m = 1e-4;      // stop when the largest position update of x0 is below
  std::size_t minSamples = 24;      // fewer: the satellite is skipped
  // A priori constraints of the estimated force-model parameters (fit.parameter_sigmas,
  // pod/parameter_selection.hpp): parameter = its value before the fit, with sigma.
  std::vector<ParameterSigma> parameterSigmas;
  orbit::PropagationOptions propagation;

  // From the config section "fit" (michi fit, michi calibrate's start fits).
  static OrbitFitOptions fromConfig(const Config& root);
};

struct FittedParameter {
  std::string name;
  double value = 0.0;
  double sigma = 0.0;
  double apriori = 0.0;          // the value before the fit (force parameters; x0: start value)
  double constraintSigma = 0.0;  // sigma of its a priori constraint (0: unconstrained)
};

struct OrbitResidual {
  time::Epoch epoch;
  Eigen::Vector3d rac = Eigen::Vector3d::Zero();  // observed - fitted, radial/along/cross, m
  bool rejected = false;
};

struct OrbitFitResult {
  std::string sat;
  bool fitted = false;
  std::string skipReason;
  std::string block;
  std::string satellite;       // QZSS name (QZS-1 ...), empty for GPS
  double mass_kg = 0.0;        // the mass the models used (0: unknown)
  std::vector<std::string> models;  // names of the force models (SRP/TRP a priori included)
  int iterations = 0;
  std::size_t used = 0, rejected = 0;
  double rms3d_m = 0.0, rmsRadial_m = 0.0, rmsAlong_m = 0.0, rmsCross_m = 0.0;
  double betaMean_deg = 0.0, betaMin_deg = 0.0, betaMax_deg = 0.0;
  std::string mode;          // "YS", "ON" or "YS+ON"
  double eclipse_s = 0.0;    // time in penumbra or umbra over the arc
  // Conditions known to degrade a fit, in words: "eclipse season (120 min in shadow)",
  // "|beta| < 4 deg: noon/midnight turns", "3 positions rejected", ...
  std::vector<std::string> flags;
  std::vector<FittedParameter> parameters;  // x0 (position, velocity) then the force parameters
  // The mean radial acceleration (m/s^2, outward positive) over the samples of the fitted orbit
  // of each a priori model that acts mainly radially (antenna thrust, Earth radiation), by
  // model name: what an estimated constant radial term is to be compared with.
  std::vector<std::pair<std::string, double>> meanRadial_mps2;
  std::vector<OrbitResidual> residuals;
  orbit::Trajectory trajectory;  // the fitted orbit (empty when not fitted)
  // The inverse of the last iteration's normal matrix (weights 1/sigma_m^2, constraints
  // included) and its columns in the trajectory's partials (0-5: the state, 6 + j: force
  // parameter j), so that a caller can estimate parameters common to several satellites
  // (fit_campaign's EOP).
  Eigen::MatrixXd normalInverse;
  std::vector<Eigen::Index> designColumns;
};

// The 3 x n partials of the position at st with respect to the estimated columns (0-5: the
// initial state, 6 + j: force parameter j; OrbitFitResult::designColumns).
Eigen::MatrixXd positionPartials(const orbit::State& st, const std::vector<Eigen::Index>& columns);

// Fits sat over [start, end] from samples (GCRS). Never throws for the satellite's own
// problems: they end up in skipReason.
OrbitFitResult fitOrbit(const std::string& sat, const std::vector<OrbitSample>& samples,
                        SatelliteDynamics& dynamics, const force::EnvironmentProvider& environment,
                        const time::Epoch& start, const time::Epoch& end,
                        const OrbitFitOptions& options);

}  // namespace michi::pod
