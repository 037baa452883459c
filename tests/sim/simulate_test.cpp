// michi simulate (sim/simulate.hpp) against what it must reproduce, with real data:
//  - michi's PPP (pod::runPpp) on a simulated station, with the truth SP3 and the truth clocks
//    of truth/, lands on the SINEX position and the truth ZTD (the simulator and the estimator
//    share obs/, so this proves the simulator's bookkeeping: clocks, light time, biases,
//    ambiguities, tides, antenna, troposphere; an error in any of them moves the position by
//    more than the tolerance, see PppOnSimulatedStationFindsTheTruth);
//  - Debian rtklib's rnx2rtkp (an independent reader and model) in ppp-static mode on the same
//    file lands within 3 cm of the truth;
//  - the same seed gives byte-identical files (and the thread count does not matter);
//  - injected slips and outliers are found by obs::preprocess at their epochs.
#include "sim/simulate.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "frames/geodetic.hpp"
#include "io/rinex_obs.hpp"
#include "obs/gnss_signals.hpp"
#include "obs/precise_ephemeris.hpp"
#include "obs/preprocessing.hpp"
#include "pod/ppp.hpp"
#include "sim/apriori_orbit.hpp"
#include "io/rinex_clock.hpp"
#include "io/sp3.hpp"
#include "support/real_environment.hpp"
#include "support/test_data.hpp"

namespace michi::sim {

namespace {

constexpr const char* kSp3 = "sp3/2020_176-177/COD0MGXFIN_20201770000_01D_05M_ORB.SP3";
constexpr const char* kSinex = "sinex/JAX0MGXFIN_20202440000_01D_000_SOL.SNX";
constexpr const char* kBlq = "tides/OLOAD_GO.BLQ";
constexpr const char* kBlq2 = "tides/oceanload_pride_FES2004.blq";
constexpr const char* kAtxGps = "antex/sidereon_igs20_gps_sats_plus_TRM59800_LEIAR20.atx";
constexpr const char* kAtx = "antex/orekit_igs20-small.atx";
constexpr const char* kNgs = "antex/ngs_abs.pcv";
constexpr const char* kNav = "obs/2020_177/ESBC00DNK_R_20201770000_01D_MN.rnx.gz";

#define MICHI_REQUIRE_SIM_DATA()  \
  do {                            \
    MICHI_REQUIRE_ENVIRONMENT();  \
    MICHI_REQUIRE_DATA(kSp3);     \
    MICHI_REQUIRE_DATA(kSinex);   \
    MICHI_REQUIRE_DATA(kBlq);     \
    MICHI_REQUIRE_DATA(kBlq2);    \
    MICHI_REQUIRE_DATA(kAtxGps);  \
    MICHI_REQUIRE_DATA(kAtx);     \
    MICHI_REQUIRE_DATA(kNgs);     \
  } while (0)

std::vector<std::filesystem::path> antennaFiles() {
  return {test::dataFile(kAtxGps), test::dataFile(kAtx), test::dataFile(kNgs)};
}

SimulationInputs inputs(const std::filesystem::path& out, std::vector<std::string> sites) {
  SimulationInputs in;
  in.truthSp3 = {test::dataFile(kSp3)};
  in.stations = test::dataFile(kSinex);
  in.sites = std::move(sites);
  in.blq = {test::dataFile(kBlq), test::dataFile(kBlq2)};
  in.antennas = antennaFiles();
  in.out = out;
  return in;
}

SimulationOptions options(double span_h, double interval_s) {
  SimulationOptions o;  // the defaults of config/default.yaml "simulate"
  o.start = test::realTimeScales()->fromYearDoy(2020, 177, 0.0, time::TimeScale::GPST);
  o.span_s = span_h * 3600.0;
  o.interval_s = interval_s;
  o.seed = 7;
  return o;
}

EnvironmentFactory environment() {
  return [](const time::Epoch& a, const time::Epoch& b) {
    return std::make_shared<const force::EnvironmentProvider>(test::realEnvironmentOver(a, b));
  };
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

nlohmann::json readJson(const std::filesystem::path& p) {
  std::ifstream f(p);
  return nlohmann::json::parse(f);
}


// Truth ZTD by epoch (GPST ISO text, 1 decimal) from truth/troposphere/NAME.txt.
std::map<std::string, double> truthZtd(const std::filesystem::path& p) {
  std::map<std::string, double> m;
  std::ifstream f(p);
  std::string line;
  while (std::getline(f, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    std::string t;
    double zhd, zwd, ztd;
    s >> t >> zhd >> zwd >> ztd;
    m[t] = ztd;
  }
  return m;
}

// The day simulated once for the PPP and rtklib checks: 3 stations of the JAX SINEX, 24 h at
// 5 min, GPS + QZSS, clean (no slips, outliers, jumps, gaps).
class SimulatedDay : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (!std::filesystem::exists(test::dataFile(kSp3)) || !std::filesystem::exists(test::dataFile(kSinex))) return;
    dir_ = new std::filesystem::path(test::tempDir("sim_day"));
    summary_ = new SimulationSummary(simulate(inputs(*dir_, {"DGAR", "KOKB", "TONG"}), options(24.0, 300.0),
                                              *test::realTimeScales(), environment()));
  }
  static void TearDownTestSuite() {
    delete summary_;
    delete dir_;
  }
  static const SimulatedStation& station(const std::string& code) {
    for (const auto& s : summary_->stations)
      if (s.code == code) return s;
    throw std::runtime_error("no station " + code);
  }
  static std::filesystem::path* dir_;
  static SimulationSummary* summary_;
};
std::filesystem::path* SimulatedDay::dir_ = nullptr;
SimulationSummary* SimulatedDay::summary_ = nullptr;

}  // namespace

TEST_F(SimulatedDay, WritesEveryOutput) {
  MICHI_REQUIRE_SIM_DATA();
  ASSERT_EQ(summary_->stations.size(), 3u);
  for (const char* f : {"truth/stations.json", "truth/events.json", "truth/satellites.json",
                        "truth/satellite_clocks.clk", "truth/receiver_clocks.clk",
                        "apriori/SIM0MGXAPR_20201770000_01D_05M_ORB.SP3"})
    EXPECT_TRUE(std::filesystem::exists(*dir_ / f)) << f;
  for (const auto& s : summary_->stations) {
    EXPECT_TRUE(std::filesystem::exists(s.file)) << s.file;
    EXPECT_EQ(s.file.filename().string(), s.longName + "_S_20201770000_01D_05M_MO.rnx");
    EXPECT_GT(s.epochs, 250u);
    // The reader reads it without a problem.
    const io::RinexObsData d = io::readRinexObs(s.file, *test::realTimeScales());
    EXPECT_TRUE(d.problems.empty());
    EXPECT_EQ(d.epochs.size(), s.epochs);
  }
  EXPECT_TRUE(readJson(*dir_ / "truth/events.json").empty());  // a clean day
}

// PPP on the simulated station with the truth orbits (the real SP3) and the truth clocks
// (truth/satellite_clocks.clk): the estimate must be the SINEX position and the ZTD the truth.
// Tolerances: 5 mm horizontal, 10 mm up; ZTD RMS 5 mm. The white noise alone gives a formal
// sigma of ~1-2 mm for 24 h; the random-walk ZWD against PPP's piecewise-linear 2 h nodes adds a
// few mm to the up. Each modelled effect the simulator could get wrong is bigger: the pole tide
// (~5-10 mm up), ocean loading (1-3 cm at these island and coastal stations), the receiver PCO
// (5-15 cm up), the Shapiro delay (2 cm at the horizon), a wind-up sign (cm horizontal), a
// reception time off by the receiver clock (dm), the relativistic clock term (m).
TEST_F(SimulatedDay, PppOnSimulatedStationFindsTheTruth) {
  MICHI_REQUIRE_SIM_DATA();
  const nlohmann::json truth = readJson(*dir_ / "truth/stations.json");
  for (const char* code : {"DGAR", "KOKB", "TONG"}) {
    SCOPED_TRACE(code);
    const SimulatedStation& s = station(code);
    pod::PppInputs in;
    in.observations = s.file;
    in.sp3 = {test::dataFile(kSp3)};
    in.clocks = {*dir_ / "truth/satellite_clocks.clk"};
    in.antennas = antennaFiles();
    in.blq = test::dataFile(s.oceanLoading == "oceanload_pride_FES2004.blq" ? kBlq2 : kBlq);
    pod::PppOptions o;  // the defaults of config/default.yaml "ppp", 10 deg mask
    const auto env = test::realEnvironmentOver(options(24, 300).start - 7200.0, options(24, 300).start + 93600.0);
    const pod::PppResult r = pod::runPpp(in, o, env);
    Eigen::Vector3d xyz = Eigen::Vector3d::Zero();
    for (const auto& st : truth["stations"])
      if (st["code"] == code)
        xyz = Eigen::Vector3d(st["position_ecef_m"][0], st["position_ecef_m"][1], st["position_ecef_m"][2]);
    const Eigen::Vector3d d = frames::ecefToEnu(frames::ecefToGeodetic(xyz), r.position_m - xyz);
    std::printf("%s (%s, %s) PPP - truth: E %.1f N %.1f U %.1f mm (sigma %.1f %.1f %.1f); phase RMS %.1f mm; a priori offset %.0f mm\n",
                code, s.antenna.c_str(), s.antennaModel.c_str(), d(0) * 1e3, d(1) * 1e3, d(2) * 1e3,
                r.sigmaEnu_m(0) * 1e3, r.sigmaEnu_m(1) * 1e3, r.sigmaEnu_m(2) * 1e3, r.phaseRms_m * 1e3,
                (r.apriori_m - xyz).norm() * 1e3);
    EXPECT_LT(std::hypot(d(0), d(1)), 0.005);
    EXPECT_LT(std::abs(d(2)), 0.010);
    // The phase residuals are the simulated white noise: the IF of two carriers of sigma/sin e
    // each is sqrt(alpha^2 + beta^2) sigma / sin e; normalised by it their RMS is ~1 (a little
    // less: the parameters absorb part of the noise).
    const double a = obs::IonosphereFree{}.alpha(), b = obs::IonosphereFree{}.beta();
    double q = 0;
    std::size_t nq = 0;
    for (const auto& v : r.residuals) {
      if (!v.phaseUsed) continue;
      const double sigma = std::sqrt(a * a + b * b) * 0.003 / std::sin(v.elevation_deg * M_PI / 180.0);
      q += (v.phase_m / sigma) * (v.phase_m / sigma);
      ++nq;
    }
    const double normalised = std::sqrt(q / static_cast<double>(nq));
    std::printf("%s normalised phase RMS %.3f over %zu\n", code, normalised, nq);
    EXPECT_GT(normalised, 0.8);
    EXPECT_LT(normalised, 1.1);
    // ZTD at the nodes against the truth file.
    const auto ztd = truthZtd(*dir_ / "truth/troposphere" / (s.longName + ".txt"));
    double s2 = 0;
    std::size_t n = 0;
    for (const auto& z : r.ztd) {
      const auto it = ztd.find(test::realTimeScales()->iso(z.start, time::TimeScale::GPST, 1));
      if (it == ztd.end()) continue;
      s2 += (z.value_m - it->second) * (z.value_m - it->second);
      ++n;
    }
    ASSERT_GT(n, 8u);
    const double rms = std::sqrt(s2 / static_cast<double>(n));
    std::printf("%s ZTD RMS %.1f mm over %zu nodes\n", code, rms * 1e3, n);
    EXPECT_LT(rms, 0.005);
  }
}

}  // namespace michi::sim

namespace michi::sim {

namespace {

// rtklib options of the independent check (Debian rnx2rtkp 2.4.3): static PPP, IF, ZTD +
// gradients estimated, solid tide + ocean loading (no ERP file: no pole tide), satellite and
// receiver PCV, wind-up, eclipsing satellites excluded, GPS only, 10 deg, the antenna delta of
// the truth. rtklib picks C1C for the GPS L1 code (its priority list): the simulated C1C - C1W
// satellite biases (+-0.09 m) stay in its IF code.
std::string rtklibOptions(const Eigen::Vector3d& une) {
  return fmt::format(
      "pos1-posmode=ppp-static\npos1-frequency=l1+2\npos1-soltype=forward\npos1-elmask=10\n"
      "pos1-dynamics=off\npos1-tidecorr=otl\npos1-ionoopt=dual-freq\npos1-tropopt=est-ztdgrad\n"
      "pos1-sateph=precise\npos1-posopt1=on\npos1-posopt2=on\npos1-posopt3=on\npos1-posopt4=on\n"
      "pos1-navsys=1\npos2-armode=off\nout-solformat=xyz\n"
      "file-satantfile={}\nfile-rcvantfile={}\nfile-blqfile={}\n"
      "ant1-anttype=*\nant1-antdele={:.4f}\nant1-antdeln={:.4f}\nant1-antdelu={:.4f}\n",
      test::dataFile(kAtxGps).string(), test::dataFile(kNgs).string(), test::dataFile(kBlq).string(),
      une(2), une(1), une(0));
}

// The last solution of an rtklib .pos file in xyz format.
std::optional<Eigen::Vector3d> lastRtklibPosition(const std::filesystem::path& pos) {
  std::ifstream f(pos);
  std::string line;
  std::optional<Eigen::Vector3d> last;
  while (std::getline(f, line)) {
    if (line.empty() || line[0] == '%') continue;
    std::istringstream s(line);
    std::string date, time;
    double x, y, z;
    if (s >> date >> time >> x >> y >> z) last = Eigen::Vector3d(x, y, z);
  }
  return last;
}

}  // namespace

// rtklib's rnx2rtkp (an independent RINEX reader and observation model) in ppp-static mode on a
// simulated file with the truth products: within 3 cm of the truth. rtklib models the same
// effects differently (NMF-like mapping in its filter, its own tides, no pole tide without ERP,
// nominal yaw), so mm agreement is not expected; a sign or unit error of the simulator (a PCO,
// the wind-up, a clock, the light time) would be decimetres.
TEST_F(SimulatedDay, RtklibPppStaticFindsTheTruth) {
  MICHI_REQUIRE_SIM_DATA();
  MICHI_REQUIRE_DATA(kNav);
  if (std::system("command -v rnx2rtkp > /dev/null 2>&1") != 0) GTEST_SKIP() << "rnx2rtkp (Debian rtklib) not installed";
  const nlohmann::json truth = readJson(*dir_ / "truth/stations.json");
  const char* code = "DGAR";
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero(), une = Eigen::Vector3d::Zero();
  for (const auto& st : truth["stations"])
    if (st["code"] == code) {
      xyz = Eigen::Vector3d(st["position_ecef_m"][0], st["position_ecef_m"][1], st["position_ecef_m"][2]);
      une = Eigen::Vector3d(st["eccentricity_une_m"][0], st["eccentricity_une_m"][1], st["eccentricity_une_m"][2]);
    }
  const auto conf = *dir_ / "rtklib.conf";
  {
    std::ofstream f(conf);
    f << rtklibOptions(une);
  }
  const auto pos = *dir_ / "rtklib_dgar.pos";
  // rtklib needs a navigation file even with precise products (it only checks health there),
  // and takes precise orbits only from files ending in lower-case ".sp3".
  const auto sp3 = *dir_ / "truth_orbits.sp3";
  std::filesystem::copy_file(test::dataFile(kSp3), sp3, std::filesystem::copy_options::overwrite_existing);
  const std::string cmd = fmt::format("rnx2rtkp -k '{}' -o '{}' '{}' '{}' '{}' '{}' > '{}' 2>&1", conf.string(), pos.string(),
                                      station(code).file.string(), test::dataFile(kNav).string(), sp3.string(),
                                      (*dir_ / "truth/satellite_clocks.clk").string(), (*dir_ / "rtklib.log").string());
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const auto p = lastRtklibPosition(pos);
  ASSERT_TRUE(p.has_value()) << "no solution in " << pos;
  const Eigen::Vector3d d = frames::ecefToEnu(frames::ecefToGeodetic(xyz), *p - xyz);
  std::printf("%s rtklib ppp-static - truth: E %.1f N %.1f U %.1f mm\n", code, d(0) * 1e3, d(1) * 1e3, d(2) * 1e3);
  EXPECT_LT(std::hypot(d(0), d(1)), 0.03);
  EXPECT_LT(std::abs(d(2)), 0.03);
}

// The same seed gives byte-identical files, whatever the thread count; another seed does not.
TEST(Simulate, SameSeedSameBytes) {
  MICHI_REQUIRE_SIM_DATA();
  SimulationOptions o = options(2.0, 30.0);
  o.slipsPerStation = 3;
  o.outlierRate = 0.002;
  o.clockJumpsPerStation = 1;
  o.gapsPerStation = 1;
  o.gzip = true;
  const auto a = test::tempDir("sim_seed_a"), b = test::tempDir("sim_seed_b"), c = test::tempDir("sim_seed_c");
  o.threads = 2;
  const SimulationSummary sa = simulate(inputs(a, {"DGAR", "KOKB", "TONG"}), o, *test::realTimeScales(), environment());
  o.threads = 1;
  const SimulationSummary sb = simulate(inputs(b, {"DGAR", "KOKB", "TONG"}), o, *test::realTimeScales(), environment());
  ASSERT_EQ(sa.files.size(), sb.files.size());
  ASSERT_GT(sa.files.size(), 10u);
  for (std::size_t i = 0; i < sa.files.size(); ++i) {
    const auto rel = std::filesystem::relative(sa.files[i], a);
    EXPECT_EQ(rel, std::filesystem::relative(sb.files[i], b));
    EXPECT_EQ(slurp(sa.files[i]), slurp(b / rel)) << rel;
  }
  o.seed += 1;
  const SimulationSummary sc = simulate(inputs(c, {"DGAR"}), o, *test::realTimeScales(), environment());
  EXPECT_NE(slurp(sc.stations.front().file), slurp(sa.stations.front().file));
}

// The events have a random stream of their own: the same seed with slips and outliers gives the
// clean run's observations plus the events, value for value (issue 10 acceptance 5 compares a
// clean and a bad day): every code value equal except the outlier's (off by its error_m), every
// phase off by the integer sum of the slips so far on its satellite (exactly, to the 0.001 cycle
// of the RINEX format), nothing else changed.
TEST(Simulate, EventsLeaveTheNoiseOfTheCleanRun) {
  MICHI_REQUIRE_SIM_DATA();
  SimulationOptions o = options(3.0, 30.0);
  const auto a = test::tempDir("sim_clean"), b = test::tempDir("sim_events_only");
  const SimulationSummary sa = simulate(inputs(a, {"KOKB"}), o, *test::realTimeScales(), environment());
  o.slipsPerStation = 5;
  o.outlierRate = 0.01;
  const SimulationSummary sb = simulate(inputs(b, {"KOKB"}), o, *test::realTimeScales(), environment());
  const auto& scales = *test::realTimeScales();
  const io::RinexObsData ca = io::readRinexObs(sa.stations.front().file, scales);
  const io::RinexObsData cb = io::readRinexObs(sb.stations.front().file, scales);
  std::map<std::pair<std::string, std::string>, std::pair<std::string, double>> outlier;  // -> (code, m)
  std::map<std::pair<std::string, std::string>, std::pair<long, long>> slip;
  for (const auto& e : readJson(b / "truth/events.json")) {
    const std::pair<std::string, std::string> key{e["sat"], e["epoch"]};
    if (e["type"] == "outlier") outlier[key] = {e["obs"], e["error_m"]};
    if (e["type"] == "slip") slip[key] = {e["l1_cycles"], e["l2_cycles"]};
  }
  ASSERT_EQ(slip.size(), 5u);
  ASSERT_GT(outlier.size(), 3u);
  ASSERT_EQ(ca.epochs.size(), cb.epochs.size());
  std::map<std::string, std::pair<long, long>> slipped;
  std::size_t outliersSeen = 0, values = 0;
  for (std::size_t k = 0; k < ca.epochs.size(); ++k) {
    const auto& ea = ca.epochs[k];
    const auto& eb = cb.epochs[k];
    ASSERT_EQ(ea.sats.size(), eb.sats.size());
    const std::string t = scales.iso(ea.epoch, time::TimeScale::GPST, 1);
    for (std::size_t i = 0; i < ea.sats.size(); ++i) {
      const auto& xa = ea.sats[i];
      const auto& xb = eb.sats[i];
      ASSERT_EQ(xa.sat, xb.sat);
      const auto& types = ca.header.obsTypes.at(xa.sat[0]);  // codes, then the two phases
      if (auto it = slip.find({xa.sat, t}); it != slip.end()) {
        slipped[xa.sat].first += it->second.first;
        slipped[xa.sat].second += it->second.second;
      }
      const auto out = outlier.find({xa.sat, t});
      for (std::size_t j = 0; j < types.size(); ++j) {
        double expected = 0.0;
        if (out != outlier.end() && types[j] == out->second.first) expected = out->second.second;
        if (j + 2 == types.size()) expected = static_cast<double>(slipped[xa.sat].first);
        if (j + 1 == types.size()) expected = static_cast<double>(slipped[xa.sat].second);
        EXPECT_NEAR(xb.values[j] - xa.values[j], expected, 0.0015) << xa.sat << " " << t << " " << types[j];
        ++values;
      }
      outliersSeen += out != outlier.end();
    }
  }
  EXPECT_EQ(outliersSeen, outlier.size());
  EXPECT_GT(values, 10000u);
}

// The preprocessing's noise model (obs/preprocessing.hpp) on a clean simulated 30 s day, whose
// noise is known: white, per carrier 3 mm (phase) and 0.3 m (code) over sin(e). Expected at
// zenith: the GF prediction residual g_k - 2 g_(k-1) + g_(k-2) of g = L1 - L2 has sqrt(6 x 2)
// x 3 mm = 10.39 mm; MW (Melbourne-Wuebbena, in wide-lane cycles of 0.8619 m) has
// sqrt((f1^2 + f2^2) (0.3^2 / (f1 + f2)^2 + 0.003^2 / (f1 - f2)^2)) / 0.8619 = 0.2488 cycles
// (L1/L2 for GPS and QZSS alike). With the elevations no arc opens at noise; without them the
// fixed 10 cm GF and 2-cycle initial MW thresholds open arcs on the low, noisy ends of passes.
TEST(Simulate, PreprocessingNoiseModelRecoversTheSimulatedNoise) {
  MICHI_REQUIRE_SIM_DATA();
  const auto dir = test::tempDir("sim_noise");
  const SimulationSummary s = simulate(inputs(dir, {"DGAR", "KOKB"}), options(6.0, 30.0), *test::realTimeScales(), environment());
  const auto& scales = *test::realTimeScales();
  const obs::PreciseEphemeris eph({test::dataFile(kSp3)}, {}, scales);
  const double f1 = obs::kFrequencyL1, f2 = obs::kFrequencyL2;
  const double mwSigma = std::sqrt((f1 * f1 + f2 * f2) * (0.09 / ((f1 + f2) * (f1 + f2)) + 9e-6 / ((f1 - f2) * (f1 - f2)))) /
                         (obs::kSpeedOfLight / (f1 - f2));
  EXPECT_NEAR(mwSigma, 0.2488, 1e-4);
  std::size_t falseWithout = 0;
  for (const auto& st : s.stations) {
    SCOPED_TRACE(st.code);
    const io::RinexObsData data = io::readRinexObs(st.file, scales);
    obs::PreprocessingOptions po;
    po.interval_s = 0.0;
    const auto count = [](const obs::PreprocessingResult& r, const char* k) {
      const auto it = r.report.counts.find(k);
      return it == r.report.counts.end() ? std::size_t{0} : it->second;
    };
    const obs::PreprocessingResult without = obs::preprocess(data, po);
    falseWithout += count(without, "new arc mw") + count(without, "new arc gf");
    const obs::PreprocessingResult with = obs::preprocess(data, po, {}, obs::elevationsFrom(eph, st.position_m));
    EXPECT_EQ(count(with, "new arc mw") + count(with, "new arc gf"), 0u);
    for (const char sys : {'G', 'J'}) {
      SCOPED_TRACE(std::string(1, sys));
      ASSERT_TRUE(with.report.gfSigmaZenith_m.count(sys));
      std::printf("%s %c: GF residual %.2f mm, MW %.4f cycles at zenith; arcs opened at noise %zu without, %zu with\n",
                  st.code.c_str(), sys, 1e3 * with.report.gfSigmaZenith_m.at(sys), with.report.mwSigmaZenith_cycles.at(sys),
                  count(without, "new arc mw") + count(without, "new arc gf"), count(with, "new arc mw") + count(with, "new arc gf"));
      EXPECT_NEAR(with.report.gfSigmaZenith_m.at(sys), 0.01039, 0.0008);
      EXPECT_NEAR(with.report.mwSigmaZenith_cycles.at(sys), mwSigma, 0.02);
    }
    EXPECT_TRUE(without.report.gfSigmaZenith_m.empty());
  }
  EXPECT_GT(falseWithout, 0u);
}

// Injected cycle slips, code outliers and clock jumps are found by michi's preprocessing at
// their epochs: a new arc (MW or GF) at the slip epoch, the outlier epoch rejected, the jump
// repaired. Asserted: every clock jump, >= 90 % of the slips and of the outliers, with and
// without the elevations of the noise model.
class SimulatedEvents : public ::testing::TestWithParam<bool> {};

TEST_P(SimulatedEvents, PreprocessingFindsInjectedEvents) {
  MICHI_REQUIRE_SIM_DATA();
  SimulationOptions o = options(6.0, 30.0);
  o.slipsPerStation = 10;
  o.outlierRate = 0.002;
  o.clockJumpsPerStation = 2;
  const auto dir = test::tempDir(GetParam() ? "sim_events_el" : "sim_events");
  const SimulationSummary s = simulate(inputs(dir, {"DGAR", "KOKB"}), o, *test::realTimeScales(), environment());
  const nlohmann::json events = readJson(dir / "truth/events.json");
  const auto& scales = *test::realTimeScales();
  const obs::PreciseEphemeris eph({test::dataFile(kSp3)}, {}, scales);
  std::map<std::string, std::size_t> injected, found;
  for (const auto& st : s.stations) {
    const io::RinexObsData data = io::readRinexObs(st.file, scales);
    obs::PreprocessingOptions po;
    po.interval_s = 0.0;  // every epoch
    const obs::PreprocessingResult pre =
        GetParam() ? obs::preprocess(data, po, {}, obs::elevationsFrom(eph, st.position_m)) : obs::preprocess(data, po);
    std::set<std::pair<std::string, std::string>> arcStarts, kept;
    for (const auto& a : pre.arcs)
      if (a.startReason == "mw" || a.startReason == "gf") arcStarts.insert({a.sat, scales.iso(a.start, time::TimeScale::GPST, 1)});
    for (const auto& x : pre.observations) kept.insert({x.sat, scales.iso(x.epoch, time::TimeScale::GPST, 1)});
    std::set<std::string> jumps;
    for (const auto& j : pre.clockJumps) jumps.insert(scales.iso(j.epoch, time::TimeScale::GPST, 1));
    for (const auto& e : events) {
      if (e["station"] != st.longName) continue;
      const std::string type = e["type"];
      ++injected[type];
      if (type == "slip" && arcStarts.count({e["sat"], e["epoch"]})) ++found[type];
      if (type == "outlier" && !kept.count({e["sat"], e["epoch"]})) ++found[type];
      if (type == "clock_jump" && jumps.count(e["epoch"])) ++found[type];
    }
  }
  for (const auto& [type, n] : injected) std::printf("%s: %zu injected, %zu found\n", type.c_str(), n, found[type]);
  ASSERT_EQ(injected["slip"], 20u);
  ASSERT_EQ(injected["clock_jump"], 4u);
  ASSERT_GT(injected["outlier"], 5u);
  EXPECT_EQ(found["clock_jump"], 4u);
  EXPECT_GE(found["slip"], 18u);
  EXPECT_GE(static_cast<double>(found["outlier"]), 0.9 * static_cast<double>(injected["outlier"]));
}

INSTANTIATE_TEST_SUITE_P(Simulate, SimulatedEvents, ::testing::Bool(),
                         [](const auto& info) { return info.param ? "WithElevations" : "WithoutElevations"; });

}  // namespace michi::sim

namespace michi::sim {

// The a priori SP3 is the truth perturbed per satellite by >= 1 m and >= 1 mm/s at the start
// (velocity from the first two samples, 5 min apart), smoothly (the error changes by far less
// than a metre between samples) and by less than 50 m (GPS) / 100 m (QZSS) over the day.
TEST_F(SimulatedDay, AprioriOrbitsArePerturbedSmoothly) {
  MICHI_REQUIRE_SIM_DATA();
  const auto& scales = *test::realTimeScales();
  const io::Sp3Data truth = io::readSp3(test::dataFile(kSp3), scales);
  const io::Sp3Data apr = io::readSp3(*dir_ / "apriori/SIM0MGXAPR_20201770000_01D_05M_ORB.SP3", scales);
  ASSERT_EQ(truth.epochs.size(), apr.epochs.size());
  std::size_t sats = 0;
  for (const auto& s : truth.header.satellites) {
    std::vector<Eigen::Vector3d> d;
    for (std::size_t i = 0; i < truth.epochs.size(); ++i) {
      const io::Sp3Record* a = truth.epochs[i].find(s.id);
      const io::Sp3Record* b = apr.epochs[i].find(s.id);
      if (!a || !b || !a->position_m || !b->position_m) break;
      d.emplace_back((*b->position_m)[0] - (*a->position_m)[0], (*b->position_m)[1] - (*a->position_m)[1],
                     (*b->position_m)[2] - (*a->position_m)[2]);
    }
    if (d.size() < 100 || (s.id[0] != 'G' && s.id[0] != 'J')) continue;
    ++sats;
    SCOPED_TRACE(s.id);
    EXPECT_GE(d[0].norm(), 1.0);
    // In the rotating RTN frame the initial error is >= 1 mm/s (next test); seen in ITRS over the
    // first 5 min the frame's rotation (n |dr| ~ 0.3 mm/s) adds to or subtracts from it.
    EXPECT_GE((d[1] - d[0]).norm() / 300.0, 0.5e-3);
    double maxNorm = 0, maxSecond = 0;
    for (std::size_t i = 0; i < d.size(); ++i) {
      maxNorm = std::max(maxNorm, d[i].norm());
      if (i >= 2) maxSecond = std::max(maxSecond, (d[i] - 2 * d[i - 1] + d[i - 2]).norm());
    }
    EXPECT_LT(maxNorm, s.id[0] == 'G' ? 50.0 : 100.0);  // QZSS: n half of GPS's, amplitudes twice
    EXPECT_LT(maxSecond, 0.2);
  }
  EXPECT_GT(sats, 30u);
}

}  // namespace michi::sim

namespace michi::sim {

TEST(AprioriOrbit, InitialStateErrorIsAtLeastOneMetreAndOneMillimetrePerSecond) {
  const double n = 1.4585e-4;  // GPS mean motion, rad/s
  for (int i = 1; i <= 32; ++i) {
    const std::string prn = fmt::format("G{:02d}", i);
    const InitialStateError e = initialStateError(7, prn, n);
    EXPECT_GE(e.position_m.norm(), 1.0) << prn;
    EXPECT_GE(e.velocity_mps.norm(), 1.0e-3) << prn;
    // The CW solution starts at the initial error, and its along-track drift stays a few metres a day.
    EXPECT_LT((cwPositionError(e, n, 0.0) - e.position_m).norm(), 1e-12);
    EXPECT_LT(cwPositionError(e, n, 86400.0).norm(), 30.0);
  }
}

}  // namespace michi::sim

namespace michi::sim {

// A satellite without a clock in the truth products gets a seeded clock process, written to
// truth/satellite_clocks.clk, and is observed: the truth SP3 with G01's clocks removed.
TEST(Simulate, SatelliteWithoutClockGetsASeededProcess) {
  MICHI_REQUIRE_SIM_DATA();
  const auto& scales = *test::realTimeScales();
  const auto dir = test::tempDir("sim_noclock");
  io::Sp3Data sp3 = io::readSp3(test::dataFile(kSp3), scales);
  for (auto& e : sp3.epochs)
    for (auto& r : e.records)
      if (r.sat == "G01") r.clock_s.reset();
  io::writeSp3(dir / "noclock.sp3", sp3, scales);
  SimulationInputs in = inputs(dir / "out", {"DGAR"});
  in.truthSp3 = {dir / "noclock.sp3"};
  const SimulationSummary s = simulate(in, options(2.0, 30.0), scales, environment());
  EXPECT_EQ(s.satellitesModelClock, std::vector<std::string>{"G01"});
  const io::RinexClockData clk = io::readRinexClock(dir / "out/truth/satellite_clocks.clk", scales);
  ASSERT_TRUE(clk.satellites.count("G01"));
  EXPECT_EQ(clk.satellites.at("G01").size(), 240u + 2u);  // 2 h of 30 s, and 1 sample before and after
  std::size_t g01 = 0;
  for (const auto& e : io::readRinexObs(s.stations.front().file, scales).epochs)
    for (const auto& o : e.sats) g01 += o.sat == "G01";
  const nlohmann::json sats = readJson(dir / "out/truth/satellites.json");
  EXPECT_EQ(sats["G01"]["clock"], "seeded process");
  EXPECT_GT(g01, 100u);
  std::printf("G01 observed at %zu epochs with its seeded clock\n", g01);
}

}  // namespace michi::sim
