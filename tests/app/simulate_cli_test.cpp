// `michi simulate` end to end: the JSON keys scripts rely on, the files written with their IGS
// long names, and an unknown site reported with the SINEX file.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

#include "support/run_michi.hpp"
#include "support/test_data.hpp"

namespace {

const char* const kCod = "sp3/2020_176-177/COD0MGXFIN_20201770000_01D_05M_ORB.SP3";
const char* const kSinex = "sinex/JAX0MGXFIN_20202440000_01D_000_SOL.SNX";

std::string args(const std::filesystem::path& out, const std::string& sites) {
  return std::string("-q simulate --truth-sp3 ") + michi::test::dataFile(kCod).string() + " --stations " +
         michi::test::dataFile(kSinex).string() + " --sites " + sites +
         " --day 2020-177 --span 1h --interval 300 --seed 3 --slips-per-station 1 --gzip --out " + out.string();
}

}  // namespace

TEST(CliSimulate, JsonKeysAndFiles) {
  MICHI_REQUIRE_DATA("eop/leap-seconds.list");
  MICHI_REQUIRE_DATA(kCod);
  MICHI_REQUIRE_DATA(kSinex);
  const auto out = michi::test::tempDir("cli_simulate");
  const auto r = michi::test::runMichi(args(out, "DGAR,KOKB") + " --json -");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out.substr(r.out.find('{')));
  for (const char* k : {"stations", "satellites", "satellites_model_clock", "satellites_skipped",
                        "antennas_without_pcv", "warnings", "files", "seconds"})
    EXPECT_TRUE(j.contains(k)) << k;
  ASSERT_EQ(j["stations"].size(), 2u);
  for (const char* k : {"code", "name", "file", "position_ecef_m", "antenna", "antenna_model",
                        "ocean_loading", "epochs", "observations", "slips", "outliers", "clock_jumps", "gaps"})
    EXPECT_TRUE(j["stations"][0].contains(k)) << k;
  EXPECT_EQ(j["stations"][0]["epochs"], 12);
  EXPECT_TRUE(std::filesystem::exists(out / "obs/DGAR00XXX_S_20201770000_01H_05M_MO.rnx.gz"));
  for (const char* f : {"truth/stations.json", "truth/events.json", "truth/satellite_clocks.clk",
                        "truth/receiver_clocks.clk", "truth/troposphere/KOKB00XXX.txt",
                        "apriori/SIM0MGXAPR_20201770000_01D_05M_ORB.SP3"})
    EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
}

TEST(CliSimulate, UnknownSiteNamesTheSinex) {
  MICHI_REQUIRE_DATA("eop/leap-seconds.list");
  MICHI_REQUIRE_DATA(kCod);
  MICHI_REQUIRE_DATA(kSinex);
  const auto r = michi::test::runMichi(args(michi::test::tempDir("cli_simulate_bad"), "ZZZZ"));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("JAX0MGXFIN_20202440000_01D_000_SOL.SNX"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("ZZZZ"), std::string::npos) << r.out;
}
