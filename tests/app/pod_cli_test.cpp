// michi pod end to end (issue 10), against what it must find:
//  - a simulated network (michi simulate: the real ESA orbits and clocks of 2016-02-13 as truth,
//    13 IGS stations at their SINEX positions): the orbits against the truth SP3 and consistent
//    with their formal sigmas, the satellite clocks against the truth clocks, the stations
//    against the SINEX; a corrupt RINEX file is reported with its file and line and left out;
//  - the real 2016-02-13 network (20 IGS stations, a priori from the previous day's ESA
//    product): the orbits against ESA's final orbits of the day, the phase residuals.
// The truth (ESA's SP3, the simulator's clocks) is never an input of the POD.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "support/json_file.hpp"
#include "support/run_michi.hpp"
#include "support/test_data.hpp"

namespace {

constexpr const char* kPrev = "sp3/esa_2016_043-044/esa18835.sp3";
constexpr const char* kDay = "sp3/esa_2016_043-044/esa18836.sp3";
constexpr const char* kSinex = "sinex/igs20P2131_wocov.snx";

using michi::test::readJson;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

std::string data(const char* rel) { return michi::test::dataFile(rel).string(); }

// A copy of a RINEX file (about 2900 lines) with line `bad` garbled and cut after line `cut`.
void corruptCopy(const std::filesystem::path& from, const std::filesystem::path& to, int bad,
                 int cut) {
  std::ifstream in(from);
  std::ofstream out(to);
  std::string line;
  int n = 0;
  while (std::getline(in, line) && n < cut) {
    if (++n == bad) line = "G05  this is not a number";
    out << line << "\n";
  }
}

// michi simulate of the sites at their SINEX positions, truth = ESA 2016-044, GPS.
michi::test::CliRun simulateSites(const std::string& sites, int interval_s, const std::filesystem::path& out) {
  return michi::test::runMichi("simulate --truth-sp3 " + data(kPrev) + " " + data(kDay) + " --stations " + data(kSinex) +
                               " --sites " + sites + " --day 2016-044 --interval " + std::to_string(interval_s) +
                               " --systems G --out " + out.string());
}

}  // namespace

// 13 stations at their SINEX positions, 24 h at 5 min, truth = ESA 2016-044, a priori = the
// ESA product of the day before. Measured (2026-12-20): GPS median 3D RMS 14.7 cm (R/A/C
// 5.7/16/7.5 cm), formal 3D sigmas of the initial positions 9-15 cm, clocks 0.22 ns: float
// ambiguities on 13 stations leave the along-track weak; the thresholds hold that with margin
// and would catch a wrong model (metres) or wrong formal errors (ratio). The stations (datum
// nnt+nnr, 7 deg mask; 2026-12-21): 0.5-3.3 cm from the truth (5-12 cm with the weak origin of
// the dynamics, datum nnr).
TEST(CliPod, SimulatedNetworkAgainstTruth) {
  MICHI_REQUIRE_DATA(kPrev);
  MICHI_REQUIRE_DATA(kDay);
  MICHI_REQUIRE_DATA(kSinex);
  const auto dir = michi::test::tempDir("cli_pod_sim");
  const auto sim = simulateSites("BADG,BSHM,CORD,HOB2,IRKM,LHAZ,POLV,SAVO,SUTH,TLSE,TOW2,USN7,ZECK", 300, dir / "sim");
  ASSERT_EQ(sim.status, 0) << sim.out;
  // Three more files: a copy of TLSE under another name with its first line broken (unreadable:
  // reported with its file and line, left out); a copy of SUTH under another name (the same
  // MARKER NAME twice: the second is left out, named); POLV with one record garbled and cut in
  // an epoch (the bad records are skipped and counted in its warnings, the station is used).
  const auto obs = dir / "sim" / "obs";
  corruptCopy(obs / "TLSE00XXX_S_20160440000_01D_05M_MO.rnx", obs / "XXXX00XXX_S_20160440000_01D_05M_MO.rnx", 1, 1000000);
  const auto polv = obs / "POLV00XXX_S_20160440000_01D_05M_MO.rnx";
  std::filesystem::rename(polv, dir / "polv.rnx");
  corruptCopy(dir / "polv.rnx", polv, 1500, 2000);
  corruptCopy(obs / "SUTH00XXX_S_20160440000_01D_05M_MO.rnx", obs / "YYYY00XXX_S_20160440000_01D_05M_MO.rnx", 0, 1000000);
  const auto pod = michi::test::runMichi(
      "pod --day 2016-044 --obs " + obs.string() + " --apriori " + data(kPrev) + " --stations " +
      data(kSinex) + " --systems G --reference-sp3 " + data(kDay) + " --reference-clk " +
      (dir / "sim" / "truth" / "satellite_clocks.clk").string() + " --out " + (dir / "pod").string());
  ASSERT_EQ(pod.status, 0) << pod.out;
  const nlohmann::json j = readJson(dir / "pod" / "pod.json");
  // The corrupt file: left out, named with its line; the 13 others used.
  int used = 0;
  for (const auto& s : j["stations"]) {
    if (s["station"] == "XXXX") {
      EXPECT_FALSE(s["used"].get<bool>());
      EXPECT_NE(s["reason"].get<std::string>().find("XXXX00XXX_S_20160440000_01D_05M_MO.rnx"), std::string::npos) << s["reason"];
      EXPECT_NE(s["reason"].get<std::string>().find("RINEX VERSION / TYPE"), std::string::npos) << s["reason"];
    } else if (s["station"] == "YYYY") {
      EXPECT_FALSE(s["used"].get<bool>());
      EXPECT_NE(s["reason"].get<std::string>().find("SUTH"), std::string::npos) << s["reason"];
    } else {
      used += s["used"].get<bool>();
      if (s["station"] == "POLV") {
        bool warned = false;
        for (const auto& w : s["warnings"])
          warned = warned || w.get<std::string>().find("POLV00XXX_S_20160440000_01D_05M_MO.rnx:1500") != std::string::npos;
        EXPECT_TRUE(warned) << s["warnings"];
      }
      // The a priori is the SINEX, i.e. the truth: the estimate's difference is its error.
      const auto& d = s["difference_to_apriori_m"];
      const double e = std::hypot(d["east"].get<double>(), d["north"].get<double>(), d["up"].get<double>());
      EXPECT_LT(e, 0.05) << s["station"];
    }
  }
  EXPECT_EQ(used, 13);
  // The preprocessing saw the elevations (from the a priori fit's orbits): its noise model
  // recovers the simulated MW noise, sqrt((f1^2 + f2^2) (0.3^2 / (f1 + f2)^2 + 0.003^2 /
  // (f1 - f2)^2)) / 0.8619 m = 0.2488 cycles at zenith (tests/sim/simulate_test.cpp).
  std::vector<double> mw;
  for (const auto& s : j["stations"])
    if (s["used"].get<bool>()) mw.push_back(s["preprocessing_noise"]["G"]["mw_zenith_cycles"].get<double>());
  ASSERT_EQ(mw.size(), 13u);
  EXPECT_NEAR(median(mw), 0.2488, 0.02);
  const auto& v = j["validation"];
  const double med = v["orbits"]["per_system"]["GPS"]["median_rms_3d_m"].get<double>();
  EXPECT_LT(med, 0.20);
  EXPECT_GT(med, 0.002);  // not the truth itself
  EXPECT_LT(v["clocks"]["median_rms_ns"].get<double>(), 0.35);
  // Errors consistent with the formal sigmas: the median ratio of actual 3D RMS over the
  // formal 3D sigma of the initial position is of order one.
  std::map<std::string, double> sigma;
  for (const auto& s : j["satellites"])
    if (s["used"].get<bool>()) sigma[s["prn"]] = s["x0_sigma_m"].get<double>();
  std::vector<double> ratio;
  for (const auto& s : v["orbits"]["satellites"])
    if (sigma.count(s["sat"])) ratio.push_back(s["rms_3d_m"].get<double>() / sigma[s["sat"]]);
  EXPECT_GT(median(ratio), 0.3);
  EXPECT_LT(median(ratio), 3.0);
  EXPECT_TRUE(std::filesystem::exists(dir / "pod" / "products" / "MIC0OPSFIN_20160440000_01D_05M_ORB.SP3"));
  EXPECT_TRUE(std::filesystem::exists(dir / "pod" / "products" / "MIC0OPSFIN_20160440000_01D_05M_CLK.CLK"));
  EXPECT_TRUE(std::filesystem::exists(dir / "pod" / "products" / "MIC0OPSFIN_20160440000_01D_01D_SOL.SNX"));
  // The products read back with michi's own readers.
  const auto inspect = michi::test::runMichi("inspect " + (dir / "pod" / "products").string() +
                                             "/MIC0OPSFIN_20160440000_01D_05M_ORB.SP3 " +
                                             (dir / "pod" / "products").string() + "/MIC0OPSFIN_20160440000_01D_05M_CLK.CLK " +
                                             (dir / "pod" / "products").string() + "/MIC0OPSFIN_20160440000_01D_01D_SOL.SNX");
  EXPECT_EQ(inspect.status, 0) << inspect.out;
}

// Integer ambiguity resolution on a small simulated network (issue 11; 10 stations, GPS, 30 s
// observations processed at 5 min): every fix checked against the simulator's integers
// (truth/ambiguities.json). Measured (2026-12-21): wide-lane 93.5 % fixed (MW sigma limit 0.1),
// 0 wrong; the narrow-lane floats of so small a network (orbits 20-25 cm) scatter by 0.24 cycle
// (robust) about integers, above the 0.2 limit: nothing is narrow-lane fixed, no wrong fix.
// Without that gate 9 of 45 narrow-lane fixes were wrong: the test catches that. The
// narrow-lane rates and fixed-vs-float orbits are measured on the 133-station network
// (docs/pod.md).
TEST(CliPod, SimulatedNetworkFixedAmbiguities) {
  MICHI_REQUIRE_DATA(kPrev);
  MICHI_REQUIRE_DATA(kDay);
  MICHI_REQUIRE_DATA(kSinex);
  const auto dir = michi::test::tempDir("cli_pod_ar");
  const auto sim = simulateSites("BADG,BSHM,CORD,HOB2,IRKM,LHAZ,SAVO,TLSE,TOW2,USN7", 30, dir / "sim");
  ASSERT_EQ(sim.status, 0) << sim.out;
  const auto truth = dir / "sim" / "truth";
  ASSERT_TRUE(std::filesystem::exists(truth / "ambiguities.json"));
  const auto pod = michi::test::runMichi(
      "pod --day 2016-044 --obs " + (dir / "sim" / "obs").string() + " --apriori " + data(kPrev) +
      " --stations " + data(kSinex) + " --systems G --ambiguities fixed --ambiguity-truth " +
      (truth / "ambiguities.json").string() + " --out " + (dir / "fixed").string());
  ASSERT_EQ(pod.status, 0) << pod.out;
  const nlohmann::json j = readJson(dir / "fixed" / "pod.json");
  const auto& a = j["ambiguities"];
  ASSERT_EQ(a["mode"], "fixed") << a;
  EXPECT_GT(a["arcs"].get<int>(), 400) << a;
  EXPECT_EQ(a["truth"]["arcs_found"], a["arcs"]) << a;
  EXPECT_GT(a["wide_lane_fixed_fraction"].get<double>(), 0.9) << a;
  EXPECT_EQ(a["truth"]["wide_lane_wrong"].get<int>(), 0) << a;
  EXPECT_LE(a["truth"]["narrow_lane_wrong_fraction"].get<double>(), 0.005) << a;
  EXPECT_EQ(a["satellite_wide_lane_bias_cycles"].size(), 31u) << a;
  // A rerun restores the saved solution (pod.step_cache) with its ambiguity report.
  const auto again = michi::test::runMichi(
      "pod --day 2016-044 --obs " + (dir / "sim" / "obs").string() + " --apriori " + data(kPrev) +
      " --stations " + data(kSinex) + " --systems G --ambiguities fixed --ambiguity-truth " +
      (truth / "ambiguities.json").string() + " --out " + (dir / "fixed").string());
  ASSERT_EQ(again.status, 0) << again.out;
  const nlohmann::json k = readJson(dir / "fixed" / "pod.json");
  bool cached = false;
  for (const auto& st : k["steps"]) cached = cached || (st["name"] == "iterations" && st["cached"].get<bool>());
  EXPECT_TRUE(cached) << k["steps"];
  EXPECT_EQ(k["ambiguities"], a);
}

TEST(CliPod, HelpAndBadInput) {
  const auto help = michi::test::runMichi("pod --help");
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.out.find("--apriori"), std::string::npos);
  const auto bad = michi::test::runMichi("pod --day 2016-044 --obs /nonexistent/folder --apriori x.sp3");
  EXPECT_EQ(bad.status, 1) << bad.out;
  EXPECT_NE(bad.out.find("/nonexistent/folder"), std::string::npos) << bad.out;
  const auto day = michi::test::runMichi("pod --day 2016-44x --obs /tmp --apriori x.sp3");
  EXPECT_NE(day.status, 0) << day.out;
  const auto cfg = std::filesystem::temp_directory_path() / "michi-pod-bad-screening.yaml";
  std::ofstream(cfg) << "pod:\n  screening_last_fraction: 2\n";
  const auto frac = michi::test::runMichi("pod --day 2016-044 --obs /tmp --apriori x.sp3 --config " + cfg.string());
  std::filesystem::remove(cfg);
  EXPECT_EQ(frac.status, 1) << frac.out;
  EXPECT_NE(frac.out.find("pod.screening_last_fraction 2"), std::string::npos) << frac.out;
}

namespace {

// michi pod of the real 2016-02-13 network (every file of obs/2016_044_fullday and
// obs/2016_044_orekit, GPS, a priori ESA 2016-02-12, reference ESA 2016-02-13) into out.
std::string realDayPod(const std::filesystem::path& out, const std::string& extra) {
  return "pod --day 2016-044 --obs " + data("obs/2016_044_fullday") + " " + data("obs/2016_044_orekit") + " --apriori " +
         data(kPrev) + extra + " --systems G --reference-sp3 " + data(kDay) + " --out " + out.string();
}

}  // namespace

// The real 2016-02-13 network: 11 full-day stations + 9 of the 5 h windows (the 6 windows of
// stations that have a full day are left out, named), GPS, 24 h at 5 min, a priori = the ESA
// product of 2016-02-12 fitted and propagated. Against ESA's final orbits of the day after a
// 7-parameter Helmert: measured (2026-12-22) GPS median 3D RMS 19.55 cm (R/A/C 6.81/20.98/10.20 cm)
// (the defaults: 7 deg mask, datum nnt+nnr, ECOM2 periodic terms constrained to 0.3 nm/s^2;
// 22.9 cm at 10 deg); clocks 0.43 ns; phase RMS per station 0.6-1.1 cm. The thresholds hold those with margin (issue 10's < 10 cm is met on the
// long arc: the next test); phase RMS per station < 1.5 cm is the criterion.
TEST(CliPod, RealNetwork2016044AgainstEsa) {
  MICHI_REQUIRE_DATA(kPrev);
  MICHI_REQUIRE_DATA(kDay);
  MICHI_REQUIRE_DATA("obs/2016_044_fullday/badg0440.16d.Z");
  MICHI_REQUIRE_DATA("obs/2016_044_orekit/azbh0440.16d.Z");
  const auto dir = michi::test::tempDir("cli_pod_real");
  const auto pod = michi::test::runMichi(realDayPod(dir / "pod", ""));
  ASSERT_EQ(pod.status, 0) << pod.out;
  const nlohmann::json j = readJson(dir / "pod" / "pod.json");
  int used = 0;
  for (const auto& s : j["stations"]) {
    ASSERT_TRUE(s["used"].get<bool>()) << s["station"] << ": " << s.value("reason", "");
    ++used;
    EXPECT_LT(s["phase_rms_m"].get<double>(), 0.015) << s["station"];
  }
  EXPECT_EQ(used, 20);
  int duplicates = 0;
  for (const auto& w : j["warnings"])
    duplicates += w.get<std::string>().find("is the larger file of the station") != std::string::npos;
  EXPECT_EQ(duplicates, 6);  // badg brmu bshm polv suth tlse: full day and 5 h window
  const auto& v = j["validation"];
  EXPECT_LT(v["orbits"]["per_system"]["GPS"]["median_rms_3d_m"].get<double>(), 0.30);
  EXPECT_LT(v["clocks"]["median_rms_ns"].get<double>(), 0.7);
  EXPECT_GT(j["observations"].get<double>(), 50000);
}

// The same day on a long arc (--long-arc 24): the dynamics continue back over 2016-02-12, where
// ESA's product of that day (the a priori, 96 epochs of 31 satellites) observes the orbit with
// 2 cm per coordinate, as CODE's multi-day arcs carry the days before. Measured (2026-12-22):
// GPS median 3D RMS 7.21 cm (R/A/C 2.17 / 8.42 / 3.72 cm) against 19.55 cm without; clocks
// 0.35 ns; the orbits fit the 2016-02-12 positions to 2.07 cm (median). Issue 10 acceptance 0
// asks < 10 cm (goal 5 cm) and phase RMS < 1.5 cm per station.
TEST(CliPod, RealNetwork2016044LongArcAgainstEsa) {
  MICHI_REQUIRE_DATA(kPrev);
  MICHI_REQUIRE_DATA(kDay);
  MICHI_REQUIRE_DATA("obs/2016_044_fullday/badg0440.16d.Z");
  MICHI_REQUIRE_DATA("obs/2016_044_orekit/azbh0440.16d.Z");
  const auto dir = michi::test::tempDir("cli_pod_real_long");
  const auto pod = michi::test::runMichi(realDayPod(dir / "pod", " --long-arc 24"));
  ASSERT_EQ(pod.status, 0) << pod.out;
  EXPECT_NE(pod.out.find("long arc: 24.0 h before the arc, 2976 a priori positions"), std::string::npos) << pod.out;
  const nlohmann::json j = readJson(dir / "pod" / "pod.json");
  for (const auto& s : j["stations"]) {
    EXPECT_TRUE(s["used"].get<bool>()) << s["station"];
    EXPECT_LT(s["phase_rms_m"].get<double>(), 0.015) << s["station"];
  }
  const auto& v = j["validation"];
  EXPECT_LT(v["orbits"]["per_system"]["GPS"]["median_rms_3d_m"].get<double>(), 0.10);
  EXPECT_LT(v["clocks"]["median_rms_ns"].get<double>(), 0.45);
}
