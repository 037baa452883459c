#pragma once
// PPP internals (pod/ppp.cpp): one least-squares solution on the used observations (normal
// equations with the receiver clock, and in kinematic mode the position, pre-eliminated per
// epoch, model-reference 5.7) and the residual screening. Not a public API.
#include <Eigen/Core>

#include <cstddef>
#include <string>
#include <vector>

#include "pod/ppp.hpp"
#include "pod/ppp_model.hpp"

namespace michi::pod::detail {

// The fixed inputs of a solution.
struct SolveContext {
  const PppOptions& opt;
  const std::string& station;
  const std::vector<EpochGeometry>& epochs;
  const ParameterBins& bins;
  double zhd;  // a priori ZHD, for the total ZTD of the result
};

// Builds and solves the normal equations at the current linearisation and applies the
// corrections to st. Sets res.parameters and res.sigma0 (and, wantCovariance, res.covariance
// and res.ztd); adds to res.solveSeconds. Returns the largest position correction (m).
double solveOnce(const SolveContext& ctx, const std::vector<Satellite>& sats,
                 const std::vector<Candidate>& cand, State& st, bool wantCovariance,
                 PppResult& res);

// The covariance (m^2, sigma0^2 N^-1) of the float ambiguities of the used arcs at the current
// linearisation, with the satellites fixed (the station's part of the normal equations: the
// network's ambiguity resolution takes it per station). arcs: the arc ids, in matrix order.
struct AmbiguityCovariance {
  std::vector<int> arcs;
  Eigen::MatrixXd covariance;
};
AmbiguityCovariance ambiguityCovariance(const SolveContext& ctx, const std::vector<Satellite>& sats,
                                        const std::vector<Candidate>& cand);

// One screening round on the converged linearisation: per kind, the normalised residual
// r = |v| sqrt(p) and its RMS s over the used observations; per epoch the worst observation
// with r > outlierFactor * s (and |v| > 3 RMS of the kind) is rejected. Returns the number
// rejected.
std::size_t screenOnce(const PppOptions& opt, std::vector<Candidate>& cand);

}  // namespace michi::pod::detail
