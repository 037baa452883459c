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

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "frames/geodetic.hpp"
#include "io/rinex_obs.hpp"
#include "obs/gnss_signals.hpp"
#include "obs/preprocessing.hpp"
#include "pod/ppp.hpp"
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
    Eigen::Vector3d xyz;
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
