// michi pod from the broadcast a priori (issue 10: "michi fit to the broadcast orbits of the
// real navigation files of the day") and on a 30 h arc (3+24+3 h), on small simulated networks
// whose truth is real orbits and clocks (CODE 2020-177, WUM 2019-097..099):
//  - the same network and day from the real broadcast navigation files of 2020-177 and from the
//    perturbed SP3 that michi simulate writes: both converge to the same orbits;
//  - a 30 h arc from one simulated file per station spanning three days: the 24 h products of
//    the day and the 30 h arc orbit, both against the truth;
//  - bad a priori: a navigation file of another day, one with no ephemeris.
#include <gtest/gtest.h>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <string>

#include "support/json_file.hpp"
#include "support/run_michi.hpp"
#include "support/test_data.hpp"

namespace {

constexpr const char* kCod = "sp3/2020_176-177/COD0MGXFIN_20201770000_01D_05M_ORB.SP3";
constexpr const char* kNav = "obs/2020_177/ESBC00DNK_R_20201770000_01D_MN.rnx.gz";
constexpr const char* kNav2 = "obs/2020_177/MOJN00DNK_R_20201770000_01D_MN.rnx.gz";
constexpr const char* kJax = "sinex/JAX0MGXFIN_20202440000_01D_000_SOL.SNX";
constexpr const char* kWum = "sp3/wum_2019_097-106/WUM0MGXFIN_2019{:03d}0000_01D_15M_ORB.SP3";
// A global GPS network with the QZSS footprint (CCJ2 DAEJ GUUG KARR ALIC HOB2).
constexpr const char* kSites = "ALIC,BRUX,CCJ2,CHPI,DAEJ,DGAR,GUUG,HOB2,HRAG,JPLM,KARR,KOKB";

using michi::test::readJson;

std::string data(const std::string& rel) { return michi::test::dataFile(rel).string(); }

}  // namespace

// With the force parameters free (pod.parameter_sigmas: []) the solution does not depend on the
// a priori but through the linearisation: both runs must end within the convergence threshold
// (pod.convergence_m = 2 mm) of each other. Measured (2026-12-21): GPS median 3D 0.12 mm, worst
// satellite 0.3 mm; both 16.9 cm (GPS) / 28.9 cm (QZSS) against the truth. (With the default
// constraints the results differ by design: about the a priori fit's values for an SP3, about
// the nominal values for broadcast orbits; docs/pod.md.)
TEST(CliPodApriori, BroadcastAndSp3AprioriConvergeToTheSameOrbits) {
  MICHI_REQUIRE_DATA(kCod);
  MICHI_REQUIRE_DATA(kNav);
  MICHI_REQUIRE_DATA(kNav2);
  MICHI_REQUIRE_DATA(kJax);
  const auto dir = michi::test::tempDir("cli_pod_brdc");
  const auto sim = michi::test::runMichi(fmt::format("simulate --truth-sp3 {} --stations {} --sites {} --day 2020-177"
                                                     " --interval 300 --systems GJ --out {}", data(kCod), data(kJax),
                                                     kSites, (dir / "sim").string()));
  ASSERT_EQ(sim.status, 0) << sim.out;
  std::ofstream(dir / "free.yaml") << "pod:\n  parameter_sigmas: []\n";
  const std::string common = fmt::format("--config {} pod --day 2020-177 --obs {} --stations {} --systems GJ --reference-sp3 {}",
                                         (dir / "free.yaml").string(), (dir / "sim" / "obs").string(), data(kJax), data(kCod));
  const auto fromSp3 = michi::test::runMichi(fmt::format("{} --apriori {} --out {}", common,
                                                         (dir / "sim" / "apriori" / "SIM0MGXAPR_20201770000_01D_05M_ORB.SP3").string(),
                                                         (dir / "sp3").string()));
  ASSERT_EQ(fromSp3.status, 0) << fromSp3.out;
  const auto fromNav = michi::test::runMichi(fmt::format("{} --apriori {} {} --out {}", common, data(kNav), data(kNav2),
                                                         (dir / "nav").string()));
  ASSERT_EQ(fromNav.status, 0) << fromNav.out;
  const auto a = readJson(dir / "sp3" / "pod.json"), b = readJson(dir / "nav" / "pod.json");
  for (const auto* sys : {"GPS", "QZSS"})
    std::printf("%s vs truth: median 3D RMS from SP3 %.3f m, from broadcast %.3f m\n", sys,
                a["validation"]["orbits"]["per_system"][sys]["median_rms_3d_m"].get<double>(),
                b["validation"]["orbits"]["per_system"][sys]["median_rms_3d_m"].get<double>());
  EXPECT_LT(b["validation"]["orbits"]["per_system"]["GPS"]["median_rms_3d_m"].get<double>(), 0.25);
  // The a priori fit of the broadcast orbits is at the metre level (broadcast errors, ~1 m).
  std::vector<double> fit;
  for (const auto& s : b["satellites"])
    if (s["used"].get<bool>() && s["prn"].get<std::string>()[0] == 'G') fit.push_back(s["apriori_fit_rms_m"].get<double>());
  ASSERT_GT(fit.size(), 25u);
  std::sort(fit.begin(), fit.end());
  std::printf("broadcast a priori fit RMS, GPS median %.3f m\n", fit[fit.size() / 2]);
  EXPECT_LT(fit[fit.size() / 2], 3.0);
  EXPECT_GT(fit[fit.size() / 2], 0.05);
  // The two products against each other.
  const auto cmp = michi::test::runMichi(fmt::format("compare --a {} --b {} --json {}", b["products"]["orbits"].get<std::string>(),
                                                     a["products"]["orbits"].get<std::string>(), (dir / "cmp.json").string()));
  ASSERT_EQ(cmp.status, 0) << cmp.out;
  const auto c = readJson(dir / "cmp.json");
  double worst = 0;
  for (const auto& s : c["satellites"]) worst = std::max(worst, s["rms3d_m"].get<double>());
  std::printf("broadcast vs SP3 a priori products: GPS median %.5f m, QZSS median %.5f m, worst %.5f m\n",
              c["per_system"]["GPS"]["median_rms3d_m"].get<double>(), c["per_system"]["QZSS"]["median_rms3d_m"].get<double>(), worst);
  EXPECT_EQ(c["per_system"]["QZSS"]["satellites"].get<int>(), 3);
  EXPECT_LT(worst, 0.002);
}

TEST(CliPodApriori, BadNavigationFilesAreNamed) {
  MICHI_REQUIRE_DATA("nav/BRD400DLR_S_20230710000_01D_MN.rnx.gz");
  MICHI_REQUIRE_DATA("obs/2016_044_orekit/CGIM0440.16N");
  MICHI_REQUIRE_DATA("obs/2016_044_orekit/azbh0440.16d.Z");
  const std::string obs = data("obs/2016_044_orekit/azbh0440.16d.Z");
  const auto other = michi::test::runMichi("pod --day 2016-044 --obs " + obs + " --apriori " +
                                           data("nav/BRD400DLR_S_20230710000_01D_MN.rnx.gz") + " --systems G --out " +
                                           michi::test::tempDir("cli_pod_badnav").string());
  EXPECT_EQ(other.status, 1) << other.out;
  EXPECT_NE(other.out.find("BRD400DLR_S_20230710000_01D_MN.rnx.gz"), std::string::npos) << other.out;
  EXPECT_NE(other.out.find("another day"), std::string::npos) << other.out;
  const auto none = michi::test::runMichi("pod --day 2016-044 --obs " + obs + " --apriori " +
                                          data("obs/2016_044_orekit/CGIM0440.16N") + " --systems G --out " +
                                          michi::test::tempDir("cli_pod_badnav2").string());
  EXPECT_EQ(none.status, 1) << none.out;
  EXPECT_NE(none.out.find("CGIM0440.16N"), std::string::npos) << none.out;
  EXPECT_NE(none.out.find("no G LNAV ephemeris"), std::string::npos) << none.out;
}

// A 30 h arc (3+24+3 h) from one simulated file per station spanning 2019-097..099 (WUM MGEX
// finals as truth, 8 stations, GPS, 10 min): the day's products stay 24 h, the whole arc goes to
// products/arc/; the next day's arc (which the files cover only to 2019-100 00:00: shortened to
// 27 h, said) reports its 6 h overlap with the first arc.
TEST(CliPodApriori, ThirtyHourArcsAndTheirOverlap) {
  std::string truth;
  for (int doy : {97, 98, 99}) {
    const std::string f = fmt::format(fmt::runtime(kWum), doy);
    MICHI_REQUIRE_DATA(f.c_str());
    truth += fmt::format(" {}", data(f));
  }
  MICHI_REQUIRE_DATA(kJax);
  const auto dir = michi::test::tempDir("cli_pod_arc30");
  const auto sim = michi::test::runMichi(fmt::format("simulate --truth-sp3{} --stations {} --sites "
                                                     "ALIC,BRUX,CHPI,DGAR,GUUG,HRAG,JPLM,KOKB --day 2019-097 --span 72h"
                                                     " --interval 300 --systems G --out {}", truth, data(kJax), (dir / "sim").string()));
  ASSERT_EQ(sim.status, 0) << sim.out;
  // The a priori: the perturbed truth of the day before and of the day (fitted over 48 h).
  auto apriori = [&](int doy) {
    return fmt::format("{} {}", (dir / "sim" / "apriori" / fmt::format("SIM0MGXAPR_2019{:03d}0000_01D_15M_ORB.SP3", doy - 1)).string(),
                       (dir / "sim" / "apriori" / fmt::format("SIM0MGXAPR_2019{:03d}0000_01D_15M_ORB.SP3", doy)).string());
  };
  auto pod = [&](int doy, const std::string& extra) {
    return michi::test::runMichi(fmt::format("pod --day 2019-{:03d} --arc 30 --interval 600 --obs {} --apriori {} --stations {} --systems G"
                                             " --reference-sp3 {} --out {}{}", doy, (dir / "sim" / "obs").string(), apriori(doy),
                                             data(kJax), data(fmt::format(fmt::runtime(kWum), doy)), (dir / fmt::format("pod{}", doy)).string(), extra));
  };
  const auto first = pod(98, "");
  ASSERT_EQ(first.status, 0) << first.out;
  const auto j = readJson(dir / "pod98" / "pod.json");
  EXPECT_DOUBLE_EQ(j["arc_h"].get<double>(), 30.0);
  EXPECT_EQ(j["start"], "2019-04-07T21:00:00");
  const double err = j["validation"]["orbits"]["per_system"]["GPS"]["median_rms_3d_m"].get<double>();
  EXPECT_LT(err, 0.35);
  EXPECT_GT(err, 0.002);
  // The day's SP3: 144 epochs from 00:00; the arc's: 180 from 21:00 of the day before.
  const auto day = michi::test::runMichi("inspect " + j["products"]["orbits"].get<std::string>() + " " +
                                         j["products"]["arc_orbits"].get<std::string>());
  ASSERT_EQ(day.status, 0) << day.out;
  EXPECT_NE(j["products"]["arc_orbits"].get<std::string>().find("arc/MIC0OPSFIN_20190972100_30H_10M_ORB.SP3"), std::string::npos);
  EXPECT_NE(day.out.find("2019-04-08T00:00:00"), std::string::npos) << day.out;
  EXPECT_NE(day.out.find("2019-04-07T21:00:00"), std::string::npos) << day.out;
  const auto second = pod(99, " --previous " + (dir / "pod98").string());
  ASSERT_EQ(second.status, 0) << second.out;
  EXPECT_NE(second.out.find("orbit overlap with the previous arc"), std::string::npos) << second.out;
  const auto k = readJson(dir / "pod99" / "pod.json");
  EXPECT_DOUBLE_EQ(k["arc_h"].get<double>(), 27.0);
  bool said = false;
  for (const auto& w : k["warnings"]) said = said || w.get<std::string>().find("no observations of the next day") != std::string::npos;
  EXPECT_TRUE(said);
  const auto& o = k["overlap"];
  ASSERT_TRUE(o.contains("window")) << o.dump();
  EXPECT_EQ(o["window"]["start"], "2019-04-08T21:00:00");
  EXPECT_EQ(o["window"]["epochs"].get<int>(), 36);  // 21:00 .. 02:50
  const double ov = o["per_system"]["GPS"]["median_rms_3d_m"].get<double>();
  std::printf("30 h arcs: day 098 vs truth %.3f m, overlap 098/099 median 3D %.3f m\n", err, ov);
  // Two arcs each off the truth by ~err differ by about sqrt(2) err at most (more at arc ends).
  EXPECT_LT(ov, 3.0 * err);
  EXPECT_GT(ov, 0.002);
}

// --apriori-fallback (a campaign's day: the previous arc first): a satellite that the a priori
// SP3 lacks (G05 cut out of the perturbed SP3, as a satellite left out of the previous day's
// arc) comes from the fallback, the real broadcast navigation files of the day, and is estimated
// with the others; no satellite is taken from both. Its orbit against the truth: that of the
// other satellites (the same network and dynamics), not the metres of a missing or mixed a priori.
TEST(CliPodApriori, FallbackGivesTheSatellitesTheAprioriLacks) {
  MICHI_REQUIRE_DATA(kCod);
  MICHI_REQUIRE_DATA(kNav);
  MICHI_REQUIRE_DATA(kJax);
  const auto dir = michi::test::tempDir("cli_pod_fallback");
  const auto sim = michi::test::runMichi(fmt::format("simulate --truth-sp3 {} --stations {} --sites {} --day 2020-177"
                                                     " --interval 900 --systems G --out {}", data(kCod), data(kJax),
                                                     kSites, (dir / "sim").string()));
  ASSERT_EQ(sim.status, 0) << sim.out;
  std::ifstream in(dir / "sim" / "apriori" / "SIM0MGXAPR_20201770000_01D_05M_ORB.SP3");
  std::ofstream cut(dir / "cut.sp3");
  int dropped = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("PG05", 0) == 0) {
      ++dropped;
      continue;
    }
    cut << line << '\n';
  }
  cut.close();
  ASSERT_GT(dropped, 200);
  const auto pod = michi::test::runMichi(fmt::format(
      "pod --day 2020-177 --obs {} --stations {} --systems G --interval 900 --apriori {} --apriori-fallback {}"
      " --reference-sp3 {} --out {}", (dir / "sim" / "obs").string(), data(kJax), (dir / "cut.sp3").string(),
      data(kNav), data(kCod), (dir / "pod").string()));
  ASSERT_EQ(pod.status, 0) << pod.out;
  const nlohmann::json j = readJson(dir / "pod" / "pod.json");
  bool warned = false;
  for (const auto& w : j["warnings"]) warned = warned || w.get<std::string>() == "a priori of G05 from the fallback (" + data(kNav) + ")";
  EXPECT_TRUE(warned) << j["warnings"];
  std::vector<double> rms;
  double g05 = -1.0;
  for (const auto& s : j["validation"]["orbits"]["satellites"]) {
    rms.push_back(s["rms_3d_m"].get<double>());
    if (s["sat"] == "G05") g05 = s["rms_3d_m"].get<double>();
  }
  ASSERT_GT(g05, 0.0) << "G05 not estimated";
  std::sort(rms.begin(), rms.end());
  EXPECT_LT(g05, 3.0 * rms[rms.size() / 2]) << "median " << rms[rms.size() / 2];
}

// A long arc observes the orbit with the a priori's positions at 2 cm: broadcast orbits
// (metres off) are refused with a clear message, before any preprocessing.
TEST(CliPodApriori, LongArcRefusesNavigationFiles) {
  MICHI_REQUIRE_DATA(kNav);
  const auto dir = michi::test::tempDir("cli_pod_long_nav");
  const auto run = michi::test::runMichi(fmt::format("pod --day 2020-177 --obs {} --apriori {} --long-arc 24 --systems G --out {}",
                                                     data("obs/2020_177/ESBC00DNK_R_20201770000_01D_30S_MO.crx.gz"),
                                                     data(kNav), (dir / "pod").string()));
  EXPECT_EQ(run.status, 1) << run.out;
  EXPECT_NE(run.out.find("needs an SP3 a priori"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("ESBC00DNK_R_20201770000_01D_MN.rnx.gz"), std::string::npos) << run.out;
  EXPECT_FALSE(std::filesystem::exists(dir / "pod" / "products"));
  const auto range = michi::test::runMichi("pod --day 2020-177 --obs /tmp --apriori x.sp3 --long-arc 40");
  EXPECT_NE(range.status, 0);
  EXPECT_NE(range.out.find("--long-arc"), std::string::npos) << range.out;
}
