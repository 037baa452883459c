#pragma once
// The normal equations of the network POD: one parametrization per parameter family with the
// same hooks (register, design, constraints, update; architecture G4), the epoch-wise receiver
// and satellite clocks pre-eliminated (estim/sparse_normal_equations, model-reference 5.7) with
// a clock datum per connected part of each epoch, and the solution applied to the state. Not a
// public API.
#include <Eigen/Core>

#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "estim/parameters.hpp"
#include "estim/sparse_normal_equations.hpp"
#include "pod/network_eop.hpp"
#include "pod/network_orbits.hpp"
#include "pod/network_pod.hpp"
#include "pod/ppp_station.hpp"

namespace michi::pod::detail {

// One station of the network and its state.
struct NetworkStation {
  std::unique_ptr<PreparedStation> prepared;
  PppResult report;                 // statistics, position, ZTD, warnings (PPP's layout)
  int covarianceRow = -1;           // its X row in the coordinates' joint covariance
  std::vector<std::size_t> grid;    // local epoch -> network epoch
  bool fiducial = false;            // a priori from the SINEX: in the datum
  std::string name() const { return report.station.substr(0, 4); }
};

// What a thread forming normal equations keeps between the rows of one candidate: its code and
// phase share the orbit partials (one interpolation of the variational equations).
struct DesignCache {
  const Candidate* orbitRowOf = nullptr;
  Eigen::RowVectorXd orbitRow;
};

// One observation as the parametrizations see it.
struct ObservationRef {
  const NetworkStation& station;
  const Satellite& sat;
  const Candidate& c;
  bool phase;
  DesignCache& cache;
};

// An integer ambiguity fix as a condition on the float IF ambiguities (m):
// sum_k coefficient_k B(station_k, arc_k) = value_m (pod/ambiguity_resolution.hpp).
struct AmbiguityConstraint {
  std::vector<std::tuple<std::size_t, int, double>> terms;  // station index, arc, coefficient
  double value_m = 0.0;
};

class Parametrization {
 public:
  virtual ~Parametrization() = default;
  virtual const char* name() const = 0;
  // Adds the family's parameters that the used observations touch.
  virtual void registerParameters(estim::ParameterSet& ps) = 0;
  // Appends the partials of one observation (global index, coefficient).
  virtual void design(const ObservationRef& o, std::vector<int>& gi, std::vector<double>& gv) const = 0;
  // A priori constraints and datum conditions.
  virtual void constrain(estim::SparseNormalEquations& ne) const { (void)ne; }
  // Applies the corrections; returns the largest position-like correction (m), 0 if none.
  virtual double update(const Eigen::VectorXd& dx) = 0;
  // Parameters whose formal covariance the family reports, and the hook that takes it: cov is
  // the covariance of every family's sigmaIndices() in family order, this family's rows from
  // offset on.
  virtual std::vector<std::size_t> sigmaIndices() const { return {}; }
  virtual void storeCovariance(const Eigen::MatrixXd& cov, std::size_t offset) {
    (void)cov;
    (void)offset;
  }
};

// The EOP family (pod/network_eop.cpp): corrections accumulate in eop.
// join: the continuity condition with the previous day, if any.
std::unique_ptr<Parametrization> makeEarthOrientation(std::vector<NetworkStation>& stations,
                                                      EopCorrection& eop, std::optional<EopJoin> join);

struct NetworkSolveStats {
  double sigma0 = 0.0;
  std::size_t observations = 0;
  std::size_t parameters = 0;       // global parameters
  std::size_t epochParameters = 0;  // estimated epoch parameters (clocks), pre-eliminated
  double maxOrbit_m = 0.0, maxStation_m = 0.0;
  double normals_s = 0.0, solve_s = 0.0;  // wall time: forming the normal equations, solving
};

// The candidates of each network epoch: (station, [i, j)) per station observing it.
using EpochRanges = std::vector<std::vector<std::tuple<std::size_t, std::size_t, std::size_t>>>;

class NetworkNormals {
 public:
  NetworkNormals(const PodOptions& options, std::vector<NetworkStation>& stations,
                 NetworkOrbits& orbits);
  ~NetworkNormals();
  // Builds and solves the normal equations at the current linearisation and applies the
  // corrections to the stations and orbits.
  // withSigmas: also the formal sigmas of the families' reported parameters.
  NetworkSolveStats solveOnce(bool withSigmas = false);
  // The joint covariance (m^2) of the used stations' X Y Z (rows: NetworkStation::covarianceRow)
  // of the last solution with sigmas.
  const Eigen::MatrixXd& stationCovariance() const { return stationCovariance_; }
  // The EOP corrections (estimated = false when pod.estimate_eop is off).
  const EopCorrection& eop() const { return eop_; }
  // Fixed integers: conditions on the ambiguities of the next solutions (sigma in m).
  void setAmbiguityConstraints(std::vector<AmbiguityConstraint> c, double sigma_m);

 private:
  void addEpochs(const estim::ParameterSet& ps, estim::SparseNormalEquations& ne,
                 std::vector<std::vector<int>>& clockOf);
  void addEpochRange(const EpochRanges& ranges, std::size_t begin, std::size_t end,
                     estim::SparseNormalEquations& ne, std::vector<std::vector<int>>& clockOf) const;
  const PodOptions& options_;
  std::vector<NetworkStation>& stations_;
  NetworkOrbits& orbits_;
  std::vector<std::unique_ptr<Parametrization>> families_;
  Eigen::MatrixXd stationCovariance_;
  EopCorrection eop_;
};

}  // namespace michi::pod::detail
