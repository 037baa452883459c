// RINEX 3.04 observation writer (io/rinex_obs_writer): what michi's reader reads from a real file,
// written and read back, is the same data (values to the F14.3 resolution they were read with,
// LLI, SSI, header records); the gzip variant reads back the same; the header layout follows the
// RINEX 3.04 Table A2 columns.
#include "io/rinex_obs_writer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "io/rinex_obs.hpp"
#include "support/test_data.hpp"
#include "support/utc_scales.hpp"

namespace michi::io {

namespace {

constexpr const char* kEsbc = "obs/2020_177/ESBC00DNK_R_20201770000_01D_30S_MO_120epoch.rnx";
constexpr const char* kWtzr = "obs/2020_177/WTZR00DEU_R_20201770000_01D_30S_MO_120epoch.rnx";

void expectSameData(const RinexObsData& a, const RinexObsData& b) {
  EXPECT_EQ(a.header.markerName, b.header.markerName);
  EXPECT_EQ(a.header.markerNumber, b.header.markerNumber);
  EXPECT_EQ(a.header.receiverType, b.header.receiverType);
  EXPECT_EQ(a.header.receiverNumber, b.header.receiverNumber);
  EXPECT_EQ(a.header.receiverVersion, b.header.receiverVersion);
  EXPECT_EQ(a.header.antennaType, b.header.antennaType);
  EXPECT_EQ(a.header.antennaSerial, b.header.antennaSerial);
  EXPECT_EQ(a.header.obsTypes, b.header.obsTypes);
  EXPECT_EQ(a.header.interval_s, b.header.interval_s);
  EXPECT_EQ(a.header.timeScale, b.header.timeScale);
  EXPECT_EQ(a.header.firstObs, b.header.firstObs);
  EXPECT_LT((a.header.approxPosition_m - b.header.approxPosition_m).norm(), 1e-9);
  EXPECT_LT((a.header.antennaDeltaHEN_m - b.header.antennaDeltaHEN_m).norm(), 1e-9);
  ASSERT_EQ(a.epochs.size(), b.epochs.size());
  std::size_t values = 0;
  for (std::size_t e = 0; e < a.epochs.size(); ++e) {
    const ObsEpoch& x = a.epochs[e];
    const ObsEpoch& y = b.epochs[e];
    EXPECT_EQ(x.epoch, y.epoch);
    EXPECT_EQ(x.flag, y.flag);
    ASSERT_EQ(x.sats.size(), y.sats.size());
    for (std::size_t s = 0; s < x.sats.size(); ++s) {
      ASSERT_EQ(x.sats[s].sat, y.sats[s].sat);
      ASSERT_EQ(x.sats[s].values.size(), y.sats[s].values.size());
      for (std::size_t i = 0; i < x.sats[s].values.size(); ++i) {
        const double u = x.sats[s].values[i], v = y.sats[s].values[i];
        if (std::isnan(u)) {
          EXPECT_TRUE(std::isnan(v));
        } else {
          // Same F14.3 text: the same double.
          EXPECT_EQ(u, v) << x.sats[s].sat << " value " << i;
          ++values;
        }
        EXPECT_EQ(x.sats[s].lli[i], y.sats[s].lli[i]);
        EXPECT_EQ(x.sats[s].ssi[i], y.sats[s].ssi[i]);
      }
    }
  }
  EXPECT_GT(values, 1000u);
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// The data records (after END OF HEADER) of a file as rtklib's convbin rewrites it (RINEX 3.04),
// or "" when convbin fails.
std::string convbinRecords(const std::filesystem::path& in, const std::filesystem::path& out) {
  const std::string cmd = "convbin -r rinex -v 3.04 -o '" + out.string() + "' '" + in.string() + "' > /dev/null 2>&1";
  if (std::system(cmd.c_str()) != 0) return "";
  const std::string t = slurp(out);
  const auto p = t.find("END OF HEADER");
  return p == std::string::npos ? "" : t.substr(p);
}

}  // namespace

TEST(RinexObsWriter, RealFilesRoundTrip) {
  for (const char* name : {kEsbc, kWtzr}) {
    SCOPED_TRACE(name);
    MICHI_REQUIRE_DATA(name);
    const auto scales = test::realTimeScales();
    const RinexObsData a = readRinexObs(test::dataFile(name), *scales);
    ASSERT_TRUE(a.problems.empty());
    const auto dir = test::tempDir("rinex_obs_writer");
    RinexObsWriteOptions o;
    o.date = "20201225 000000 UTC";
    writeRinexObs(dir / "a.rnx", a, *scales, o);
    const RinexObsData b = readRinexObs(dir / "a.rnx", *scales);
    EXPECT_TRUE(b.problems.empty());
    expectSameData(a, b);
    // Written again from what was read back: the same bytes (a fixed point).
    EXPECT_EQ(formatRinexObs(b, *scales, o), slurp(dir / "a.rnx"));
    o.gzip = true;
    writeRinexObs(dir / "a.rnx.gz", a, *scales, o);
    const std::string gz = slurp(dir / "a.rnx.gz");
    ASSERT_GE(gz.size(), 10u);
    EXPECT_EQ(static_cast<unsigned char>(gz[0]), 0x1f);
    EXPECT_EQ(static_cast<unsigned char>(gz[1]), 0x8b);
    EXPECT_EQ(gz.substr(4, 4), std::string(4, '\0'));  // MTIME 0: reproducible
    expectSameData(a, readRinexObs(dir / "a.rnx.gz", *scales));
  }
}

// rtklib (Debian convbin 2.4.3, an independent RINEX reader) reads the written file as it reads
// the original: its RINEX 3.04 rewrite of both has the same data records, byte for byte.
TEST(RinexObsWriter, RtklibReadsTheWrittenFileAsTheOriginal) {
  MICHI_REQUIRE_DATA(kWtzr);
  if (std::system("command -v convbin > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "convbin (Debian rtklib) not installed";
  const auto scales = test::realTimeScales();
  const auto dir = test::tempDir("rinex_obs_writer_rtklib");
  RinexObsWriteOptions o;
  o.date = "20201225 000000 UTC";
  writeRinexObs(dir / "w.rnx", readRinexObs(test::dataFile(kWtzr), *scales), *scales, o);
  const std::string original = convbinRecords(test::dataFile(kWtzr), dir / "orig.obs");
  const std::string written = convbinRecords(dir / "w.rnx", dir / "w.obs");
  ASSERT_GT(original.size(), 100000u);
  EXPECT_EQ(original, written);
}

TEST(RinexObsWriter, HeaderColumnsOfTheSpec) {
  MICHI_REQUIRE_DATA(kEsbc);
  const auto scales = test::realTimeScales();
  const RinexObsData a = readRinexObs(test::dataFile(kEsbc), *scales);
  RinexObsWriteOptions o;
  o.date = "20201225 000000 UTC";
  const std::string text = formatRinexObs(a, *scales, o);
  std::istringstream in(text);
  std::string line;
  std::map<std::string, std::string> first;
  bool end = false;
  while (std::getline(in, line) && !end) {
    ASSERT_EQ(line.size(), 80u) << line;
    const std::string label = line.substr(60);
    first.emplace(label.substr(0, label.find_last_not_of(' ') + 1), line);
    end = label.rfind("END OF HEADER", 0) == 0;
  }
  ASSERT_TRUE(end);
  // RINEX VERSION / TYPE: F9.2 (cols 1-9), 'O' at col 21, system at col 41.
  EXPECT_EQ(first["RINEX VERSION / TYPE"].substr(0, 9), "     3.04");
  EXPECT_EQ(first["RINEX VERSION / TYPE"][20], 'O');
  for (const char* label : {"PGM / RUN BY / DATE", "MARKER NAME", "MARKER TYPE", "OBSERVER / AGENCY",
                            "REC # / TYPE / VERS", "ANT # / TYPE", "APPROX POSITION XYZ",
                            "ANTENNA: DELTA H/E/N", "SYS / # / OBS TYPES", "TIME OF FIRST OBS",
                            "SYS / PHASE SHIFT", "INTERVAL"})
    EXPECT_TRUE(first.count(label)) << label;
  // TIME OF FIRST OBS: 5I6,F13.7,5X,A3.
  EXPECT_EQ(first["TIME OF FIRST OBS"].substr(0, 51), "  2020     6    25     0     0    0.0000000     GPS");
  // An epoch record: "> 2020 06 25 00 00  0.0000000  0 nn".
  const auto p = text.find("\n> ");
  ASSERT_NE(p, std::string::npos);
  EXPECT_EQ(text.substr(p + 1, 32), "> 2020 06 25 00 00  0.0000000  0");
}

}  // namespace michi::io
