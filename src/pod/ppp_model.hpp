#pragma once
// PPP internals (pod/ppp.cpp): the candidate observations, the estimated state, the parameter
// bins and the observation model of one epoch (model-reference 5.2-5.4). Not a public API.
#include <Eigen/Core>

#include <chrono>
#include <cstddef>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "attitude/attitude_law.hpp"
#include "force/environment.hpp"
#include "io/antex.hpp"
#include "obs/precise_ephemeris.hpp"
#include "pod/ppp.hpp"
#include "time/epoch.hpp"

namespace michi::pod::detail {

using Clock = std::chrono::steady_clock;

// Wall time since a, in seconds.
double secondsSince(Clock::time_point a);

// Where the observation model takes the satellites from: precise products (PPP: SP3 + clock
// files) or the orbits and clocks being estimated (the network POD).
class SatelliteSource {
 public:
  virtual ~SatelliteSource() = default;
  // Orbit and clock known for sat ("G05")?
  virtual bool has(const std::string& sat) const = 0;
  // GCRS position (m) of the centre of mass at t (GPST), and its GCRS velocity (m/s) when
  // asked; false when there is none at t.
  virtual bool stateGcrs(const std::string& sat, const time::Epoch& t, Eigen::Vector3d& r,
                         Eigen::Vector3d* v = nullptr) const = 0;
  // Satellite clock offset (s) at t (no relativistic term); nullopt when none.
  virtual std::optional<double> clock_s(const std::string& sat, const time::Epoch& t) const = 0;
  // Why has(sat) is false, for the warning ("no orbit", "no clock").
  virtual std::string missing(const std::string& sat) const = 0;
  // ITRS positions (m) of the centres of mass of sats at t (nullopt where none), for geometry
  // before the estimation (the preprocessing's elevations); resizes r.
  virtual void positionsItrs(const time::Epoch& t, const std::vector<std::string>& sats,
                             std::vector<std::optional<Eigen::Vector3d>>& r) const = 0;
};

// The precise products of PPP: SP3 orbits (ITRS, rotated to GCRS with the environment) and
// clocks.
class PreciseSatelliteSource final : public SatelliteSource {
 public:
  // The environment (for ITRS -> GCRS) may be given later, before the first stateGcrs().
  explicit PreciseSatelliteSource(const obs::PreciseEphemeris& eph,
                                  const force::EnvironmentProvider* env = nullptr)
      : eph_(eph), env_(env) {}
  void setEnvironment(const force::EnvironmentProvider* env) { env_ = env; }
  bool has(const std::string& sat) const override { return eph_.hasOrbit(sat) && eph_.hasClock(sat); }
  bool stateGcrs(const std::string& sat, const time::Epoch& t, Eigen::Vector3d& r,
                 Eigen::Vector3d* v) const override;
  std::optional<double> clock_s(const std::string& sat, const time::Epoch& t) const override {
    return eph_.clock(sat, t);
  }
  std::string missing(const std::string& sat) const override {
    return eph_.hasOrbit(sat) ? "clock in the products" : "orbit in the products";
  }
  // The SP3 positions themselves (no environment needed).
  void positionsItrs(const time::Epoch& t, const std::vector<std::string>& sats,
                     std::vector<std::optional<Eigen::Vector3d>>& r) const override {
    eph_.positions(t, sats, r);
  }

 private:
  const obs::PreciseEphemeris& eph_;
  const force::EnvironmentProvider* env_;
};

// One satellite's fixed models: attitude law and antenna.
struct Satellite {
  std::string prn;
  char system = 'G';
  std::shared_ptr<const attitude::AttitudeLaw> law;
  const io::Antenna* antenna = nullptr;  // nullptr: zero PCO/PCV (warned)
  Eigen::Vector3d pcoBody = Eigen::Vector3d::Zero();
  double windup = 0.0;  // last wind-up (cycles), continuous along the ambiguity arc
  bool windupStarted = false;
  int windupArc = -1;   // the arc of that value: a new arc starts from the principal value
};

// One IF observation offered to the estimator, and its current linearisation.
struct Candidate {
  std::size_t epoch = 0;  // processing epoch index
  std::size_t sat = 0;    // index into satellites
  int arc = 0;
  double code_m = 0.0, phase_m = 0.0;  // observed IF
  // Current model (recomputed each iteration).
  double codeModel = 0.0, phaseModel = 0.0;  // geometric part + corrections, no estimated terms
  double zhd = 0.0;
  Eigen::Vector3d e = Eigen::Vector3d::Zero();  // unit receiver -> satellite, ITRS
  Eigen::Vector3d eGcrs = Eigen::Vector3d::Zero();  // the same in GCRS (orbit partials)
  time::Epoch emission;                          // signal emission (GPST)
  double mw = 0.0, mgN = 0.0, mgE = 0.0;       // partials: ZWD, gradient N, gradient E
  double elevation = 0.0;
  double pCode = 0.0, pPhase = 0.0;            // weights
  double lCode = 0.0, lPhase = 0.0;            // O - C with the current estimates
  bool modelled = false;
  bool windupAdvanced = false;  // the model advanced its arc's wind-up here (orbit and clock at
                                // the epoch; below the elevation mask too): where it starts
  std::string skip;  // why not modelled: "elevation mask", "no orbit at epoch", "no clock at epoch"
  bool codeUsed = true, phaseUsed = true;
  std::string codeFlag, phaseFlag;
};

// Estimated quantities (the linearisation point).
struct State {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // marker, ITRS (static)
  std::vector<Eigen::Vector3d> epochOffset;            // kinematic: marker offsets per epoch
  std::vector<double> clock_m;                         // c dt_r per epoch
  std::vector<bool> clockSet;
  std::vector<double> zwd_m;                           // per piece
  std::vector<Eigen::Vector2d> gradient_m;             // N, E per piece
  double isb_m = 0.0;
  std::map<int, double> ambiguity_m;
};

struct EpochGeometry {
  time::Epoch t;  // nominal (receiver clock) epoch
  force::Environment env;  // at t
  Eigen::Vector3d displacement = Eigen::Vector3d::Zero();  // solid + ocean + pole, ITRS
  double mjd = 0.0;
};

// Weights of the ZWD parameters at an epoch: (index, weight) of the one or two parameters.
struct ZtdWeights {
  std::size_t k0, k1;
  double w0, w1;
};

// The time bins of the ZWD and gradient parameters over the processed epochs. ZWD parameters:
// piecewise constant, one per piece; or piecewise linear (continuous), one per node at the
// piece boundaries (nPieces + 1), with hat-function partials.
class ParameterBins {
 public:
  ParameterBins(const std::vector<EpochGeometry>& epochs, const PppOptions& opt);
  std::size_t ztdCount() const { return nZtd_; }
  std::size_t gradientCount() const { return nGrad_; }
  bool ztdLinear() const { return ztdLinear_; }
  ZtdWeights ztdWeights(std::size_t e) const;
  std::size_t gradBin(std::size_t e) const;

 private:
  double since(std::size_t e) const { return epochs_[e].t - epochs_.front().t; }
  std::size_t ztdBin(std::size_t e) const;

  const std::vector<EpochGeometry>& epochs_;
  double ztdInterval_s_, gradientInterval_s_;
  bool ztdLinear_;
  std::size_t nPieces_ = 0, nZtd_ = 0, nGrad_ = 0;
};

// The fixed inputs of the observation model.
struct ModelContext {
  const PppOptions& opt;
  const SatelliteSource& source;
  const force::EnvironmentProvider& env;
  const io::Antenna* rcvAnt;        // nullptr: zero receiver PCO/PCV
  Eigen::Vector3d arpOffset;        // ARP - marker, ITRS
  double zhd;                       // Saastamoinen ZHD with the GPT pressure
  double lambdaNl;                  // IF narrow-lane wavelength
  double sinMask;                   // sin(elevation mask)
  const ParameterBins& bins;
};

// The observations and the state the model works on.
struct ModelData {
  const std::vector<EpochGeometry>& epochs;
  std::vector<Satellite>& sats;
  std::vector<Candidate>& cand;
  State& st;
};

// Computes codeModel/phaseModel (everything but the estimated terms), partials and weights
// of every candidate at the current state, then the O - C with the estimates. Adds to
// res.observationsModelled and res.modelSeconds.
void modelAll(const ModelContext& ctx, const ModelData& d, PppResult& res);

// Calls f(i, j) for every epoch's candidate range [i, j) (candidates sorted by epoch).
template <class F>
void forEachEpoch(const std::vector<Candidate>& cand, F&& f) {
  std::size_t i = 0;
  while (i < cand.size()) {
    const std::size_t e = cand[i].epoch;
    std::size_t j = i;
    while (j < cand.size() && cand[j].epoch == e) ++j;
    f(i, j);
    i = j;
  }
}

}  // namespace michi::pod::detail
