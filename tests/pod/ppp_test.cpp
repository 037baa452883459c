// PPP on real data: ESBC (Denmark), 2020-177, GRG final orbits + 30 s clocks, 24 h static at a
// 5 min interval, 10 deg mask, ZWD piecewise linear (2 h nodes). The numbers of issue 5 and an
// independent comparison:
//  - the RTKLIB 2.4.3 b34 (Debian rnx2rtkp) static PPP of the same data (settings below and in
//    docs/cli.md): within 5 cm;
//  - the two half-day solutions agree (1.5 cm horizontal, 3 cm vertical);
//  - IF phase RMS < 1 cm, >= 95 % of the phase observations kept;
//  - IF code RMS: measured 0.68 m (0.35 m above 40 deg, 1.1 m below 20 deg: multipath of this
//    receiver; RTKLIB's code residuals on the same data: 1.11 m), asserted < 0.75 m, not the
//    0.6 m of the issue: the model-free code-noise floor (arc-demeaned IF code minus phase) of
//    the kept observations is 0.65 m;
//  - CODE MGEX (orbits + 5 min clocks in the SP3) for GPS+QZSS at a 7 deg mask: QZSS is never
//    above 9 deg at ESBC; measured J phase RMS 2.7 cm (GPS below 10 deg: 2.5 cm), asserted
//    < 3 cm, not the 2 cm of the issue.
#include "pod/ppp.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <utility>

#include "frames/geodetic.hpp"
#include "io/rinex_obs.hpp"
#include "obs/precise_ephemeris.hpp"
#include "obs/preprocessing.hpp"
#include "support/real_environment.hpp"
#include "support/test_data.hpp"

namespace michi::pod {

namespace {

constexpr const char* kObs = "obs/2020_177/ESBC00DNK_R_20201770000_01D_30S_MO.crx.gz";
constexpr const char* kSp3a = "sp3/2020_176-177/GRG0MGXFIN_20201760000_01D_15M_ORB.SP3.gz";
constexpr const char* kSp3b = "sp3/2020_176-177/GRG0MGXFIN_20201770000_01D_15M_ORB.SP3.gz";
constexpr const char* kClk = "sp3/2020_176-177/GRG0MGXFIN_20201770000_01D_30S_CLK.CLK.gz";
constexpr const char* kCod = "sp3/2020_176-177/COD0MGXFIN_20201770000_01D_05M_ORB.SP3";
constexpr const char* kAtxGps = "antex/sidereon_igs20_gps_sats_plus_TRM59800_LEIAR20.atx";
constexpr const char* kAtx = "antex/orekit_igs20-small.atx";
constexpr const char* kNgs = "antex/ngs_abs.pcv";
constexpr const char* kBlq = "tides/OLOAD_GO.BLQ";

#define MICHI_REQUIRE_PPP_DATA()  \
  do {                            \
    MICHI_REQUIRE_ENVIRONMENT();  \
    MICHI_REQUIRE_DATA(kObs);     \
    MICHI_REQUIRE_DATA(kSp3a);    \
    MICHI_REQUIRE_DATA(kSp3b);    \
    MICHI_REQUIRE_DATA(kClk);     \
    MICHI_REQUIRE_DATA(kAtx);     \
    MICHI_REQUIRE_DATA(kAtxGps);  \
    MICHI_REQUIRE_DATA(kNgs);     \
    MICHI_REQUIRE_DATA(kBlq);     \
  } while (0)

PppInputs grgInputs() {
  PppInputs in;
  in.observations = test::dataFile(kObs);
  in.sp3 = {test::dataFile(kSp3a), test::dataFile(kSp3b)};
  in.clocks = {test::dataFile(kClk)};
  in.antennas = {test::dataFile(kAtxGps), test::dataFile(kAtx), test::dataFile(kNgs)};
  in.blq = test::dataFile(kBlq);  // ESBC is not in it: warned, no ocean loading
  return in;
}

PppOptions gpsOptions() {
  PppOptions o;  // the defaults of config/default.yaml "ppp"
  o.systems = std::string("G");  // (not = "..": GCC 12 false -Wrestrict)
  o.interval_s = 300.0;
  o.elevationMask_deg = 10.0;
  o.ztdModel = std::string("linear");  // (not = "..": GCC 12 false -Wrestrict)
  o.ztdInterval_s = 7200.0;
  return o;
}

// RTKLIB rnx2rtkp 2.4.3 b34 static PPP of the same day at 30 s (the CRX written as plain
// RINEX 3.04 by michi's reader): pos1-posmode=ppp-static, pos1-frequency=l1+2,
// pos1-ionoopt=dual-freq (IF), pos1-tropopt=est-ztd, pos1-tidecorr=on (solid; ESBC is in no
// shipped BLQ file), pos1-navsys=1 (GPS), pos1-elmask=10, pos1-sateph=precise, posopt1-4 on
// (satellite/receiver PCV, wind-up, eclipse exclusion), ant1-anttype=* (from the header),
// ant1-antdelu=0.216, file-satantfile=sidereon igs20 ANTEX, file-rcvantfile=ngs_abs.pcv, GRG
// SP3 176+177 + 30 s CLK; the last epoch of the forward filter (sigma 3 mm per axis).
const Eigen::Vector3d kRtklib(3582104.7675, 532590.1771, 5232755.1462);

// The code-noise floor recomputed from the observations alone (obs::preprocess, as PPP
// configures it: C1W before C1C), over the observations the PPP kept: the IF code minus the IF
// phase with its mean per arc removed. It differs from PppStats::codeNoise_m (code residual
// minus phase residual) only by the model's phase-only terms (wind-up) and the phase residual.
double codeNoiseFromObservations(const PppResult& r, const PppOptions& opt) {
  const io::RinexObsData data = io::readRinexObs(test::dataFile(kObs), *test::realTimeScales());
  obs::PreprocessingOptions po;
  po.interval_s = opt.interval_s;
  po.maxGap_s = opt.maxGap_s;
  po.minArcEpochs = opt.minArcEpochs;
  obs::SignalSelectionOptions signals;
  signals.systems['G'].code1 = {"C1W", "P1", "C1C", "C1"};
  // The same arcs as the PPP's: its elevations (a priori position, the SP3 orbits).
  const obs::PreciseEphemeris eph(grgInputs().sp3, {}, *test::realTimeScales());
  const obs::PreprocessingResult pre = obs::preprocess(data, po, signals, obs::elevationsFrom(eph, r.apriori_m));
  std::map<std::pair<int, time::Epoch>, double> cmc;
  for (const auto& o : pre.observations) cmc[{o.arc, o.epoch}] = o.code_m - o.phase_m;
  std::map<int, std::pair<double, int>> mean;
  std::vector<std::pair<int, double>> kept;
  for (const auto& v : r.residuals) {
    if (!v.codeUsed || !v.phaseUsed) continue;
    const double x = cmc.at({v.arc, v.epoch});
    kept.emplace_back(v.arc, x);
    mean[v.arc].first += x;
    ++mean[v.arc].second;
  }
  double s2 = 0;
  for (const auto& [arc, x] : kept) {
    const double d = x - mean[arc].first / mean[arc].second;
    s2 += d * d;
  }
  return std::sqrt(s2 / static_cast<double>(kept.size()));
}

}  // namespace

TEST(Ppp, EsbcStaticFullDayGps) {
  MICHI_REQUIRE_PPP_DATA();
  const PppResult r = runPpp(grgInputs(), gpsOptions(), test::realEnvironment());
  EXPECT_LT(r.phaseRms_m, 0.010);
  EXPECT_LT(r.codeRms_m, 0.75);
  // The code RMS is at its floor: the code's own noise and multipath (measured 0.650 m, from
  // 1.04 m at 10-20 deg to 0.28-0.36 m above 60 deg), which no model can remove; the model adds
  // 0.18 m in quadrature (satellite code biases of this receiver against the GRG clocks). The
  // floor is above the 0.6 m, which this station's C1W/C2W cannot reach.
  const double floor = codeNoiseFromObservations(r, gpsOptions());
  EXPECT_NEAR(r.overall.codeNoise_m, floor, 0.01);
  EXPECT_GT(floor, 0.6);
  EXPECT_LT(r.codeRms_m - r.overall.codeNoise_m, 0.05);
  EXPECT_GE(r.codeRms_m, r.overall.codeNoise_m);
  ASSERT_GE(r.perElevation.size(), 8u);
  EXPECT_DOUBLE_EQ(r.perElevation.front().low_deg, 10.0);
  EXPECT_GT(r.perElevation.front().stats.codeNoise_m, 2.0 * r.perElevation.back().stats.codeNoise_m);
  EXPECT_GE(r.keptFraction, 0.95);
  EXPECT_GT(r.epochs, 280u);
  const Eigen::Vector3d d = frames::ecefToEnu(r.geodetic, r.position_m - kRtklib);
  EXPECT_LT(d.norm(), 0.05) << "vs RTKLIB E " << d.x() << " N " << d.y() << " U " << d.z();
  // The a priori of the RINEX header is a few cm to dm off: the solution must have moved it
  // by less than a metre (a wrong model moves it by metres).
  EXPECT_LT(r.differenceEnu_m.norm(), 1.0);
  ASSERT_FALSE(r.ztd.empty());
  for (const auto& z : r.ztd) {
    EXPECT_GT(z.value_m, 2.0);  // ESBC is near sea level: ZTD ~ 2.3-2.5 m
    EXPECT_LT(z.value_m, 2.7);
  }
}

TEST(Ppp, EsbcHalfDaysAgree) {
  MICHI_REQUIRE_PPP_DATA();
  const auto& env = test::realEnvironment();
  const auto t0 = env.timeScales().fromYearDoy(2020, 177, 0.0, time::TimeScale::GPST);
  PppOptions a = gpsOptions(), b = gpsOptions();
  a.to = t0 + 43200.0;
  b.from = t0 + 43200.0;
  const PppResult ra = runPpp(grgInputs(), a, env);
  const PppResult rb = runPpp(grgInputs(), b, env);
  const Eigen::Vector3d d = frames::ecefToEnu(ra.geodetic, rb.position_m - ra.position_m);
  EXPECT_LT(std::hypot(d.x(), d.y()), 0.015) << "E " << d.x() << " N " << d.y();
  EXPECT_LT(std::abs(d.z()), 0.03) << "U " << d.z();
}

TEST(Ppp, EsbcCodeMgexQzss) {
  MICHI_REQUIRE_PPP_DATA();
  MICHI_REQUIRE_DATA(kCod);
  PppInputs in = grgInputs();
  in.sp3 = {test::dataFile(kCod)};
  in.clocks.clear();  // the SP3 clocks (5 min)
  PppOptions o = gpsOptions();
  o.systems = std::string("GJ");  // (not = "..": GCC 12 false -Wrestrict)
  o.elevationMask_deg = 7.0;  // QZSS stays below 9 deg at ESBC
  const PppResult r = runPpp(in, o, test::realEnvironment());
  ASSERT_TRUE(r.perSystem.count("J")) << "no QZSS observations";
  EXPECT_LT(r.perSystem.at("J").phaseRms_m, 0.03);
  EXPECT_GT(r.perSystem.at("J").phaseObservations, 50u);
  for (const char* s : {"J01", "J02", "J03"}) {
    ASSERT_TRUE(r.perSatellite.count(s)) << s;
    EXPECT_LT(r.perSatellite.at(s).phaseRms_m, 0.035) << s;
  }
  EXPECT_LT(r.perSystem.at("G").phaseRms_m, 0.013);
  // Like for like: QZSS (all below 10 deg) fits as well as every observation of the 7-10 deg
  // band (measured 2.66 cm against 2.81 cm), i.e. its residuals are the low elevation's, not a
  // QZSS model error.
  ASSERT_FALSE(r.perElevation.empty());
  EXPECT_DOUBLE_EQ(r.perElevation.front().high_deg, 10.0);
  EXPECT_LT(r.perSystem.at("J").phaseRms_m, 1.1 * r.perElevation.front().stats.phaseRms_m);
  // QZS-4 (J03) is not in the igs20 subset: the QZS-2 fallback is reported.
  bool fallback = false;
  for (const auto& f : r.antennaFallbacks) fallback = fallback || f.rfind("J03", 0) == 0;
  EXPECT_TRUE(fallback);
  const Eigen::Vector3d d = frames::ecefToEnu(r.geodetic, r.position_m - kRtklib);
  EXPECT_LT(d.norm(), 0.05) << "vs RTKLIB E " << d.x() << " N " << d.y() << " U " << d.z();
}

TEST(Ppp, EsbcKinematicScattersAroundStatic) {
  // Kinematic (a position per epoch, pre-eliminated with the clock), 6 h at 5 min: the epoch
  // positions scatter about the RTKLIB static position by a few cm (24 h measured: E 2.0,
  // N 3.6, U 4.5 cm RMS); a wrong partial or sign gives metres.
  MICHI_REQUIRE_PPP_DATA();
  const auto& env = test::realEnvironment();
  const auto t0 = env.timeScales().fromYearDoy(2020, 177, 0.0, time::TimeScale::GPST);
  PppOptions o = gpsOptions();
  o.kinematic = true;
  o.from = t0 + 6 * 3600.0;
  o.to = t0 + 12 * 3600.0;
  const PppResult r = runPpp(grgInputs(), o, env);
  ASSERT_GT(r.kinematicPositions.size(), 60u);
  Eigen::Vector3d sum2 = Eigen::Vector3d::Zero();
  for (const auto& k : r.kinematicPositions) {
    const Eigen::Vector3d d = frames::ecefToEnu(r.geodetic, k.position_m - kRtklib);
    sum2 += d.cwiseProduct(d);
  }
  const Eigen::Vector3d rms = (sum2 / static_cast<double>(r.kinematicPositions.size())).cwiseSqrt();
  EXPECT_LT(rms.x(), 0.06);
  EXPECT_LT(rms.y(), 0.08);
  EXPECT_LT(rms.z(), 0.12);
  EXPECT_LT(r.phaseRms_m, 0.010);
}

TEST(Ppp, MissingProductsAndAntennaAreWarnedAndCounted) {
  // Only the igs20 subset (no ngs_abs.pcv: ESBC's ASH701945E_M SCIS is absent) and orbits
  // without clock file for some satellites: the run completes, warns and counts.
  MICHI_REQUIRE_PPP_DATA();
  PppInputs in = grgInputs();
  in.antennas = {test::dataFile(kAtxGps), test::dataFile(kAtx)};
  PppOptions o = gpsOptions();
  // GRG has no QZSS products: QZSS satellites skipped and counted.
  o.systems = std::string("GJ");  // (not = "..": GCC 12 false -Wrestrict)
  const auto& env = test::realEnvironment();
  const auto t0 = env.timeScales().fromYearDoy(2020, 177, 0.0, time::TimeScale::GPST);
  o.to = t0 + 4 * 3600.0;
  const PppResult r = runPpp(in, o, env);
  bool antennaWarned = false;
  for (const auto& w : r.warnings) antennaWarned = antennaWarned || w.find("receiver antenna") != std::string::npos;
  EXPECT_TRUE(antennaWarned);
  EXPECT_FALSE(r.skippedSatellites.empty());
  for (const auto& s : r.skippedSatellites) EXPECT_EQ(s[0], 'J') << s;
  EXPECT_GT(r.rejected.at("no products"), 0u);
  EXPECT_GT(r.keptPhase, 300u);  // 4 h at 5 min, ~8 satellites above 10 deg
}

}  // namespace michi::pod
