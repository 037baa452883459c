#pragma once
// Which force-model parameters an orbit fit estimates, and their a priori constraints.
//
//  - Estimation: glob patterns of parameter names (fnmatch: "*", "?", "[...]"), e.g.
//    "PCGT.*.rho", "PCGT.sap.*" (config dynamics.estimate, michi fit --estimate): every
//    parameter of a satellite's force models whose name matches is estimated on top of those
//    its model estimates by default (ECOM, empirical accelerations). Patterns that match nothing
//    (PCGT patterns on a GPS satellite) are no error.
//  - Constraints: "PATTERN=SIGMA" (config fit.parameter_sigmas, michi fit --constrain), SIGMA
//    in the parameter's SI unit (m/s^2 for ECOM: 0.3 nm/s^2 = 3e-10; 1 for the dimensionless
//    PCGT optics): a pseudo-observation "parameter = its a priori value" with that standard
//    deviation on the normal equations of every iteration. The first matching pattern wins;
//    SIGMA <= 0 or "inf" leaves the parameter free. "SATS:PATTERN" applies to the satellites
//    whose PRN matches the glob SATS only: "J*:ECOM2.*=0" leaves QZSS free, "G*:ECOM2.B1*=3e-10"
//    constrains GPS (the paper's Table 5 treats GPS and QZSS differently).
#include <string>
#include <vector>

#include "force/force_model.hpp"

namespace michi::pod {

struct ParameterSigma {
  std::string pattern;
  double sigma = 0.0;
};

// fnmatch(3) of name against a glob pattern.
bool matchesPattern(const std::string& name, const std::string& pattern);

// Parses "PATTERN=SIGMA" items; throws Error naming the item otherwise.
std::vector<ParameterSigma> parseParameterSigmas(const std::vector<std::string>& items);

// The sigma of the first pattern matching name (and sat, for "SATS:PATTERN" items); 0 (free)
// when none does or its sigma <= 0.
double constraintSigma(const std::string& name, const std::vector<ParameterSigma>& sigmas,
                       const std::string& sat = "");

// Sets estimated = true on every parameter of forces matching one of patterns; returns how many
// parameters match.
int estimateMatching(force::ForceModelSet& forces, const std::vector<std::string>& patterns);

}  // namespace michi::pod
