// PPP with integer ambiguity resolution (PPP-AR) on real data: CCJ2 (Chichijima), 2021-07-29
// 00:00-00:59:30, 30 s, GPS+QZSS, with CODE's MGEX IAR products COM21684.EPH (SP3 with the
// clocks) + COM21684.BIA (code and phase OSBs; no QZSS phase biases: QZSS stays float).
//
// Independent reference: PRIDE PPP-AR's published kinematic fixed solution of the same hour,
// PrideLab/PRIDE-PPPAR example/results_ref/kinematic-1h-fixed-LAMBDA/kin_2021210_ccj2 (commit
// f20cb8b0b71bdd19bee60644293fe1fdd41c8c15; WUM0MGXRAP products, IGS14 ANTEX with
// TRM59800.00 SCIS, 7 deg mask, GPS+Galileo fixed): the mean of its 120 epoch positions
// X -4490605.1160 Y 3483895.0810 Z 2884928.3390 m (computed from the file, the 4-decimal X Y Z
// columns). michi has no calibration of CCJ2's antenna (TRM59800.00 SCIS is in no ANTEX file
// here, data/SOURCES.md): the receiver PCO/PCV are zero (warned), so the estimate is the IF
// phase centre, above the marker by the antenna's IF up offset. Its size from the PCOs PRIDE's
// header prints for TRM59800.00 SCIS (L1 86.54 mm, L2 115.88 mm up): IF up = 2.546 * 86.54 -
// 1.546 * 115.88 = 41.2 mm (the PCV is unknown here). The height is therefore only printed;
// the assertions are horizontal.
//
// Measured (2026-12-21): the OSB-corrected wide-lanes are integer (11 of 11 GPS arcs of > 10 min
// fixed, fractions < 0.05 cycle after the receiver bias, obs/observable_biases_test.cpp), but
// the narrow-lane floats scatter by 0.43 cycle about integers: CODE's 2021 products are IGS14
// (igs14.atx satellite PCOs; e.g. the IIF z offset 1501.8 mm there, 1421.5 mm in the igs20
// file used here: 0.75 narrow-lane cycle), their 5 min clocks are interpolated to 30 s (the
// GPS phase RMS 2.6 cm, QZSS 1.1 cm), and the receiver antenna is uncalibrated. In the static
// run the floats are precise (sigma 0.04-0.12 cycle) and the guard refuses the narrow-lane fix.
// So the static test asserts: the run completes, the wide-lanes are fixed, no narrow-lane is
// fixed (no wrong fix), the position stays the float one, within 10 cm horizontally of PRIDE's
// mean (measured: E +9.0 N -3.1 U(-PCO) -0.6 cm). PRIDE's mean is 3.35 cm from CCJ2 of the
// IGS20 weekly SINEX (igs20P2131, 2020:316, with its velocity); michi's static position 9.07 cm.
// The kinematic floats are less precise (0.07-0.41 cycle: the epoch positions take up part of
// the model errors): the guard judges only the three of sigma <= 0.1 cycle (scatter 0.18) and
// LAMBDA fixes 4 with ratio 3.3 (2026-12-21, the guard before looked at all floats and refused).
// Whether those integers are right is judged by PRIDE's independent fixed solution: a right
// fix moves the kinematic mean to within 3 cm of it horizontally (float: E +8.0 N -0.8 cm;
// fixed: E +1.0 N +2.1 cm), and the phase RMS does not grow (2.345 -> 2.351 cm).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <fmt/format.h>

#include <iostream>

#include "core/error.hpp"
#include "frames/geodetic.hpp"
#include "io/bias_sinex.hpp"
#include "io/sinex.hpp"
#include "pod/ppp.hpp"
#include "support/real_environment.hpp"
#include "support/test_data.hpp"
#include "support/text_edit.hpp"

namespace michi::pod {

namespace {

constexpr const char* kObs = "obs/2021_210/ccj22100.21o";
constexpr const char* kEph = "sp3/code_mgex_2021_207-211/COM21684.EPH";
constexpr const char* kBia = "sp3/code_mgex_2021_207-211/COM21684.BIA";
constexpr const char* kWhuBia = "sp3/wum_2019365-2020002/WHU0MGXFIN_20200010000_01D_01D_ABS.BIA.Z";
constexpr const char* kAtxGps = "antex/sidereon_igs20_gps_sats_plus_TRM59800_LEIAR20.atx";
constexpr const char* kAtx = "antex/orekit_igs20-small.atx";
constexpr const char* kBlq = "tides/OLOAD_GO.BLQ";

const Eigen::Vector3d kPrideKinematicMean(-4490605.1160, 3483895.0810, 2884928.3390);
// IF up offset of TRM59800.00 SCIS from the L1/L2 PCOs in PRIDE's kin_ header (see above).
constexpr double kMissingPcoUp_m = 0.0412;

#define MICHI_REQUIRE_CCJ2_DATA() \
  do {                            \
    MICHI_REQUIRE_ENVIRONMENT();  \
    MICHI_REQUIRE_DATA(kObs);     \
    MICHI_REQUIRE_DATA(kEph);     \
    MICHI_REQUIRE_DATA(kBia);     \
    MICHI_REQUIRE_DATA(kAtxGps);  \
    MICHI_REQUIRE_DATA(kAtx);     \
  } while (0)

PppInputs ccj2Inputs() {
  PppInputs in;
  in.observations = test::dataFile(kObs);
  in.sp3 = {test::dataFile(kEph)};
  in.antennas = {test::dataFile(kAtxGps), test::dataFile(kAtx)};
  in.blq = test::dataFile(kBlq);
  in.biases = {test::dataFile(kBia)};
  return in;
}

PppOptions arOptions(bool kinematic) {
  PppOptions o;
  o.kinematic = kinematic;
  o.interval_s = 30.0;
  o.elevationMask_deg = 7.0;  // PRIDE's
  o.ztdModel = std::string("linear");  // (not = "..": GCC 12 false -Wrestrict)
  o.ztdInterval_s = 3600.0;
  o.ar.enabled = true;
  o.ar.ttffStep_s = 0.0;
  return o;
}

// Position minus PRIDE's kinematic mean, E N U (m), with the missing PCO added back to U.
Eigen::Vector3d minusPride(const Eigen::Vector3d& p) {
  const frames::Geodetic g = frames::ecefToGeodetic(kPrideKinematicMean);
  Eigen::Vector3d d = frames::ecefToEnu(g, p - kPrideKinematicMean);
  d.z() -= kMissingPcoUp_m;
  return d;
}


// The wide-lanes of the 11 GPS arcs with every OSB fixed, QZSS float, the position within 10 cm
// horizontally of PRIDE's mean, a narrow-lane fix (if any) within 3 cm.
void expectWideLanesAndPosition(const PppResult& r) {
  ASSERT_TRUE(r.ar.attempted);
  EXPECT_EQ(r.ar.ambiguities, 16u);  // 12 GPS + 4 QZSS arcs: QZSS has no phase OSB, stays float
  EXPECT_EQ(r.ar.integerArcs, 11u);
  EXPECT_EQ(r.ar.wideLaneFixed, 11u);
  ASSERT_TRUE(r.ar.floatSatellites.count("J01"));
  EXPECT_NE(r.ar.floatSatellites.at("J01").find("L1C"), std::string::npos);
  ASSERT_TRUE(r.ar.narrowLaneScatter_cycles.count("G"));
  const Eigen::Vector3d d = minusPride(r.position_m);
  std::cout << fmt::format("{}: minus PRIDE E {:.4f} N {:.4f} U(-PCO) {:.4f} m\n", r.kinematic ? "kinematic" : "static",
                           d.x(), d.y(), d.z());
  EXPECT_LT(d.head<2>().norm(), 0.10);
  if (r.ar.narrowLaneFixed > 0) {
    EXPECT_LT(d.head<2>().norm(), 0.03);  // a right fix is within 3 cm
    EXPECT_LT(r.phaseRms_m, 1.05 * r.ar.floatPhaseRms_m);
  }
}

// The static run: floats precise and 0.4 cycle off integers, so the guard refuses them.
void expectGuardedResult(const PppResult& r) {
  expectWideLanesAndPosition(r);
  EXPECT_GT(r.ar.narrowLaneScatter_cycles.at("G"), 0.3);
  EXPECT_EQ(r.ar.narrowLaneFixed, 0u) << "a narrow-lane fix on floats 0.4 cycle off integers is a wrong fix";
  EXPECT_DOUBLE_EQ(r.ar.fixedFraction, 0.0);
  EXPECT_LT((r.position_m - r.ar.floatPosition_m).norm(), 1e-6);
}

}  // namespace

TEST(PppAr, Ccj2StaticWideLanesFixedNarrowLanesGuarded) {
  MICHI_REQUIRE_CCJ2_DATA();
  const PppResult r = runPpp(ccj2Inputs(), arOptions(false), test::realEnvironment());
  expectGuardedResult(r);
  // The distance to CCJ2 of the IGS20 weekly SINEX (2020:316, 8.5 months older; the velocity
  // applied by positionAt).
  MICHI_REQUIRE_DATA("sinex/igs20P2131_wocov.snx");
  const io::SinexData snx = io::readSinex(test::dataFile("sinex/igs20P2131_wocov.snx"));
  const auto p = snx.positionAt("CCJ2", r.first, true);
  ASSERT_TRUE(p);
  std::cout << fmt::format("PRIDE mean - IGS20 SINEX: {:.4f} m; michi - IGS20 SINEX: {:.4f} m\n",
                           (kPrideKinematicMean - *p).norm(), (r.position_m - *p).norm());
  EXPECT_LT((kPrideKinematicMean - *p).norm(), 0.10);
}

TEST(PppAr, Ccj2KinematicWideLanesFixedNarrowLanesCloseToPride) {
  MICHI_REQUIRE_CCJ2_DATA();
  const PppResult r = runPpp(ccj2Inputs(), arOptions(true), test::realEnvironment());
  expectWideLanesAndPosition(r);
  EXPECT_GE(r.kinematicPositions.size(), 118u);  // 119 of the 120 epochs have used observations
  EXPECT_EQ(r.ar.floatKinematic.size(), r.kinematicPositions.size());
}

// Bad input (acceptance 4): the run completes and the satellites concerned stay float.
TEST(PppAr, BiasFileOfAnotherDayLeavesEverythingFloat) {
  MICHI_REQUIRE_CCJ2_DATA();
  MICHI_REQUIRE_DATA(kWhuBia);
  PppInputs in = ccj2Inputs();
  in.biases = {test::dataFile(kWhuBia)};
  const PppResult r = runPpp(in, arOptions(false), test::realEnvironment());
  EXPECT_EQ(r.ar.integerArcs, 0u);
  EXPECT_EQ(r.ar.narrowLaneFixed, 0u);
  bool said = false;
  for (const auto& w : r.warnings) said = said || (w.find("does not cover") != std::string::npos &&
                                                   w.find("2020:001:00000-2020:001:86400") != std::string::npos);
  EXPECT_TRUE(said) << "the message names the file's span";
}

// Another product: WHU's phase biases (phase OSBs only, no code OSBs; 2020-001) moved to the
// day of the observations. Without the code OSBs the MW and the IF code of michi's C1C/C2W
// observations are not in the product's convention: every GPS arc stays float, named.
TEST(PppAr, BiasFileOfAnotherProductStaysFloat) {
  MICHI_REQUIRE_CCJ2_DATA();
  MICHI_REQUIRE_DATA(kWhuBia);
  const io::BiasSinexData whu = io::readBiasSinex(test::dataFile(kWhuBia));
  const auto moved = test::tempDir("ppp_ar_other_product") / "WHU_moved.BIA";
  io::BiasSinexData d = whu;
  d.start = {2021, 210, 0};
  d.end = {2021, 211, 0};
  for (auto& b : d.biases) {
    b.start = d.start;
    b.end = d.end;
  }
  io::writeBiasSinex(moved, d, 4, 3);
  PppInputs in = ccj2Inputs();
  in.biases = {moved};
  const PppResult r = runPpp(in, arOptions(false), test::realEnvironment());
  EXPECT_EQ(r.ar.integerArcs, 0u);
  EXPECT_EQ(r.ar.narrowLaneFixed, 0u);
  ASSERT_TRUE(r.ar.floatSatellites.count("G01"));
  EXPECT_NE(r.ar.floatSatellites.at("G01").find("C1C C2W"), std::string::npos) << r.ar.floatSatellites.at("G01");
  EXPECT_GT(r.epochs, 100u);
}

TEST(PppAr, SatelliteWithoutBiasOrObservableStaysFloat) {
  MICHI_REQUIRE_CCJ2_DATA();
  std::ifstream f(test::dataFile(kBia));
  std::string text, line;
  while (std::getline(f, line)) {
    // G08: every record removed; G01: its L2W phase OSB removed (a missing observable).
    if (line.rfind(" OSB  G072 G08", 0) == 0) continue;
    if (line.rfind(" OSB  G063 G01           L2W", 0) == 0) continue;
    text += line + "\n";
  }
  PppInputs in = ccj2Inputs();
  in.biases = {test::writeTempFile("ppp_ar_bad_bias", "COM21684_edited.BIA", text)};
  const PppResult r = runPpp(in, arOptions(false), test::realEnvironment());
  ASSERT_TRUE(r.ar.floatSatellites.count("G08"));
  EXPECT_NE(r.ar.floatSatellites.at("G08").find("no bias"), std::string::npos);
  ASSERT_TRUE(r.ar.floatSatellites.count("G01"));
  EXPECT_NE(r.ar.floatSatellites.at("G01").find("L2W"), std::string::npos) << r.ar.floatSatellites.at("G01");
  EXPECT_EQ(r.ar.integerArcs, 9u);  // 11 without G01's and G08's arcs
  EXPECT_GT(r.epochs, 100u);
}

TEST(PppAr, ArWithoutBiasesIsAnError) {
  MICHI_REQUIRE_CCJ2_DATA();
  PppInputs in = ccj2Inputs();
  in.biases.clear();
  EXPECT_THROW(runPpp(in, arOptions(false), test::realEnvironment()), Error);
}

}  // namespace michi::pod
