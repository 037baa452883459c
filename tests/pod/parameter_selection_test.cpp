// Estimated force-model parameters chosen by name pattern, and their a priori constraints
// (pseudo-observations on the orbit fit's normal equations; the seed paper's Table 5 constrains
// GPS ECOM parameters to a priori values with sigma = 0.3 nm/s^2).
#include "pod/parameter_selection.hpp"

#include <gtest/gtest.h>

#include "core/config.hpp"
#include "core/error.hpp"
#include "pod/fit_campaign.hpp"
#include "pod/orbit_fit.hpp"
#include "pod/fit_support.hpp"
#include "support/real_environment.hpp"

namespace michi::pod {
namespace {

using test_support::factory;
using test_support::kWum097;


const auto indexOf = test_support::parameterIndex;

}  // namespace

TEST(ParameterSelection, PatternsAndSigmas) {
  EXPECT_TRUE(matchesPattern("PCGT.mli.rho", "PCGT.*.rho"));
  EXPECT_TRUE(matchesPattern("PCGT.sap.delta", "PCGT.sap.*"));
  EXPECT_FALSE(matchesPattern("PCGT.sap.delta", "PCGT.*.rho"));
  EXPECT_FALSE(matchesPattern("ECOM2.D0", "ECOM.*"));  // ECOM2.D0 is not ECOM.<x>
  EXPECT_TRUE(matchesPattern("ECOM2.D0", "ECOM*"));
  const auto s = parseParameterSigmas({"PCGT.sap.*=0.05", "PCGT.*=0.2", "ECOM.*=3e-10", "x*=0"});
  ASSERT_EQ(s.size(), 4u);
  EXPECT_DOUBLE_EQ(constraintSigma("PCGT.sap.rho", s), 0.05);  // first match wins
  EXPECT_DOUBLE_EQ(constraintSigma("PCGT.mli.rho", s), 0.2);
  EXPECT_DOUBLE_EQ(constraintSigma("ECOM.BC", s), 3e-10);
  EXPECT_DOUBLE_EQ(constraintSigma("xyz", s), 0.0);        // sigma 0: free
  EXPECT_DOUBLE_EQ(constraintSigma("ECOM2.D0", s), 0.0);   // no match: free
  // "SATS:PATTERN" items apply to the satellites whose PRN matches SATS only.
  const auto q = parseParameterSigmas({"J*:ECOM2.*=0", "G0[1-3]:ECOM2.B1*=1e-10", "ECOM2.B1*=3e-10"});
  EXPECT_DOUBLE_EQ(constraintSigma("ECOM2.B1C", q, "J01"), 0.0);    // QZSS free
  EXPECT_DOUBLE_EQ(constraintSigma("ECOM2.B1C", q, "G02"), 1e-10);  // its own item first
  EXPECT_DOUBLE_EQ(constraintSigma("ECOM2.B1C", q, "G05"), 3e-10);  // the general item
  EXPECT_DOUBLE_EQ(constraintSigma("ECOM2.B1C", q), 3e-10);         // no satellite given
  EXPECT_DOUBLE_EQ(constraintSigma("ECOM2.D0", q, "G02"), 0.0);
  EXPECT_THROW(parseParameterSigmas({"ECOM.*"}), Error);
  EXPECT_THROW(parseParameterSigmas({"ECOM.*=abc"}), Error);
  EXPECT_THROW(parseParameterSigmas({"=1"}), Error);
  // The configuration's defaults parse (empty lists).
  EXPECT_TRUE(parseParameterSigmas(Config::defaults().section("fit").getStrings("parameter_sigmas"))
                  .empty());
  EXPECT_TRUE(Config::defaults().section("dynamics").getStrings("estimate").empty());
}

TEST(ParameterSelection, EstimatePatternsSwitchOnThePcgtOptics) {
  MICHI_REQUIRE_ENVIRONMENT();
  MICHI_REQUIRE_DATA(kWum097);
  const auto sp3 = io::readSp3(test::dataFile(kWum097), *test::realTimeScales());
  const auto start = sp3.epochs.front().time, end = sp3.epochs.back().time;
  SatelliteDynamics d = factory().make("J02", start, end, "apriori+ecom5");
  const Eigen::Index rho = indexOf(d.forces, "PCGT.sap.rho");
  ASSERT_GE(rho, 0);
  EXPECT_FALSE(d.forces.parameter(rho).estimated);  // a priori only by default
  // QZS-2: the materials that carry force: mli, radiator, sli (bus, hat), sap (array front;
  // sap_back is never lit in yaw steering and has no parameter) -> 4 rho.
  EXPECT_EQ(estimateMatching(d.forces, {"PCGT.*.rho"}), 4);
  EXPECT_TRUE(d.forces.parameter(rho).estimated);
  EXPECT_FALSE(d.forces.parameter(indexOf(d.forces, "PCGT.sap.delta")).estimated);
  EXPECT_EQ(estimateMatching(d.forces, {"nothing.*"}), 0);
}

// Closed loop: positions simulated with ECOM2 D0 = -100 nm/s^2, the fit started at D0 = 0 (its
// a priori). A tight constraint holds D0 at the a priori (and the orbit then misfits); a loose
// one leaves the unconstrained solution.
TEST(ParameterSelection, ConstraintHoldsOrFreesAParameter) {
  MICHI_REQUIRE_ENVIRONMENT();
  MICHI_REQUIRE_DATA(kWum097);
  const test_support::ClosedLoop loop = test_support::simulateEcom2("G01", -100e-9);
  const auto& [start, end, simulated] = loop;
  const Eigen::Index d0 = indexOf(factory().make("G01", start, end, "ecom2").forces, "ECOM2.D0");
  ASSERT_GE(d0, 0);

  auto fit = [&](const std::vector<std::string>& sigmas, double& d0Fitted) {
    SatelliteDynamics dyn = factory().make("G01", start, end, "ecom2");
    EXPECT_DOUBLE_EQ(dyn.forces.parameter(d0).value, 0.0);
    OrbitFitOptions o;
    o.parameterSigmas = parseParameterSigmas(sigmas);
    const OrbitFitResult r = fitOrbit("G01", simulated, dyn, test::realEnvironment(), start, end, o);
    EXPECT_TRUE(r.fitted) << r.skipReason;
    d0Fitted = dyn.forces.parameter(d0).value;
    for (const auto& p : r.parameters)
      if (p.name == "ECOM2.D0") {
        EXPECT_DOUBLE_EQ(p.apriori, 0.0);
        EXPECT_DOUBLE_EQ(p.constraintSigma, o.parameterSigmas.empty() ? 0.0 : o.parameterSigmas[0].sigma);
      }
    return r;
  };
  double freeD0 = 0, loose = 0, tight = 0;
  const OrbitFitResult rFree = fit({}, freeD0);
  const OrbitFitResult rLoose = fit({"ECOM2.D0=1e-6"}, loose);  // 1000 nm/s^2
  const OrbitFitResult rTight = fit({"ECOM2.D0=1e-14", "ECOM2.*=1"}, tight);
  EXPECT_NEAR(freeD0, -100e-9, 1e-12);
  EXPECT_NEAR(loose, freeD0, 1e-12);
  EXPECT_LT(rLoose.rms3d_m, 1e-4);
  // Tight: D0 held at 0 to < 0.1 nm/s^2 (the 100 nm/s^2 signal goes into the residuals and the
  // other parameters).
  EXPECT_LT(std::abs(tight), 1e-10);
  EXPECT_GT(rTight.rms3d_m, 100.0 * rLoose.rms3d_m);
}

}  // namespace michi::pod
