#pragma once
// The satellites of the network POD: per satellite its dynamic model, initial state and force
// parameters (the linearisation point), the propagated trajectory with its partials, and its
// clock per network epoch. As a detail::SatelliteSource it gives the observation model the
// current orbits and clocks; as the "orbit" parametrization (paper Table 5: initial state,
// ECOM, empirical accelerations) it gives the partials d(range)/d(parameter) through the
// variational equations and takes the corrections.
//
// A priori orbits (issue 10): the dynamic model fitted (pod::fitOrbit) to positions of a source
// that is never the truth compared later: the previous day's precise product propagated
// through the day, the broadcast orbits of the day, or a perturbed SP3 of `michi simulate`.
// A priori clocks: the source's clocks where they cover the day (linear between samples), else
// a linear fit of the last 6 h extrapolated (a previous day's product).
#include <Eigen/Core>

#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "force/environment.hpp"
#include "orbit/propagator.hpp"
#include "orbit/trajectory.hpp"
#include "pod/dynamics.hpp"
#include "pod/orbit_fit.hpp"
#include "pod/parameter_selection.hpp"
#include "pod/ppp_model.hpp"

namespace michi::pod {

// The network epochs: t0 + k * interval_s, k = 0 .. count - 1.
struct EpochGrid {
  time::Epoch t0;
  double interval_s = 300.0;
  std::size_t count = 0;
  time::Epoch at(std::size_t k) const { return t0 + static_cast<double>(k) * interval_s; }
  // The index of t (rounded), or nullopt outside the grid or off it by more than 1 s.
  std::optional<std::size_t> index(const time::Epoch& t) const;
};

// A priori clock samples of one satellite (s), from any source.
struct ClockSamples {
  std::vector<time::Epoch> t;
  std::vector<double> clock_s;
};

struct NetworkSatellite {
  std::string prn;
  SatelliteDynamics dynamics;     // parameter values = current estimates
  orbit::InitialState x0;         // current estimate (GCRS, at the middle of the arc)
  std::vector<std::size_t> estimated;  // indices of the estimated force parameters
  std::vector<double> forceApriori;    // their a priori values (constraints)
  std::vector<double> forceSigma;      // their a priori sigmas (0: free)
  orbit::Trajectory trajectory;
  std::vector<double> clock_m;    // c dt^s per grid epoch (current estimate)
  std::vector<bool> clockEstimated;  // per grid epoch, after a solution
  double clockRate = 0.0;         // a priori rate (s/s), for the emission-time offset
  OrbitFitResult aprioriFit;      // the fit that made the a priori
  // The a priori positions before the day on a long arc (NetworkOrbits::setLongArc), GCRS:
  // pseudo-observations of the orbit.
  std::vector<OrbitSample> longArcSamples;
  // Formal sigmas of x0 (position m, velocity m/s, GCRS) of the last solution with sigmas.
  Eigen::Matrix<double, 6, 1> x0Sigma = Eigen::Matrix<double, 6, 1>::Constant(std::nan(""));
  std::string skip;               // why not used ("" = used)
  // Names of the orbit parameters: x0.x .. x0.vz, then the estimated force parameters.
  std::vector<std::string> parameterNames() const;
};

class NetworkOrbits final : public detail::SatelliteSource {
 public:
  NetworkOrbits(EpochGrid grid, const force::EnvironmentProvider& env,
                orbit::PropagationOptions propagation)
      : grid_(grid), env_(env), propagation_(propagation) {}

  // The a priori orbit and clock of sat: dynamics fitted to samples (GCRS) over their span and
  // propagated over the arc; force parameters start from the fit's values, their constraints
  // (sigmas) pull to the model's a priori values, or to the fit's when constrainToFit.
  // A satellite whose fit fails is kept with skip set.
  void addSatellite(const std::string& prn, SatelliteDynamics aprioriDynamics,
                    const std::vector<OrbitSample>& samples, const ClockSamples& clocks,
                    SatelliteDynamics arcDynamics, const OrbitFitOptions& fit,
                    const std::vector<ParameterSigma>& sigmas, bool constrainToFit = false);

  // A long arc: the dynamics (propagation, force-model span) start `before_s` ahead of the arc,
  // and addSatellite keeps the a priori samples from there until `samplesUntil` (the day's
  // start: a previous day's product) as the satellite's longArcSamples.
  void setLongArc(double before_s, const time::Epoch& samplesUntil) {
    longArc_s_ = before_s;
    longArcUntil_ = samplesUntil;
  }
  // Where the force model's span and the propagation start (the arc start without a long arc).
  time::Epoch dynamicsStart() const { return arcStart() - longArc_s_; }
  double longArcBefore_s() const { return longArc_s_; }
  const time::Epoch& longArcUntil() const { return longArcUntil_; }

  // Integrates every used satellite from its current x0 and parameters over the arc (2
  // threads); a failed propagation sets skip.
  void propagate(int threads);

  // detail::SatelliteSource
  bool has(const std::string& sat) const override;
  bool stateGcrs(const std::string& sat, const time::Epoch& t, Eigen::Vector3d& r,
                 Eigen::Vector3d* v) const override;
  std::optional<double> clock_s(const std::string& sat, const time::Epoch& t) const override;
  std::string missing(const std::string& sat) const override;
  // The arc's positions rotated to the ITRS (one rotation for all of them).
  void positionsItrs(const time::Epoch& t, const std::vector<std::string>& sats,
                     std::vector<std::optional<Eigen::Vector3d>>& r) const override;

  // Partials of the satellite position at t w.r.t. its orbit parameters (3 x n, GCRS).
  Eigen::MatrixXd positionPartials(const std::string& sat, const time::Epoch& t) const;
  // Applies corrections dx (order of parameterNames()) to x0 and the force parameters.
  // Returns the largest position correction (m).
  double correct(const std::string& sat, const Eigen::VectorXd& dx);

  const EpochGrid& grid() const { return grid_; }
  std::map<std::string, NetworkSatellite>& satellites() { return sats_; }
  const std::map<std::string, NetworkSatellite>& satellites() const { return sats_; }
  const NetworkSatellite* find(const std::string& sat) const;
  time::Epoch arcStart() const { return grid_.t0; }
  time::Epoch arcEnd() const { return grid_.at(grid_.count - 1); }

 private:
  EpochGrid grid_;
  const force::EnvironmentProvider& env_;
  orbit::PropagationOptions propagation_;
  std::map<std::string, NetworkSatellite> sats_;
  double longArc_s_ = 0.0;
  time::Epoch longArcUntil_;
};

}  // namespace michi::pod
