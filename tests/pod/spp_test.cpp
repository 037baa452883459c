// SPP on real data: ESBC (Denmark), 2020-177, 30 s, broadcast ephemerides of ESBC and MOJN
// (RINEX 3 mixed nav). Independent references:
//  - the static PPP position of the same day (tests/pod/ppp_test.cpp kRtklib: RTKLIB and michi
//    PPP agree to 1.3 cm), the marker;
//  - RTKLIB 2.4.3 b34 (Debian rnx2rtkp) in single mode on the same data; its mean position over
//    the day is an antenna (ARP) position: RTKLIB's single mode applies no antenna delta.
// Measured (full day, 30 s, 2880 epochs all solved, 0.64 s wall time for the whole run):
//  - GPS, 10 deg: static marker - PPP E -0.05 N -0.07 U -0.06 m; ARP - RTKLIB E -0.05 N -0.09
//    U -0.11 m; epoch scatter E 0.49 N 0.98 U 1.53 m (RTKLIB: 0.49 / 0.89 / 1.50); mean PDOP
//    1.83, 9.0 satellites, residual RMS 0.75 m, no screening exclusion, 23 epochs out of the mean;
//  - GPS+QZSS, 7 deg: - PPP E -0.05 N -0.05 U -0.04 m; - RTKLIB E -0.08 N -0.12 U +0.09 m;
//    GPS-QZSS clock offset 0.29 m (669 epochs);
//  - L1 + Klobuchar (GPS, full day): - PPP E -0.22 N +0.32 U -0.68 m.
#include "pod/spp.hpp"

#include <gtest/gtest.h>
#include <fmt/format.h>

#include <cmath>
#include <sstream>

#include "core/error.hpp"
#include "frames/geodetic.hpp"
#include "obs/precise_ephemeris.hpp"
#include "pod/ppp_model.hpp"
#include "io/text_source.hpp"
#include "support/test_data.hpp"
#include "support/text_edit.hpp"
#include "support/utc_scales.hpp"

namespace michi::pod {

namespace {

constexpr const char* kObs = "obs/2020_177/ESBC00DNK_R_20201770000_01D_30S_MO.crx.gz";
constexpr const char* kObs120 = "obs/2020_177/ESBC00DNK_R_20201770000_01D_30S_MO_120epoch.rnx";
constexpr const char* kNavEsbc = "obs/2020_177/ESBC00DNK_R_20201770000_01D_MN.rnx.gz";
constexpr const char* kNavMojn = "obs/2020_177/MOJN00DNK_R_20201770000_01D_MN.rnx.gz";

#define MICHI_REQUIRE_SPP_DATA()               \
  do {                                         \
    MICHI_REQUIRE_DATA("eop/leap-seconds.list"); \
    MICHI_REQUIRE_DATA(kObs);                  \
    MICHI_REQUIRE_DATA(kObs120);               \
    MICHI_REQUIRE_DATA(kNavEsbc);              \
    MICHI_REQUIRE_DATA(kNavMojn);              \
  } while (0)

// The static PPP marker position of ESBC 2020-177 (tests/pod/ppp_test.cpp kRtklib).
const Eigen::Vector3d kPpp(3582104.7675, 532590.1771, 5232755.1462);

// RTKLIB 2.4.3 b34 rnx2rtkp, single mode, mean of the 2880 epoch solutions of the day (CRX
// decompressed to plain RINEX 3.05 with michi's HatanakaDecoder; both nav files):
//   pos1-posmode=single pos1-frequency=l1+2 pos1-soltype=forward pos1-ionoopt=dual-freq
//   pos1-tropopt=saas pos1-sateph=brdc misc-rnxopt1=-GL1W (GPS L1 P(Y), as michi)
// (a) pos1-navsys=1 (GPS), pos1-elmask=10: per-epoch std E 0.49 N 0.89 U 1.50 m;
const Eigen::Vector3d kRtklibGps(3582104.8959, 532590.1976, 5232755.3797);
// (b) pos1-navsys=17 (GPS+QZSS), pos1-elmask=7: std E 0.50 N 0.77 U 1.40 m.
const Eigen::Vector3d kRtklibGpsQzss7(3582104.7576, 532590.2126, 5232755.2472);
// (The default L1 code C1C instead of -GL1W moves RTKLIB's mean by 0.2 m up and raises its
// scatter to E 0.72 N 1.11 U 1.93 m: the uncorrected P1-C1 biases.)

SppInputs inputs(const char* obs = kObs) {
  SppInputs in;
  in.observations = test::dataFile(obs);
  in.navigation = {test::dataFile(kNavEsbc), test::dataFile(kNavMojn)};
  return in;
}

SppOptions options(const char* systems, double mask) {
  SppOptions o;  // the defaults of config/default.yaml "spp"
  o.systems = std::string(systems);  // (not = "..": GCC 12 false -Wrestrict)
  o.elevationMask_deg = mask;
  return o;
}

time::Epoch dayStart() {
  return test::realTimeScales()->fromYearDoy(2020, 177, 0.0, time::TimeScale::GPST);
}

Eigen::Vector3d enuOf(const SppResult& r, const Eigen::Vector3d& x) {
  return frames::ecefToEnu(r.geodetic, x);
}

}  // namespace

TEST(Spp, EsbcFullDayGpsAgreesWithPppAndRtklib) {
  MICHI_REQUIRE_SPP_DATA();
  const SppResult r = runSpp(inputs(), options("G", 10.0), *test::realTimeScales());
  EXPECT_EQ(r.epochsTotal, 2880u);
  EXPECT_GT(r.epochsSolved, 2850u);
  // Static mean (marker) against the PPP marker: broadcast orbit/clock errors of ~1 m average
  // down over the day.
  const Eigen::Vector3d d = enuOf(r, r.position_m - kPpp);
  EXPECT_LT(std::hypot(d.x(), d.y()), 1.0) << "E " << d.x() << " N " << d.y();
  EXPECT_LT(std::abs(d.z()), 2.0) << "U " << d.z();
  // Second method: RTKLIB single (antenna position).
  const Eigen::Vector3d dr = enuOf(r, r.antennaPosition_m - kRtklibGps);
  EXPECT_LT(dr.norm(), 0.5) << "vs RTKLIB E " << dr.x() << " N " << dr.y() << " U " << dr.z();
  // Per-epoch scatter: IF code noise (~0.65 m, ppp_test) x PDOP plus broadcast errors.
  EXPECT_LT(r.scatterEnu_m.x(), 2.0);
  EXPECT_LT(r.scatterEnu_m.y(), 2.0);
  EXPECT_LT(r.scatterEnu_m.z(), 4.0);
  EXPECT_GT(r.scatterEnu_m.minCoeff(), 0.1);
  EXPECT_LT(r.meanPdop, 3.0);
  EXPECT_GT(r.meanSatellites, 6.0);
  EXPECT_LT(r.residualRms_m, 3.0);
  EXPECT_EQ(r.singleFrequencyObservations, 0u);
  // The header a priori is within a metre of the truth.
  EXPECT_LT(r.differenceEnu_m.norm(), 3.0);
  for (const auto& [sat, s] : r.perSatellite) {
    EXPECT_EQ(sat[0], 'G');
    if (s.used > 100) {
      EXPECT_LT(s.rms_m, 5.0) << sat;
    }
  }
  // The receiver clock a priori: a value per solved epoch, finite.
  for (const auto& e : r.epochs)
    if (e.solved) {
      ASSERT_TRUE(std::isfinite(e.clock_m));
    }
}

TEST(Spp, EsbcGpsQzss) {
  // QZSS stays below 9 deg at ESBC: a 7 deg mask, as the PPP test. One GPS-QZSS clock offset
  // per epoch with QZSS.
  MICHI_REQUIRE_SPP_DATA();
  const SppResult r = runSpp(inputs(), options("GJ", 7.0), *test::realTimeScales());
  bool qzss = false;
  for (const auto& [sat, s] : r.perSatellite) qzss = qzss || (sat[0] == 'J' && s.used > 50);
  EXPECT_TRUE(qzss);
  EXPECT_GT(r.isbEpochs, 500u);
  const Eigen::Vector3d d = enuOf(r, r.position_m - kPpp);
  EXPECT_LT(std::hypot(d.x(), d.y()), 1.0) << "E " << d.x() << " N " << d.y();
  EXPECT_LT(std::abs(d.z()), 2.0) << "U " << d.z();
  const Eigen::Vector3d dr = enuOf(r, r.antennaPosition_m - kRtklibGpsQzss7);
  EXPECT_LT(dr.norm(), 0.5) << "vs RTKLIB E " << dr.x() << " N " << dr.y() << " U " << dr.z();
}

// With CODE's precise orbits and 5 min clocks instead of the broadcast ephemerides (the network
// POD's stations without SINEX coordinates do this with its a priori orbits): the static
// position must be as close to the PPP marker (measured 2026-12-22, 300 s, GPS: 0.37 m 3D, 287
// of 288 epochs, scatter E/N/U 0.37 / 0.63 / 1.14 m against 0.49 / 1.02 / 1.45 m broadcast).
// A missing relativistic term (13.7 m amplitude) or a clock sign error would put it metres off.
TEST(Spp, PreciseOrbitsAndClocksOfCode) {
  MICHI_REQUIRE_SPP_DATA();
  constexpr const char* kCod = "sp3/2020_176-177/COD0MGXFIN_20201770000_01D_05M_ORB.SP3";
  MICHI_REQUIRE_DATA(kCod);
  const auto& scales = *test::realTimeScales();
  const obs::PreciseEphemeris eph({test::dataFile(kCod)}, {}, scales);
  const detail::PreciseSatelliteSource source(eph);
  SppInputs in;
  in.observations = test::dataFile(kObs);
  in.precise = &source;
  SppOptions o = options("G", 10.0);
  o.interval_s = 300.0;
  const SppResult r = runSpp(in, o, scales);
  EXPECT_EQ(r.epochsTotal, 288u);
  EXPECT_GE(r.epochsSolved, 286u);
  EXPECT_LT((r.position_m - kPpp).norm(), 0.8);
  EXPECT_LT(r.scatterEnu_m.x(), 0.6);
  EXPECT_LT(r.scatterEnu_m.z(), 1.6);
  EXPECT_EQ(r.singleFrequencyObservations, 0u);
  // The same observations with the broadcast ephemerides: a second solution within a metre.
  const SppResult b = runSpp(inputs(), o, scales);
  EXPECT_LT((r.position_m - b.position_m).norm(), 1.0);
  // Both kinds of ephemeris at once is refused.
  SppInputs both = inputs();
  both.precise = &source;
  EXPECT_THROW(runSpp(both, o, scales), Error);
}

TEST(Spp, KlobucharSingleFrequency) {
  // L1 code only with the broadcast Klobuchar model and TGD, 6 h: metres, not tens of metres.
  MICHI_REQUIRE_SPP_DATA();
  SppOptions o = options("G", 10.0);
  o.ionosphere = std::string("klobuchar");
  o.from = dayStart() + 6 * 3600.0;
  o.to = dayStart() + 12 * 3600.0;
  const SppResult r = runSpp(inputs(), o, *test::realTimeScales());
  EXPECT_GT(r.singleFrequencyObservations, 1000u);
  EXPECT_EQ(r.ifObservations, 0u);
  const Eigen::Vector3d d = enuOf(r, r.position_m - kPpp);
  EXPECT_LT(std::hypot(d.x(), d.y()), 2.0) << "E " << d.x() << " N " << d.y();
  EXPECT_LT(std::abs(d.z()), 4.0) << "U " << d.z();
}

TEST(Spp, KlobucharDelayIsPlausible) {
  // The ESBC day's GPSA/GPSB: at the zenith 14:00 local time (the model's maximum) a few metres;
  // at night the 5 ns floor times the obliquity; larger at low elevation.
  MICHI_REQUIRE_SPP_DATA();
  const io::RinexNavData nav = io::readRinexNav(test::dataFile(kNavEsbc));
  const auto k = klobucharFromHeader(nav.header);
  ASSERT_TRUE(k);
  EXPECT_DOUBLE_EQ(k->alpha[0], 4.6566e-09);
  EXPECT_DOUBLE_EQ(k->beta[3], -5.2429e+05);
  frames::Geodetic g;
  g.lat_rad = 55.0 * M_PI / 180.0;
  g.lon_rad = 0.0;
  // Solar minimum: at 55 N the amplitude polynomial is negative, clamped to 0 (20.3.3.5.2.5):
  // day and night are the 5 ns floor times the obliquity factor F.
  const double floorZenith = (1.0 + 16.0 * std::pow(0.53 - 0.5, 3)) * 5e-9 * 299792458.0;
  EXPECT_NEAR(klobucharDelayL1(*k, g, 0.0, M_PI / 2, 50400.0), floorZenith, 1e-9);
  EXPECT_NEAR(klobucharDelayL1(*k, g, 0.0, M_PI / 2, 0.0), floorZenith, 1e-9);
  // At 10 N (geomagnetic latitude 0.079 semicircles) AMP = 5.41 ns: 14:00 local time gives
  // (5 + 5.41) ns = 3.12 m at the zenith (hand evaluation of Figure 20-4).
  g.lat_rad = 10.0 * M_PI / 180.0;
  const double day = klobucharDelayL1(*k, g, 0.0, M_PI / 2, 50400.0);
  EXPECT_NEAR(day, 3.12, 0.03);
  EXPECT_GT(klobucharDelayL1(*k, g, 0.0, 10.0 * M_PI / 180, 50400.0), 2.0 * day);
}

TEST(Spp, SatelliteWithoutEphemerisIsSkippedAndCounted) {
  // The ESBC nav file without the records of G05 (and no MOJN file): G05 is observed but skipped.
  MICHI_REQUIRE_SPP_DATA();
  std::istringstream in(io::readFileBytes(test::dataFile(kNavEsbc)));
  std::string text, line;
  int drop = 0;
  while (std::getline(in, line)) {
    if (line.rfind("G05 ", 0) == 0) drop = 8;  // epoch line + 7 broadcast orbit lines
    if (drop > 0) {
      --drop;
      continue;
    }
    text.append(line).append("\n");
  }
  SppInputs inp = inputs(kObs120);
  inp.navigation = {test::writeTempFile("spp_noeph", "nav.rnx", text)};
  const SppResult r = runSpp(inp, options("G", 10.0), *test::realTimeScales());
  ASSERT_EQ(r.satellitesWithoutEphemeris.size(), 1u);
  EXPECT_EQ(r.satellitesWithoutEphemeris[0], "G05");
  EXPECT_EQ(r.skipped.at("no ephemeris"), 120u);  // observed at every epoch of the hour
  EXPECT_EQ(r.perSatellite.count("G05"), 0u);
  EXPECT_EQ(r.epochsSolved, 120u);
}

TEST(Spp, TooFewSatellitesAreReported) {
  // A 30 deg mask leaves some epochs of the hour with fewer satellites than unknowns (+1).
  MICHI_REQUIRE_SPP_DATA();
  const SppResult r = runSpp(inputs(kObs120), options("G", 30.0), *test::realTimeScales());
  std::size_t rejected = 0;
  for (const auto& [reason, n] : r.epochsRejected) rejected += n;
  EXPECT_EQ(r.epochsSolved + rejected, r.epochsTotal);
  const std::size_t few = (r.epochsRejected.count("too few satellites") ? r.epochsRejected.at("too few satellites") : 0) +
                          (r.epochsRejected.count("no redundancy") ? r.epochsRejected.at("no redundancy") : 0);
  EXPECT_GT(few, 0u);
  for (const auto& e : r.epochs)
    if (e.status == "too few satellites") {
      EXPECT_LT(e.satellites, 4);
    }
}

TEST(Spp, QzssOnlyHasNoSolution) {
  // Three QZSS satellites: every epoch has fewer than 4 satellites; no static estimate.
  MICHI_REQUIRE_SPP_DATA();
  SppOptions o = options("J", 0.0);
  EXPECT_THROW(runSpp(inputs(kObs120), o, *test::realTimeScales()), Error);
}

TEST(Spp, ScreeningExcludesAGrossCodeError) {
  // +60 m on the C1W of G05 at the first epoch (plain 120-epoch file): the
  // w-test excludes it and the epoch is solved without it.
  MICHI_REQUIRE_SPP_DATA();
  std::istringstream in(io::readFileBytes(test::dataFile(kObs120)));
  std::string text, line, sat;
  bool header = true;
  while (std::getline(in, line)) {
    if (!header && sat.empty() && line.rfind("G05", 0) == 0) {
      sat = line.substr(0, 3);
      // C1W is the second field (columns 20-33, F14.3) of "G   18 C1C C1W ...".
      const double v = std::stod(line.substr(19, 14)) + 60.0;
      std::string edited = line.substr(0, 19);
      edited.append(fmt::format("{:14.3f}", v)).append(line.substr(33));
      line = edited;
    }
    if (line.find("END OF HEADER") != std::string::npos) header = false;
    text.append(line).append("\n");
  }
  ASSERT_FALSE(sat.empty());
  SppInputs inp = inputs(kObs120);
  inp.observations = test::writeTempFile("spp_outlier", "obs.rnx", text);
  const SppResult r = runSpp(inp, options("G", 10.0), *test::realTimeScales());
  ASSERT_FALSE(r.epochs.empty());
  const SppEpoch& e = r.epochs.front();
  EXPECT_TRUE(e.solved) << e.status;
  ASSERT_EQ(e.excluded.size(), 1u);
  EXPECT_EQ(e.excluded[0], sat);
  EXPECT_GE(r.skipped.at("excluded by screening"), 1u);
  // The other epochs are untouched: the solution stays at the metre level.
  const Eigen::Vector3d d = enuOf(r, r.position_m - kPpp);
  EXPECT_LT(d.norm(), 5.0);
}

TEST(Spp, CorruptNavRecordNamesFileAndLine) {
  MICHI_REQUIRE_SPP_DATA();
  std::istringstream in(io::readFileBytes(test::dataFile(kNavEsbc)));
  std::vector<std::string> lines;
  std::string line;
  std::size_t bad = 0;
  bool header = true;
  while (std::getline(in, line)) {
    lines.push_back(line);
    // The second broadcast orbit line of the first GPS record.
    if (!header && bad == 0 && line.rfind("G", 0) == 0) bad = lines.size() + 2;
    if (line.find("END OF HEADER") != std::string::npos) header = false;
    if (lines.size() == bad) lines.back().replace(10, 3, "x.x");
  }
  ASSERT_GT(bad, 0u);
  const auto p = test::writeTempFile("spp_badnav", "nav.rnx", test::join(lines));
  SppInputs inp = inputs(kObs120);
  inp.navigation = {p};
  const InputError e = test::inputErrorOf([&] { runSpp(inp, options("G", 10.0), *test::realTimeScales()); });
  EXPECT_EQ(e.file(), p.string());
  EXPECT_EQ(e.line(), bad);
}

}  // namespace michi::pod
