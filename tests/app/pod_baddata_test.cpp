// michi pod on bad data (issue 10, acceptance 5, at small scale; the 133-station day with 30 s
// data is scripts/acceptance-pod-baddata.sh): a simulated network (truth = ESA 2016-044, 10 IGS
// stations, 24 h at 5 min, GPS) once clean and once with the same seed plus injected events (1 %
// code outliers and 2 receiver clock jumps of 1 ms per station: the simulator draws them from a
// stream of their own, so the bad files are the clean ones plus the events), one corrupt RINEX
// file and one station missing from the SINEX. Checked: the corrupt file and the station without
// SINEX coordinates are reported (the first left out with its file, the second used loose around
// its single point position with the a priori orbits and clocks, pod.stations_not_in_sinex), the
// preprocessing repairs every clock jump and rejects most
// outliers, and the orbits of the bad day stay near those of the clean day: measured
// (2026-12-21) 7.1 cm median 3D RMS apart (outliers alone 5.0 cm, jumps alone 3 mm: the outliers
// removed, and 10 stations with float ambiguities leave the orbits weak: 27 cm from the truth).
// Cycle slips are not injected here: at 5 min sampling, 20 slips per station changed these
// orbits by 32 cm (sigma0 of the first iteration 5.6 against 3.0, ~250 phase observations
// rejected by the screening); the preprocessing of 30 s data (the acceptance script) is the
// real case. Open: issue 10.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "support/json_file.hpp"
#include "support/run_michi.hpp"
#include "support/test_data.hpp"

namespace {

constexpr const char* kPrev = "sp3/esa_2016_043-044/esa18835.sp3";
constexpr const char* kDay = "sp3/esa_2016_043-044/esa18836.sp3";
constexpr const char* kSinex = "sinex/igs20P2131_wocov.snx";
constexpr const char* kSites = "BADG,BSHM,CORD,HOB2,IRKM,LHAZ,SAVO,SUTH,TOW2,ZECK";
constexpr const char* kNoSinex = "SAVO";

using michi::test::readJson;

std::string data(const char* rel) { return michi::test::dataFile(rel).string(); }

// A copy of the SINEX in which `code` is renamed on every data line: the station has no a priori.
void sinexWithout(const std::filesystem::path& from, const std::filesystem::path& to, const std::string& code) {
  std::ifstream in(from);
  std::ofstream out(to);
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] == ' ')
      if (const auto p = line.find(" " + code + " "); p != std::string::npos) line.replace(p + 1, 4, "XQXQ");
    out << line << "\n";
  }
}

std::map<std::string, long> countsOf(const nlohmann::json& pod, const char* key) {
  std::map<std::string, long> t;
  for (const auto& s : pod["stations"])
    if (s["used"].get<bool>() && s.contains(key))
      for (const auto& [k, v] : s[key].items()) t[k] += v.get<long>();
  return t;
}

}  // namespace

TEST(CliPod, BadDataGivesTheOrbitsOfTheCleanDay) {
  MICHI_REQUIRE_DATA(kPrev);
  MICHI_REQUIRE_DATA(kDay);
  MICHI_REQUIRE_DATA(kSinex);
  const auto dir = michi::test::tempDir("cli_pod_baddata");
  const std::string sim = "simulate --truth-sp3 " + data(kPrev) + " " + data(kDay) + " --stations " + data(kSinex) +
                          " --sites " + kSites + " --day 2016-044 --interval 300 --systems G --seed 5";
  const auto clean = michi::test::runMichi(sim + " --out " + (dir / "clean").string());
  ASSERT_EQ(clean.status, 0) << clean.out;
  const auto bad = michi::test::runMichi(sim + " --outlier-rate 0.01 --clock-jumps 2 --out " +
                                         (dir / "bad").string());
  ASSERT_EQ(bad.status, 0) << bad.out;
  // The corrupt file: a copy of ZECK under another name with its first line broken.
  {
    std::ifstream in(dir / "bad" / "obs" / "ZECK00XXX_S_20160440000_01D_05M_MO.rnx");
    std::ofstream out(dir / "bad" / "obs" / "XXXX00XXX_S_20160440000_01D_05M_MO.rnx");
    std::string line;
    std::getline(in, line);
    out << "G05  this is not a RINEX header\n" << in.rdbuf();
  }
  sinexWithout(data(kSinex), dir / "without.snx", kNoSinex);
  const std::string pod = "pod --day 2016-044 --apriori " + data(kPrev) + " --systems G --reference-sp3 " + data(kDay);
  const auto pc = michi::test::runMichi(pod + " --obs " + (dir / "clean" / "obs").string() + " --stations " +
                                        data(kSinex) + " --out " + (dir / "pod-clean").string());
  ASSERT_EQ(pc.status, 0) << pc.out;
  const auto pb = michi::test::runMichi(pod + " --obs " + (dir / "bad" / "obs").string() + " --stations " +
                                        (dir / "without.snx").string() + " --out " + (dir / "pod-bad").string());
  ASSERT_EQ(pb.status, 0) << pb.out;
  const nlohmann::json jc = readJson(dir / "pod-clean" / "pod.json"), jb = readJson(dir / "pod-bad" / "pod.json");
  // Both bad stations reported: the corrupt file left out with its name; the station without
  // SINEX coordinates used loose around its SPP position (the a priori orbits of the day before,
  // their clocks carried on by a line: metres) and named in its warnings.
  int used = 0;
  bool corruptSeen = false, noSinexSeen = false;
  for (const auto& s : jb["stations"]) {
    if (s["station"] == "XXXX") {
      corruptSeen = true;
      EXPECT_FALSE(s["used"].get<bool>());
      EXPECT_NE(s["reason"].get<std::string>().find("XXXX00XXX_S_20160440000_01D_05M_MO.rnx"), std::string::npos) << s["reason"];
      continue;
    }
    ASSERT_TRUE(s["used"].get<bool>()) << s["station"];
    ++used;
    if (s["station"] == kNoSinex) {
      noSinexSeen = true;
      EXPECT_EQ(s["apriori_source"], "spp");
      EXPECT_FALSE(s["fiducial"].get<bool>());
      const auto& d = s["difference_to_apriori_m"];
      EXPECT_LT(std::hypot(d["east"].get<double>(), d["north"].get<double>(), d["up"].get<double>()), 5.0) << d;
      bool warned = false;
      for (const auto& w : s["warnings"]) warned = warned || w.get<std::string>().find("not in") != std::string::npos;
      EXPECT_TRUE(warned) << s["warnings"];
    } else {
      EXPECT_EQ(s["apriori_source"], "sinex") << s["station"];
    }
  }
  EXPECT_TRUE(corruptSeen);
  EXPECT_TRUE(noSinexSeen);
  EXPECT_EQ(used, 10);
  // The events against what the preprocessing found (bad - clean counts, the corrupt copy
  // excluded): every clock jump repaired, most outliers rejected (MW).
  std::map<std::string, long> injected;
  for (const auto& e : readJson(dir / "bad" / "truth" / "events.json")) ++injected[e["type"].get<std::string>()];
  ASSERT_EQ(injected["clock_jump"], 20);
  ASSERT_EQ(injected["slip"], 0);
  ASSERT_GT(injected["outlier"], 50);
  const auto prc = countsOf(jc, "preprocessing"), prb = countsOf(jb, "preprocessing");
  auto diff = [&](const std::string& k) { return (prb.count(k) ? prb.at(k) : 0) - (prc.count(k) ? prc.at(k) : 0); };
  EXPECT_EQ(diff("clock jump repaired"), 20);
  EXPECT_GE(static_cast<double>(diff("outlier mw") + diff("outlier gf")), 0.85 * static_cast<double>(injected["outlier"]));
  std::printf("injected: %ld clock jumps, %ld outliers; found: clock jumps %ld, outliers mw %ld gf %ld\n",
              injected["clock_jump"], injected["outlier"], diff("clock jump repaired"), diff("outlier mw"),
              diff("outlier gf"));
  // The orbits: bad - clean, per satellite, no Helmert.
  const auto cmp = michi::test::runMichi("compare --a " + (dir / "pod-clean" / "products" / "MIC0OPSFIN_20160440000_01D_05M_ORB.SP3").string() +
                                         " --b " + (dir / "pod-bad" / "products" / "MIC0OPSFIN_20160440000_01D_05M_ORB.SP3").string() +
                                         " --json " + (dir / "compare.json").string());
  ASSERT_EQ(cmp.status, 0) << cmp.out;
  const nlohmann::json c = readJson(dir / "compare.json");
  const double med = c["per_system"]["GPS"]["median_rms3d_m"].get<double>();
  const double truthMed = jc["validation"]["orbits"]["per_system"]["GPS"]["median_rms_3d_m"].get<double>();
  std::printf("orbits bad - clean: median 3D RMS %.2f mm (clean vs truth %.1f mm)\n", 1e3 * med, 1e3 * truthMed);
  EXPECT_LT(med, 0.10);
  EXPECT_GT(truthMed, 3 * med);
}
