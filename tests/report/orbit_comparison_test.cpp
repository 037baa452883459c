// Orbit comparison on real products.
//
// Reference values: tests/report/orbit_comparison_reference.py (numpy, its own SP3 parser, the
// RAC frame from 4th-order finite differences of A's SP3 positions + omega x r; see its header
// for why 0.01 mm is the expected agreement), run as
//   orbit_comparison_reference.py GRG0MGXFIN_20201770000_01D_15M_ORB.SP3.gz
//       COD0MGXFIN_20201770000_01D_05M_ORB.SP3   (one command line)
//   orbit_comparison_reference.py COD0MGXFIN_20212070000_01D_05M_ORB.SP3 cnt21681.SP3 [--helmert]
// Plausibility (literature): MGEX-era GPS orbits of different analysis centres agree to a few cm
// 3D RMS, QZSS IGSO orbits to one to several dm (Montenbruck et al. 2017, "The Multi-GNSS
// Experiment (MGEX) of the International GNSS Service (IGS) - Achievements, prospects and
// challenges", Adv. Space Res. 59:1671-1697, sect. on orbit comparisons: GPS ~2-3 cm, QZS-1
// ~1-2 dm 3D RMS among ACs, J01's larger along-track differences from SRP modelling).
#include "report/orbit_comparison.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <fstream>
#include <numbers>

#include "core/error.hpp"
#include "io/text_source.hpp"
#include "support/real_environment.hpp"
#include "support/test_data.hpp"
#include "support/text_edit.hpp"

namespace michi::report {

namespace {

constexpr const char* kGrg = "sp3/2020_176-177/GRG0MGXFIN_20201770000_01D_15M_ORB.SP3.gz";
constexpr const char* kCod = "sp3/2020_176-177/COD0MGXFIN_20201770000_01D_05M_ORB.SP3";
constexpr const char* kCod207 = "sp3/code_mgex_2021_207-211/COD0MGXFIN_20212070000_01D_05M_ORB.SP3";
constexpr const char* kGfz207 = "sp3/code_mgex_2021_207-211/cnt21681.SP3";
constexpr double kRefTol_m = 1e-5;  // agreement with the numpy reference (0.01 mm)

#define MICHI_REQUIRE_SP3(file)                \
  do {                                         \
    MICHI_REQUIRE_DATA("eop/leap-seconds.list"); \
    MICHI_REQUIRE_DATA(file);                  \
  } while (0)

std::vector<io::Sp3Data> product(const char* file) {
  return readOrbitProduct({test::dataFile(file)}, *test::realTimeScales());
}

const attitude::SatelliteCatalogue& catalogue() {
  static const auto c = attitude::SatelliteCatalogue::fromFile(
      attitude::SatelliteCatalogue::defaultPath(), *test::realTimeScales());
  return c;
}

const SatelliteComparison& sat(const OrbitComparison& c, const std::string& prn) {
  for (const auto& s : c.satellites)
    if (s.sat == prn) return s;
  throw Error("no " + prn + " in the comparison");
}

OrbitComparisonOptions noOutlierRule() {
  OrbitComparisonOptions o;
  o.outlierFactor = 0.0;
  return o;
}

// The reference's R, A, C, 3D RMS in mm.
void expectRac(const SatelliteComparison& s, double r, double a, double c, double d3) {
  EXPECT_NEAR(s.stats.rms_m(0), 1e-3 * r, kRefTol_m) << s.sat;
  EXPECT_NEAR(s.stats.rms_m(1), 1e-3 * a, kRefTol_m) << s.sat;
  EXPECT_NEAR(s.stats.rms_m(2), 1e-3 * c, kRefTol_m) << s.sat;
  EXPECT_NEAR(s.stats.rms3d_m, 1e-3 * d3, kRefTol_m) << s.sat;
}

// B = A - (T + D r + R x r): the linear Helmert model holds exactly.
std::vector<io::Sp3Data> transformed(std::vector<io::Sp3Data> d, const Eigen::Vector3d& t,
                                     const Eigen::Vector3d& rot, double scale) {
  for (auto& f : d)
    for (auto& e : f.epochs)
      for (auto& rec : e.records)
        if (rec.position_m) {
          auto& p = *rec.position_m;
          const Eigen::Vector3d r(p[0], p[1], p[2]);
          const Eigen::Vector3d b = r - (t + scale * r + rot.cross(r));
          p = {b.x(), b.y(), b.z()};
        }
  return d;
}

}  // namespace

// One milliarcsecond in radians.
constexpr double mas = std::numbers::pi / 180.0 / 3600.0e3;

TEST(OrbitComparison, FileAgainstItselfIsZero) {
  MICHI_REQUIRE_SP3(kCod);
  const auto cod = product(kCod);
  OrbitComparisonOptions opt;
  opt.helmert = true;
  const OrbitComparison c = compareOrbits(cod, cod, catalogue(), opt);
  EXPECT_EQ(c.epochs, 289u);  // 00:00 .. 24:00 every 5 min
  EXPECT_EQ(c.perSystem.at("QZSS").satellites, 3u);
  for (const auto& s : c.satellites) {
    EXPECT_EQ(s.stats.rms3d_m, 0.0) << s.sat;
    EXPECT_FALSE(s.excluded) << s.sat;
  }
  EXPECT_LT(c.helmert.translation_m.norm(), 1e-12);
  EXPECT_EQ(c.overall.pooled.rms3d_m, 0.0);
}

TEST(OrbitComparison, GrgVsCodMatchesNumpyReference) {
  MICHI_REQUIRE_SP3(kGrg);
  MICHI_REQUIRE_SP3(kCod);
  const OrbitComparison c = compareOrbits(product(kGrg), product(kCod), catalogue(), noOutlierRule());
  EXPECT_EQ(c.epochs, 96u);  // GRG's 15 min epochs 00:00..23:45, all in COD's 5 min file
  EXPECT_EQ(c.satellites.size(), 30u);  // GRG has no G04 (and no QZSS)
  EXPECT_EQ(c.onlyInB, (std::vector<std::string>{"G04", "J01", "J02", "J03"}));
  expectRac(sat(c, "G01"), 23.6431, 36.8107, 9.6554, 44.8023);
  expectRac(sat(c, "G09"), 5.0407, 12.7628, 12.9721, 18.8831);
  expectRac(sat(c, "G18"), 30.8353, 14.3579, 23.8073, 41.5181);
  expectRac(sat(c, "G25"), 28.6460, 22.5936, 8.2648, 37.4082);
  expectRac(sat(c, "G32"), 4.7986, 11.2884, 14.3898, 18.9082);
  EXPECT_EQ(sat(c, "G01").stats.n, 96u);
  // Plausibility: a few cm 3D RMS between two MGEX ACs for GPS (Montenbruck et al. 2017).
  const double median = c.perSystem.at("GPS").medianRms3d_m;
  EXPECT_GT(median, 0.01);
  EXPECT_LT(median, 0.05);
  EXPECT_TRUE(c.perBlock.contains("GPS-IIF"));
  EXPECT_TRUE(c.perBlock.contains("GPS-IIR-M"));
}

TEST(OrbitComparison, GrgVsCodHelmertMatchesNumpyReference) {
  MICHI_REQUIRE_SP3(kGrg);
  MICHI_REQUIRE_SP3(kCod);
  OrbitComparisonOptions opt = noOutlierRule();
  opt.helmert = true;
  const OrbitComparison c = compareOrbits(product(kGrg), product(kCod), catalogue(), opt);
  // Reference: T mm -5.2605 0.9316 -8.4577, R mas -0.01950 0.03559 0.00264, D ppb 0.05533.
  const auto& h = c.helmert;
  ASSERT_TRUE(h.estimated);
  EXPECT_EQ(h.points, 30u * 96u);
  EXPECT_NEAR(h.translation_m(0), -5.2605e-3, 1e-7);
  EXPECT_NEAR(h.translation_m(1), 0.9316e-3, 1e-7);
  EXPECT_NEAR(h.translation_m(2), -8.4577e-3, 1e-7);
  EXPECT_NEAR(h.rotation_rad(0), -0.01950 * mas, 1e-5 * mas);
  EXPECT_NEAR(h.rotation_rad(1), 0.03559 * mas, 1e-5 * mas);
  EXPECT_NEAR(h.rotation_rad(2), 0.00264 * mas, 1e-5 * mas);
  EXPECT_NEAR(h.scale, 0.05533e-9, 1e-14);
  EXPECT_LT(h.rmsAfter_m, h.rmsBefore_m);
  expectRac(sat(c, "G01"), 25.1616, 35.4532, 9.2005, 44.4374);
  expectRac(sat(c, "G18"), 31.5721, 16.7391, 26.2953, 44.3671);
}

TEST(OrbitComparison, CodVsGfzQzssMatchesNumpyReference) {
  MICHI_REQUIRE_SP3(kCod207);
  MICHI_REQUIRE_SP3(kGfz207);
  const auto cod = product(kCod207), gfz = product(kGfz207);
  const OrbitComparison c = compareOrbits(cod, gfz, catalogue(), noOutlierRule());
  expectRac(sat(c, "J01"), 159.6916, 620.1700, 121.2570, 651.7788);
  expectRac(sat(c, "J02"), 94.4554, 158.1897, 153.9375, 240.0887);
  expectRac(sat(c, "J03"), 245.2423, 139.4561, 142.7107, 316.1615);
  expectRac(sat(c, "G05"), 20.6474, 15.3414, 11.6601, 28.2424);
  EXPECT_EQ(sat(c, "J01").block, "QZS-1");
  EXPECT_EQ(sat(c, "J02").block, "QZS-2I");
  EXPECT_EQ(sat(c, "J03").block, "QZS-2I");  // J03 is QZS-4 (J004), an IGSO; the GEO QZS-3 is J07
  // Plausibility: QZSS IGSO differences between ACs of one to several dm.
  for (const char* j : {"J01", "J02", "J03"}) {
    EXPECT_GT(sat(c, j).stats.rms3d_m, 0.1) << j;
    EXPECT_LT(sat(c, j).stats.rms3d_m, 1.0) << j;
  }
  OrbitComparisonOptions opt = noOutlierRule();
  opt.helmert = true;
  opt.helmertSystems = "GJ";  // the reference's Helmert is over every satellite
  const OrbitComparison h = compareOrbits(cod, gfz, catalogue(), opt);
  // Reference: T mm 1.3323 0.8113 -12.0125, R mas 0.11251 -0.13180 -0.04623, D ppb -0.09448.
  EXPECT_NEAR(h.helmert.translation_m(2), -12.0125e-3, 1e-7);
  EXPECT_NEAR(h.helmert.scale, -0.09448e-9, 1e-14);
  expectRac(sat(h, "J01"), 160.7572, 611.8560, 113.9005, 642.7939);
  expectRac(sat(h, "G05"), 23.1804, 5.9157, 10.8857, 26.2836);
}

// The Earth-fixed velocity gives a wrong frame for the IGSOs (model-reference 6): along- and
// cross-track mix, while the 3D RMS (frame-independent) stays.
TEST(OrbitComparison, EarthFixedVelocityMisplacesQzssAlongAndCross) {
  MICHI_REQUIRE_SP3(kCod207);
  MICHI_REQUIRE_SP3(kGfz207);
  const auto cod = product(kCod207), gfz = product(kGfz207);
  OrbitComparisonOptions ef = noOutlierRule();
  ef.inertialVelocity = false;
  const OrbitComparison right = compareOrbits(cod, gfz, catalogue(), noOutlierRule());
  const OrbitComparison wrong = compareOrbits(cod, gfz, catalogue(), ef);
  const auto& r = sat(right, "J01").stats;
  const auto& w = sat(wrong, "J01").stats;
  EXPECT_NEAR(w.rms3d_m, r.rms3d_m, 1e-9);
  EXPECT_NEAR(w.rms_m(0), r.rms_m(0), 1e-9);  // the radial is r/|r| either way
  EXPECT_GT(std::abs(w.rms_m(2) - r.rms_m(2)), 0.05);  // J01: 0.62 m along leaks into cross
}

TEST(OrbitComparison, SwappingProductsKeepsRms) {
  MICHI_REQUIRE_SP3(kGrg);
  MICHI_REQUIRE_SP3(kCod);
  const auto grg = product(kGrg), cod = product(kCod);
  const OrbitComparison ab = compareOrbits(grg, cod, catalogue());
  const OrbitComparison ba = compareOrbits(cod, grg, catalogue());
  ASSERT_EQ(ab.satellites.size(), ba.satellites.size());
  for (std::size_t i = 0; i < ab.satellites.size(); ++i) {
    const auto& x = ab.satellites[i].stats;
    const auto& y = ba.satellites[i].stats;
    // The frames of A and B differ by |dr|/|r| ~ 2e-9 rad: second order, < 1e-9 m here.
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(x.rms_m(k), y.rms_m(k), 1e-7) << ab.satellites[i].sat;
      EXPECT_NEAR(x.mean_m(k), -y.mean_m(k), 1e-7) << ab.satellites[i].sat;
    }
  }
}

TEST(OrbitComparison, HelmertRecoversAKnownTransformation) {
  MICHI_REQUIRE_SP3(kCod);
  const auto cod = product(kCod);
  const Eigen::Vector3d t(0.5, -0.3, 0.8);
  const Eigen::Vector3d rot(20 * mas, -15 * mas, 30 * mas);
  const double scale = 30e-9;
  OrbitComparisonOptions opt;
  opt.helmert = true;
  const OrbitComparison c = compareOrbits(cod, transformed(cod, t, rot, scale), catalogue(), opt);
  const auto& h = c.helmert;
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(h.translation_m(i), t(i), 1e-9 * std::abs(t(i))) << i;
    EXPECT_NEAR(h.rotation_rad(i), rot(i), 1e-9 * std::abs(rot(i))) << i;
  }
  EXPECT_NEAR(h.scale, scale, 1e-9 * scale);
  EXPECT_GT(h.rmsBefore_m, 1.0);
  EXPECT_LT(h.rmsAfter_m, 1e-7);
  EXPECT_LT(c.overall.pooled.rms3d_m, 1e-7);
}

// The Helmert from GPS alone (orbit_comparison.helmert_systems "G", the default) is not pulled
// by QZSS orbits that are off: B is A transformed, plus 0.5 m in x on every QZSS satellite
// (equal for the three, so that no outlier rule flags them).
TEST(OrbitComparison, HelmertFromGpsAloneIsNotPulledByQzss) {
  MICHI_REQUIRE_SP3(kCod);
  const auto cod = product(kCod);
  const Eigen::Vector3d t(0.05, -0.03, 0.02);
  const Eigen::Vector3d rot(0.2 * mas, -0.1 * mas, 0.3 * mas);
  auto b = transformed(cod, t, rot, 0.0);
  std::size_t shifted = 0;
  for (auto& e : b.front().epochs)
    for (auto& rec : e.records)
      if (rec.sat[0] == 'J' && rec.position_m) (*rec.position_m)[0] += 0.5, ++shifted;
  ASSERT_GT(shifted, 200u);
  OrbitComparisonOptions opt;
  opt.helmert = true;
  const OrbitComparison g = compareOrbits(cod, b, catalogue(), opt);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(g.helmert.translation_m(i), t(i), 1e-9) << i;
    EXPECT_NEAR(g.helmert.rotation_rad(i), rot(i), 1e-6 * mas) << i;
  }
  EXPECT_LT(g.perSystem.at("GPS").medianRms3d_m, 1e-7);
  EXPECT_NEAR(sat(g, "J01").stats.rms3d_m, 0.5, 1e-6);  // the QZSS error stays whole
  opt.helmertSystems = "GJ";
  const OrbitComparison all = compareOrbits(cod, b, catalogue(), opt);
  // 3 of 34 satellites 0.5 m off in x: the translation moves by ~0.5 x 3/34 = 4.4 cm.
  EXPECT_GT(std::abs(all.helmert.translation_m(0) - t(0)), 0.02);
  EXPECT_GT(all.perSystem.at("GPS").medianRms3d_m, 0.01);
}

TEST(OrbitComparison, OutlierIsFlaggedAndLeftOutOfSummaryAndHelmert) {
  MICHI_REQUIRE_SP3(kGrg);
  MICHI_REQUIRE_SP3(kCod);
  const auto grg = product(kGrg), cod = product(kCod);
  auto bad = cod;
  for (auto& e : bad.front().epochs)
    for (auto& rec : e.records)
      if (rec.sat == "G05" && rec.position_m) (*rec.position_m)[0] += 1.0;  // 1 m in x
  OrbitComparisonOptions opt;
  opt.helmert = true;
  const OrbitComparison good = compareOrbits(grg, cod, catalogue(), opt);
  const OrbitComparison c = compareOrbits(grg, bad, catalogue(), opt);
  const auto& g05 = sat(c, "G05");
  EXPECT_TRUE(g05.excluded);
  EXPECT_NE(g05.flag.find("outlier"), std::string::npos) << g05.flag;
  EXPECT_GT(g05.stats.rms3d_m, 0.9);
  EXPECT_EQ(c.perSystem.at("GPS").satellites, good.perSystem.at("GPS").satellites - 1);
  EXPECT_EQ(c.helmert.points, good.helmert.points - 96u);
  // Without G05 both Helmert estimates use the same 29 satellites except G05's own points.
  EXPECT_LT((c.helmert.translation_m - good.helmert.translation_m).norm(), 1e-3);
}

TEST(OrbitComparison, ManoeuvreSamplesAreLeftOut) {
  MICHI_REQUIRE_SP3(kGrg);
  MICHI_REQUIRE_SP3(kCod);
  const auto grg = product(kGrg);
  auto cod = product(kCod);
  std::size_t flagged = 0;
  for (std::size_t i = 36; i < 72; ++i)  // 03:00-05:55, 12 of GRG's epochs
    for (auto& rec : cod.front().epochs[i].records)
      if (rec.sat == "G07") rec.maneuver = true, ++flagged;
  const OrbitComparison c = compareOrbits(grg, cod, catalogue());
  EXPECT_EQ(c.manoeuvreSamplesB, flagged);
  EXPECT_EQ(sat(c, "G07").stats.n, 96u - 12u);
  EXPECT_EQ(sat(c, "G01").stats.n, 96u);
}

TEST(OrbitComparison, StepModeAtTheNodesEqualsCommonEpochs) {
  MICHI_REQUIRE_SP3(kGrg);
  MICHI_REQUIRE_SP3(kCod);
  const auto grg = product(kGrg), cod = product(kCod);
  OrbitComparisonOptions opt;
  const OrbitComparison common = compareOrbits(grg, cod, catalogue(), opt);
  opt.step_s = 900.0;
  const OrbitComparison stepped = compareOrbits(grg, cod, catalogue(), opt);
  EXPECT_EQ(stepped.epochs, 96u);
  for (const auto& s : common.satellites)
    EXPECT_NEAR(sat(stepped, s.sat).stats.rms3d_m, s.stats.rms3d_m, 1e-6) << s.sat;
  // Between the nodes (interpolated GRG): the same statistics to a few tenths of a mm.
  opt.step_s = 300.0;
  const OrbitComparison fine = compareOrbits(grg, cod, catalogue(), opt);
  EXPECT_GT(fine.epochs, 280u);
  EXPECT_NEAR(fine.perSystem.at("GPS").medianRms3d_m, common.perSystem.at("GPS").medianRms3d_m, 2e-3);
}

TEST(OrbitComparison, CorruptedLineNamesFileAndLine) {
  MICHI_REQUIRE_SP3(kCod);
  std::vector<std::string> lines;
  io::LineReader r(test::dataFile(kCod));
  while (r.next()) lines.emplace_back(r.line());
  lines[27] = test::edited(lines[27], "-1490.224158", "-1490.2x4158");  // line 28: PG03
  const auto p = test::writeTempFile("orbit-comparison", "bad.SP3", test::join(lines));
  const InputError e = test::inputErrorOf([&] { readOrbitProduct({p}, *test::realTimeScales()); });
  EXPECT_EQ(e.file(), p.string());
  EXPECT_EQ(e.line(), 28u);
}

TEST(OrbitComparison, OptionsFromConfig) {
  const auto o = OrbitComparisonOptions::fromConfig(Config::defaults());
  EXPECT_EQ(o.step_s, 0.0);
  EXPECT_FALSE(o.helmert);
  EXPECT_EQ(o.systems, "GJ");
  EXPECT_TRUE(o.inertialVelocity);
  EXPECT_TRUE(std::filesystem::exists(o.catalogueFile));
  const Config bad = Config::fromText("orbit_comparison:\n  rac_velocity: rotating\n", "bad.yaml");
  try {
    OrbitComparisonOptions::fromConfig(bad);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.yaml:2"), std::string::npos) << e.what();
  }
}

}  // namespace michi::report
