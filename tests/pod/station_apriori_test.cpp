// The a priori positions of the stations a SINEX lacks (pod/station_apriori.hpp), on the real
// ESBC 2020-177 day (not in any SINEX here) with CODE's orbits and clocks standing in for the
// POD's a priori orbits. Independent reference: the static PPP marker position of the day
// (tests/pod/ppp_test.cpp kRtklib: RTKLIB and michi PPP agree to 1.3 cm).
#include "pod/station_apriori.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "io/rinex_obs.hpp"
#include "support/test_data.hpp"
#include "support/utc_scales.hpp"

namespace michi::pod::detail {

namespace {

constexpr const char* kObs = "obs/2020_177/ESBC00DNK_R_20201770000_01D_30S_MO.crx.gz";
constexpr const char* kCod = "sp3/2020_176-177/COD0MGXFIN_20201770000_01D_05M_ORB.SP3";
const Eigen::Vector3d kPpp(3582104.7675, 532590.1771, 5232755.1462);

struct Fixture {
  const time::TimeScales& scales = *test::realTimeScales();
  obs::PreciseEphemeris eph{{test::dataFile(kCod)}, {}, scales};
  PreciseSatelliteSource source{eph};
  io::RinexObsData data = io::readRinexObs(test::dataFile(kObs), scales, {});
  time::Epoch from = scales.fromYearDoy(2020, 177, 0.0, time::TimeScale::GPST);
  PppProgress quiet;
  PppResult res;
  Reporter rep{quiet, res};
  StationApriori make(const std::string& mode) const {
    SppOptions o;
    o.interval_s = 300.0;
    o.systems = "G";
    return StationApriori(mode, o, {}, source, scales, from, from + 86400.0);
  }
};

}  // namespace

TEST(StationApriori, SppOfTheStationsOwnCode) {
  MICHI_REQUIRE_DATA(kObs);
  MICHI_REQUIRE_DATA(kCod);
  Fixture f;
  f.res.station = "ESBC";
  const StationApriori a = f.make("spp");
  EXPECT_EQ(a.source(), "a priori orbits and clocks");
  const auto p = a(test::dataFile(kObs), f.data, f.rep);
  ASSERT_TRUE(p.has_value());
  // Measured 0.37 m from the PPP marker (the header is 0.85 m from it).
  EXPECT_LT((*p - kPpp).norm(), 0.8);
  ASSERT_EQ(f.res.warnings.size(), 1u);
  EXPECT_NE(f.res.warnings[0].find("a priori from its SPP"), std::string::npos) << f.res.warnings[0];
}

TEST(StationApriori, HeaderAndLeaveOut) {
  MICHI_REQUIRE_DATA(kObs);
  MICHI_REQUIRE_DATA(kCod);
  Fixture f;
  f.res.station = "ESBC";
  EXPECT_FALSE(f.make("header")(test::dataFile(kObs), f.data, f.rep).has_value());
  ASSERT_EQ(f.res.warnings.size(), 1u);
  EXPECT_NE(f.res.warnings[0].find("RINEX header"), std::string::npos);
  try {
    f.make("leave_out")(test::dataFile(kObs), f.data, f.rep);
    ADD_FAILURE() << "leave_out did not throw";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("ESBC not in the SINEX: left out"), std::string::npos) << e.what();
  }
}

TEST(StationApriori, NoEphemerisFallsBackToTheHeader) {
  // The day's observations with orbits of another window: no epoch solved, the header, warned.
  MICHI_REQUIRE_DATA(kObs);
  MICHI_REQUIRE_DATA(kCod);
  Fixture f;
  f.res.station = "ESBC";
  SppOptions o;
  o.interval_s = 300.0;
  o.systems = "G";
  const StationApriori a("spp", o, {}, f.source, f.scales, f.from + 2.0 * 86400.0, f.from + 3.0 * 86400.0);
  EXPECT_FALSE(a(test::dataFile(kObs), f.data, f.rep).has_value());
  ASSERT_EQ(f.res.warnings.size(), 1u);
  EXPECT_NE(f.res.warnings[0].find("a priori from the RINEX header"), std::string::npos) << f.res.warnings[0];
}

}  // namespace michi::pod::detail
