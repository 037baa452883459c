// RINEX observation files 2.11 / 3.03-3.05 (+ 4.01 variant), plain, .Z, .gz and Hatanaka:
// every file of obs/ reads with the counts of independent tools; header fields; options;
// events; broken variants written at test time (lenient and strict).
#include "io/rinex_obs.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "core/error.hpp"
#include "io/inspect.hpp"
#include "io/text_source.hpp"
#include "support/gps_time.hpp"
#include "support/test_data.hpp"
#include "support/text_edit.hpp"

namespace michi::io {

namespace {

using test::gpsScales;
using test::join;

constexpr const char* kEsbcCrx = "obs/2020_177/ESBC00DNK_R_20201770000_01D_30S_MO.crx.gz";
constexpr const char* kEsbcTwin = "obs/2020_177/ESBC00DNK_R_20201770000_01D_30S_MO_120epoch.rnx";
constexpr const char* kBadg = "obs/2016_044_orekit/badg0440.16o.Z";

std::vector<std::string> fileLines(const std::string& rel) {
  std::vector<std::string> out;
  LineReader r(test::dataFile(rel));
  while (r.next()) out.emplace_back(r.line());
  return out;
}

std::size_t satRecords(const RinexObsData& d) {
  std::size_t n = 0;
  for (const auto& e : d.epochs) n += e.sats.size();
  return n;
}

std::size_t valueCount(const RinexObsData& d) {
  std::size_t n = 0;
  for (const auto& e : d.epochs)
    for (const auto& s : e.sats)
      for (double v : s.values) n += std::isnan(v) ? 0 : 1;
  return n;
}

InputError strictError(const std::string& text) {
  RinexObsOptions o;
  o.lenient = false;
  return test::inputErrorOf([&] { parseRinexObs(text, "broken.rnx", gpsScales(), o); });
}

std::size_t findLine(const std::vector<std::string>& l, const std::string& start) {
  for (std::size_t i = 0; i < l.size(); ++i)
    if (l[i].starts_with(start)) return i;
  ADD_FAILURE() << "no line starting with " << start;
  return 0;
}

}  // namespace

// Every observation file of obs/. Epochs and satellite records: Debian rtklib 2.4.3b34
//   convbin -r rinex FILE -o out.obs -v 3.04 -od -os ; grep -c '^>' out.obs ;
//   grep -c '^[A-Z][0-9][0-9]' out.obs
// run on the plain files (zcat for .Z; the .d.Z and .crx.gz through michi's decompression,
// whose counts also match a python count of the compact files, see hatanaka_test.cpp).
// Non-blank observations: python on the plain text (RINEX 2: epoch line, (n-1)/12
// continuation lines, ceil(ntypes/5) lines per satellite, fields 16*j..16*j+14 non-blank;
// RINEX 3: awk over the satellite lines, fields at 4+16k), and for the twins also awk (see
// hatanaka_test.cpp). Events (all flag 4, "RINEX FILE SPLICE" comments, blank epoch):
//   grep -c -E '^ {28}[2-5][ 0-9]{2}[0-9] *$' on the body of the plain (or decompressed) file.
// obs/2016_044_fullday (Hatanaka 1.0 + compress): `gzip -dc`, then tests/io/tools/crx1_decode.py
// (a Python CRX 1.0 decoder sharing no code with michi; its output equals the plain Orekit
// badg/brmu files on their common epochs), then convbin as above for epochs and satellite
// records, and awk -f tests/io/tools/rinex2_counts.awk for epochs, records, non-blank values
// and events (its epochs and records equal convbin's; on the plain orekit badg it gives the
// row below: 599 12091 84251 4); events also by the grep above.
struct FileCount {
  const char* file;
  double version;
  std::size_t epochs, satRecords, values, events;
};
const FileCount kFiles[] = {
    {"2016_044_fullday/badg0440.16d.Z", 2.11, 2880, 55513, 386093, 23},
    {"2016_044_fullday/brmu0440.16d.Z", 2.11, 2880, 52933, 316917, 0},
    {"2016_044_fullday/bshm0440.16d.Z", 2.11, 2880, 53386, 395136, 0},
    {"2016_044_fullday/cord0440.16d.Z", 2.11, 2880, 53872, 391660, 0},
    {"2016_044_fullday/hob20440.16d.Z", 2.11, 2880, 47166, 282252, 0},
    {"2016_044_fullday/lhaz0440.16d.Z", 2.11, 2795, 42544, 381573, 23},
    {"2016_044_fullday/polv0440.16d.Z", 2.11, 2879, 56157, 437467, 23},
    {"2016_044_fullday/savo0440.16d.Z", 2.11, 5760, 112864, 446345, 0},
    {"2016_044_fullday/suth0440.16d.Z", 2.11, 2880, 28001, 195746, 0},
    {"2016_044_fullday/tlse0440.16d.Z", 2.11, 2880, 72399, 679542, 95},
    {"2016_044_fullday/tow20440.16d.Z", 2.11, 2880, 57925, 357238, 0},
    {"2016_044_orekit/azbh0440.16d.Z", 2.11, 376, 3819, 22914, 4},
    {"2016_044_orekit/badg0440.16o.Z", 2.11, 599, 12091, 84251, 4},
    {"2016_044_orekit/brig0440.16d.Z", 2.11, 418, 4469, 26743, 3},
    {"2016_044_orekit/brmu0440.16o.Z", 2.11, 600, 11082, 66288, 0},
    {"2016_044_orekit/bshm0440.16d.Z", 2.11, 661, 11232, 85874, 0},
    {"2016_044_orekit/hnpt0440.16o.Z", 2.11, 600, 10600, 63390, 0},
    {"2016_044_orekit/irkm0440.16o.Z", 2.11, 599, 4776, 33189, 0},
    {"2016_044_orekit/polv0440.16d.Z", 2.11, 660, 12309, 97858, 6},
    {"2016_044_orekit/sbch0440.16d.Z", 2.11, 501, 4944, 32706, 0},
    {"2016_044_orekit/seat0440.16d.Z", 2.11, 298, 3012, 17751, 0},
    {"2016_044_orekit/shld0440.16d.Z", 2.11, 344, 3554, 21111, 0},
    {"2016_044_orekit/suth0440.16d.Z", 2.11, 661, 6262, 43789, 0},
    {"2016_044_orekit/tlse0440.16d.Z", 2.11, 661, 15807, 144991, 22},
    {"2016_044_orekit/usn70440.16o.Z", 2.11, 600, 5922, 41454, 0},
    {"2016_044_orekit/zeck0440.16d.Z", 2.11, 661, 12827, 89598, 6},
    {"2020_177/ESBC00DNK_R_20201770000_01D_30S_MO.crx.gz", 3.05, 2880, 130799, 1657584, 0},
    {"2020_177/ESBC00DNK_R_20201770000_01D_30S_MO_120epoch.rnx", 3.05, 120, 5278, 68360, 0},
    {"2020_177/WTZR00DEU_R_20201770000_01D_30S_MO_120epoch.rnx", 3.03, 120, 4673, 52784, 0},
    {"2021_210/ccj22100.21o", 3.04, 120, 3142, 39112, 0},
};

TEST(RinexObs, EveryFileReadsWithIndependentCounts) {
  std::size_t files = 0;
  for (const auto& f : kFiles) {
    const std::string rel = std::string("obs/") + f.file;
    SCOPED_TRACE(rel);
    if (!std::filesystem::exists(test::dataFile(rel))) continue;
    ++files;
    const auto d = readRinexObs(test::dataFile(rel), gpsScales());
    EXPECT_DOUBLE_EQ(d.header.version, f.version);
    EXPECT_EQ(d.epochs.size(), f.epochs);
    EXPECT_EQ(satRecords(d), f.satRecords);
    EXPECT_EQ(valueCount(d), f.values);
    EXPECT_TRUE(d.problems.empty());
    EXPECT_EQ(d.events.size(), f.events);
    for (const auto& ev : d.events) EXPECT_EQ(ev.flag, 4);
    for (std::size_t i = 1; i < d.epochs.size(); ++i) ASSERT_LT(d.epochs[i - 1].epoch, d.epochs[i].epoch);
  }
  if (files == 0) GTEST_SKIP() << "no observation file under " << test::dataFile("obs").string();
  // Everything in obs/ that looks like an observation file is in the table.
  std::size_t onDisk = 0;
  for (const auto& p : std::filesystem::recursive_directory_iterator(test::dataFile("obs"))) {
    const auto n = p.path().filename().string();
    if (n.find(".16o") != std::string::npos || n.find(".16d") != std::string::npos ||
        n.find("_MO") != std::string::npos || n.ends_with(".21o"))
      ++onDisk;
  }
  EXPECT_EQ(onDisk, std::size(kFiles));
}

TEST(RinexObs, Rinex3HeaderAndFirstValues) {
  MICHI_REQUIRE_DATA(kEsbcTwin);
  const auto d = readRinexObs(test::dataFile(kEsbcTwin), gpsScales());
  const auto& h = d.header;
  EXPECT_EQ(h.system, 'M');
  EXPECT_EQ(h.markerName, "ESBC00DNK");
  EXPECT_EQ(h.markerNumber, "10118M001");
  EXPECT_EQ(h.receiverType, "SEPT POLARX5");
  EXPECT_EQ(h.receiverVersion, "5.2.0");
  EXPECT_EQ(h.antennaType, "ASH701945E_M    SCIS");
  EXPECT_EQ(h.antennaSerial, "CR5200327016");
  EXPECT_DOUBLE_EQ(h.approxPosition_m.x(), 3582105.2910);
  EXPECT_DOUBLE_EQ(h.approxPosition_m.z(), 5232754.8054);
  EXPECT_DOUBLE_EQ(h.antennaDeltaHEN_m.x(), 0.2160);
  EXPECT_DOUBLE_EQ(h.interval_s, 30.0);
  EXPECT_EQ(h.timeSystem, "GPS");
  EXPECT_EQ(h.timeScale, time::TimeScale::GPST);
  EXPECT_EQ(gpsScales().iso(h.firstObs, time::TimeScale::GPST, 0), "2020-06-25T00:00:00");
  const std::vector<std::string> g{"C1C", "C1W", "C2L", "C2W", "C5Q", "D1C", "D2L", "D2W", "D5Q",
                                   "L1C", "L2L", "L2W", "L5Q", "S1C", "S1W", "S2L", "S2W", "S5Q"};
  EXPECT_EQ(h.obsTypes.at('G'), g);
  EXPECT_EQ(h.obsTypes.at('J').size(), 12u);
  EXPECT_EQ(h.obsTypes.at('E').size(), 20u);
  EXPECT_EQ(h.obsIndex('G', "L2W"), 11);
  EXPECT_EQ(h.obsIndex('J', "L2W"), -1);
  EXPECT_EQ(h.glonassSlots.size(), 23u);
  EXPECT_EQ(h.glonassSlots.at("R02"), -4);
  EXPECT_EQ(h.glonassSlots.at("R24"), 2);
  EXPECT_TRUE(d.skippedCounts.empty());
  // First epoch (line 56): 43 satellites; C05 "40715949.461 5" then blank C6I.
  const auto& e = d.epochs.front();
  EXPECT_EQ(e.line, 56u);
  EXPECT_EQ(e.flag, 0);
  EXPECT_FALSE(e.hasClockOffset);
  ASSERT_EQ(e.sats.size(), 43u);
  EXPECT_EQ(e.sats[0].sat, "C05");
  EXPECT_EQ(e.sats[0].values[0], 40715949.461);
  EXPECT_EQ(e.sats[0].ssi[0], 5);
  EXPECT_TRUE(std::isnan(e.sats[0].values[1]));
  EXPECT_EQ(e.sats[0].values[3], -2.196);
  EXPECT_EQ(e.sats[0].values[6], 212018673.071);
  EXPECT_EQ(e.sats[0].lli[6], 0);
  EXPECT_EQ(e.sats[0].ssi[6], 5);
}

TEST(RinexObs, Rinex2HeaderSatelliteListsAndValues) {
  MICHI_REQUIRE_DATA(kBadg);
  const auto d = readRinexObs(test::dataFile(kBadg), gpsScales());
  const auto& h = d.header;
  EXPECT_EQ(h.system, 'M');
  EXPECT_EQ(h.markerName, "BADG");
  EXPECT_EQ(h.receiverType, "JAVAD TRE_G3TH DELTA");
  EXPECT_EQ(h.antennaType, "JAVRINGANT_DM   JVDM");
  EXPECT_EQ(h.leapSeconds, 17);
  EXPECT_DOUBLE_EQ(h.antennaDeltaHEN_m.x(), 0.0280);
  const std::vector<std::string> t{"C1", "P1", "P2", "L1", "L2", "S1", "S2"};
  EXPECT_EQ(h.obsTypes.at('G'), t);
  EXPECT_EQ(h.obsTypes.at('R'), t);  // RINEX 2: one list for every system
  // Line 19: 21 satellites on the epoch line and one continuation line.
  const auto& e = d.epochs.front();
  EXPECT_EQ(e.line, 19u);
  EXPECT_EQ(gpsScales().iso(e.epoch, time::TimeScale::GPST, 0), "2016-02-13T00:00:30");
  ASSERT_EQ(e.sats.size(), 21u);
  EXPECT_EQ(e.sats[0].sat, "G02");
  EXPECT_EQ(e.sats[2].sat, "R20");
  EXPECT_EQ(e.sats[20].sat, "R04");
  EXPECT_EQ(e.sats[0].values[0], 22826564.113);
  EXPECT_EQ(e.sats[0].ssi[0], 6);
  EXPECT_EQ(e.sats[0].values[3], 119954427.535);
  EXPECT_EQ(e.sats[0].values[6], 31.750);
  EXPECT_EQ(d.epochs[1].line, 63u);  // 2 + 21 * 2 lines later
}

TEST(RinexObs, SystemSelectionAndDecimation) {
  MICHI_REQUIRE_DATA(kEsbcTwin);
  RinexObsOptions o;
  o.systems = {'G', 'J'};
  o.decimation_s = 300;
  const auto d = readRinexObs(test::dataFile(kEsbcTwin), gpsScales(), o);
  // 120 epochs of 30 s from 00:00:00: 00:00, 00:05, ..., 00:55 are multiples of 300 s.
  ASSERT_EQ(d.epochs.size(), 12u);
  EXPECT_EQ(d.skippedCounts.at("decimated"), 108);
  for (const auto& e : d.epochs) {
    EXPECT_EQ(std::fmod(e.epoch - d.epochs.front().epoch, 300.0), 0.0);
    for (const auto& s : e.sats) EXPECT_TRUE(s.system() == 'G' || s.system() == 'J') << s.sat;
  }
  // awk over the satellite lines of the epochs at multiples of 300 s in the twin, first
  // letter counted (sed '1,/END OF HEADER/d' FILE | awk '/^>/{keep=((substr($0,17,2)+0)%5==0 &&
  // (substr($0,20,2)+0)==0); next} keep{c[substr($0,1,1)]++} END{for(k in c) print k, c[k]}'):
  // G 130 (C 130, E 103, R 113, S 50); QZSS is not visible in this hour.
  std::size_t g = 0, j = 0;
  for (const auto& e : d.epochs)
    for (const auto& s : e.sats) (s.system() == 'G' ? g : j)++;
  EXPECT_EQ(g, 130u);
  EXPECT_EQ(j, 0u);
}

// QZSS over the full ESBC day: records per satellite, from convbin's output of the day
// (grep '^J0' out.obs | cut -c1-3 | sort | uniq -c): J01 407, J02 541, J03 533.
TEST(RinexObs, QzssRecordsOfTheEsbcDay) {
  MICHI_REQUIRE_DATA(kEsbcCrx);
  RinexObsOptions o;
  o.systems = {'J'};
  const auto d = readRinexObs(test::dataFile(kEsbcCrx), gpsScales(), o);
  std::map<std::string, std::size_t> n;
  for (const auto& e : d.epochs)
    for (const auto& s : e.sats) ++n[s.sat];
  const std::map<std::string, std::size_t> expected{{"J01", 407}, {"J02", 541}, {"J03", 533}};
  EXPECT_EQ(n, expected);
  EXPECT_EQ(d.epochs.size(), 2880u);  // epochs are kept even when no satellite is selected
}

TEST(RinexObs, Rinex4VersionAccepted) {
  MICHI_REQUIRE_DATA(kEsbcTwin);
  auto l = fileLines(kEsbcTwin);
  l[0].replace(5, 4, "4.01");
  const auto d = parseRinexObs(join(l), "v4.rnx", gpsScales());
  EXPECT_DOUBLE_EQ(d.header.version, 4.01);
  EXPECT_EQ(d.epochs.size(), 120u);
  EXPECT_EQ(satRecords(d), 5278u);
}

// Event flags (RINEX 3.05 5.3.2 / Table A3): 1 kept and marked, 2-5 special records skipped
// (flag 4: header records applied), 6 cycle-slip records kept apart.
TEST(RinexObs, EventFlags) {
  MICHI_REQUIRE_DATA(kEsbcTwin);
  auto l = fileLines(kEsbcTwin);
  const std::size_t e2 = findLine(l, "> 2020 06 25 00 00 30");
  const std::size_t e3 = findLine(l, "> 2020 06 25 00 01 00");
  l[e2][31] = '1';  // power failure before epoch 2
  // A cycle-slip record epoch (flag 6) with one satellite line, and an event (flag 3: new site
  // occupation) with two special records (a MARKER NAME and a COMMENT), before epoch 3.
  std::vector<std::string> ins{
      "> 2020 06 25 00 00 30.0000000  6  1",
      "G05         1.000",
      "> 2020 06 25 00 00 45.0000000  3  2",
      "NEWSITE                                                     MARKER NAME",
      "SITE CHANGED                                                COMMENT",
      std::string(">") + std::string(30, ' ') + "4  1",
      "G    2 C1C L1C                                              SYS / # / OBS TYPES"};
  l.insert(l.begin() + static_cast<long>(e3), ins.begin(), ins.end());
  const auto d = parseRinexObs(join(l), "events.rnx", gpsScales());
  EXPECT_TRUE(d.problems.empty());
  ASSERT_EQ(d.epochs.size(), 120u);
  EXPECT_EQ(d.epochs[1].flag, 1);
  ASSERT_EQ(d.cycleSlipRecords.size(), 1u);
  EXPECT_EQ(d.cycleSlipRecords[0].flag, 6);
  EXPECT_EQ(d.cycleSlipRecords[0].sats[0].sat, "G05");
  ASSERT_EQ(d.events.size(), 2u);
  EXPECT_EQ(d.events[0].flag, 3);
  EXPECT_TRUE(d.events[0].hasEpoch);
  EXPECT_EQ(d.events[0].records.size(), 2u);
  EXPECT_EQ(d.events[1].flag, 4);
  EXPECT_FALSE(d.events[1].hasEpoch);  // blank epoch fields are allowed for events
  // The flag-4 header record redefines the GPS types: from epoch 3 on, G lines have 2 values.
  EXPECT_EQ(d.header.obsTypes.at('G'), (std::vector<std::string>{"C1C", "L1C"}));
  for (const auto& s : d.epochs[2].sats) {
    if (s.system() == 'G') {
      EXPECT_EQ(s.values.size(), 2u);
    }
  }
}

// Gaps in the inspector: three epochs removed from the twin.
TEST(RinexObs, InspectorSummary) {
  MICHI_REQUIRE_DATA(kEsbcTwin);
  auto l = fileLines(kEsbcTwin);
  const std::size_t a = findLine(l, "> 2020 06 25 00 10 00");
  const std::size_t b = findLine(l, "> 2020 06 25 00 11 30");
  l.erase(l.begin() + static_cast<long>(a), l.begin() + static_cast<long>(b));
  const auto p = test::writeTempFile("rinex_obs_inspect", "gap.rnx", join(l));
  const auto j = inspectFile(p);
  ASSERT_TRUE(j["ok"].get<bool>()) << j.dump();
  EXPECT_EQ(j["format"], "rinex-obs");
  EXPECT_EQ(j["version"], "3.05");
  EXPECT_EQ(j["marker"], "ESBC00DNK");
  EXPECT_EQ(j["receiver"], "SEPT POLARX5");
  EXPECT_EQ(j["epochs"], 117);
  EXPECT_EQ(j["first_epoch"], "2020-06-25T00:00:00.000");
  EXPECT_EQ(j["last_epoch"], "2020-06-25T00:59:30.000");
  ASSERT_EQ(j["gaps"].size(), 1u);
  EXPECT_EQ(j["gaps"][0]["from"], "2020-06-25T00:10:00.000");
  EXPECT_EQ(j["gaps"][0]["to"], "2020-06-25T00:11:00.000");
  EXPECT_EQ(j["gaps"][0]["missing_epochs"], 3);
  EXPECT_EQ(j["observation_types"]["G"].size(), 18u);
  EXPECT_FALSE(j["satellites"].contains("J"));  // no QZSS in the first hour
  // grep '^G' on the body of the twin | cut -c1-3 | sort -u | wc -l
  EXPECT_EQ(j["satellites"]["G"].size(), 13u);

  MICHI_REQUIRE_DATA(kEsbcCrx);
  const auto c = inspectFile(test::dataFile(kEsbcCrx));
  ASSERT_TRUE(c["ok"].get<bool>()) << c.dump();
  EXPECT_EQ(c["format"], "rinex-obs");
  EXPECT_EQ(c["hatanaka"], "3.0");
  EXPECT_EQ(c["epochs"], 2880);
  EXPECT_EQ(c["observation_count"], 1657584);
  EXPECT_EQ(c["gaps"].size(), 0u);
}

// An unknown observation code is counted and kept as it is (its values read like the others).
TEST(RinexObs, UnknownObservationTypeCountedAndKept) {
  MICHI_REQUIRE_DATA(kEsbcTwin);
  auto l = fileLines(kEsbcTwin);
  const std::size_t g = findLine(l, "G   18 C1C C1W");
  l[g].replace(11, 3, "Q1W");
  const auto d = parseRinexObs(join(l), "unknown.rnx", gpsScales());
  EXPECT_EQ(d.skippedCounts.at("unknown observation type G Q1W"), 1);
  EXPECT_EQ(d.header.obsIndex('G', "Q1W"), 1);
  EXPECT_EQ(satRecords(d), 5278u);
  EXPECT_EQ(valueCount(d), 68360u);
  EXPECT_TRUE(d.problems.empty());
}

TEST(RinexObs, BadInputLenientAndStrict) {
  MICHI_REQUIRE_DATA(kEsbcTwin);
  const auto orig = fileLines(kEsbcTwin);
  const std::size_t first = findLine(orig, "> 2020 06 25 00 00 00");  // line 56
  {  // garbled number in the C07 line (line 58)
    auto l = orig;
    l[first + 2][10] = 'x';
    const auto e = strictError(join(l));
    EXPECT_EQ(e.file(), "broken.rnx");
    EXPECT_EQ(e.line(), first + 3);
    EXPECT_NE(e.message().find("C07"), std::string::npos) << e.message();
    const auto d = parseRinexObs(join(l), "broken.rnx", gpsScales());
    ASSERT_EQ(d.problems.size(), 1u);
    EXPECT_EQ(d.problems[0].line, first + 3);
    EXPECT_EQ(d.skippedCounts.at("corrupt satellite"), 1);
    EXPECT_EQ(d.epochs.size(), 120u);
    EXPECT_EQ(satRecords(d), 5278u - 1u);
    EXPECT_EQ(d.epochs[0].sats[1].sat, "C10");  // C07 dropped, the epoch kept
  }
  {  // truncated line: the C10 line cut inside its third value
    auto l = orig;
    l[first + 3].resize(3 + 16 * 2 + 9);
    const auto e = strictError(join(l));
    EXPECT_EQ(e.line(), first + 4);
    EXPECT_NE(e.message().find("cut short"), std::string::npos) << e.message();
    const auto d = parseRinexObs(join(l), "broken.rnx", gpsScales());
    EXPECT_EQ(satRecords(d), 5278u - 1u);
  }
  {  // garbled epoch line: the epoch and its 43 satellites are skipped, reading goes on
    auto l = orig;
    l[first].replace(7, 2, "1x");
    const auto d = parseRinexObs(join(l), "broken.rnx", gpsScales());
    ASSERT_EQ(d.problems.size(), 1u);
    EXPECT_EQ(d.problems[0].line, first + 1);
    EXPECT_EQ(d.epochs.size(), 119u);
    EXPECT_EQ(satRecords(d), 5278u - 43u);
    EXPECT_EQ(d.skippedCounts.at("corrupt epoch"), 1);
    EXPECT_EQ(strictError(join(l)).line(), first + 1);
  }
  {  // file cut inside the last epoch
    auto l = orig;
    l.resize(l.size() - 5);
    const auto d = parseRinexObs(join(l), "broken.rnx", gpsScales());
    EXPECT_EQ(d.epochs.size(), 119u);
    EXPECT_EQ(d.problems.size(), 1u);
  }
  {  // missing mandatory header record: no SYS / # / OBS TYPES
    auto l = orig;
    std::erase_if(l, [](const std::string& s) { return s.find("SYS / # / OBS TYPES") != std::string::npos; });
    const std::size_t end = findLine(l, "                                                            END OF HEADER");
    try {
      parseRinexObs(join(l), "broken.rnx", gpsScales());  // lenient: still an error
      ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "broken.rnx");
      EXPECT_EQ(e.line(), end + 1);
      EXPECT_NE(e.message().find("SYS / # / OBS TYPES"), std::string::npos);
    }
  }
  {  // no END OF HEADER: the error names the last line
    auto l = orig;
    l.resize(first);
    l.erase(l.begin() + static_cast<long>(first) - 1);
    try {
      parseRinexObs(join(l), "broken.rnx", gpsScales());
      ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
      EXPECT_EQ(e.line(), l.size());
      EXPECT_NE(e.message().find("END OF HEADER"), std::string::npos);
    }
  }
  {  // not an observation file
    auto l = orig;
    l[0][20] = 'N';
    EXPECT_THROW(parseRinexObs(join(l), "broken.rnx", gpsScales()), InputError);
  }
}

TEST(RinexObs, Rinex2BadInput) {
  MICHI_REQUIRE_DATA(kBadg);
  const auto orig = fileLines(kBadg);
  {  // garbled epoch date on line 63 (second epoch): skipped to the third epoch
    auto l = orig;
    l[62].replace(4, 2, "x2");
    const auto d = parseRinexObs(join(l), "broken.o", gpsScales());
    ASSERT_EQ(d.problems.size(), 1u);
    EXPECT_EQ(d.problems[0].line, 63u);
    EXPECT_EQ(d.epochs.size(), 598u);
    EXPECT_EQ(d.epochs[1].line, 107u);
  }
  {  // garbled observation of G02 in the first epoch (line 21)
    auto l = orig;
    l[20][5] = '?';
    const auto e = strictError(join(l));
    EXPECT_EQ(e.line(), 21u);
    const auto d = parseRinexObs(join(l), "broken.o", gpsScales());
    EXPECT_EQ(d.epochs[0].sats.size(), 20u);
    EXPECT_EQ(d.epochs[0].sats[0].sat, "G13");
    EXPECT_EQ(d.epochs.size(), 599u);
  }
  {  // no # / TYPES OF OBSERV
    auto l = orig;
    std::erase_if(l, [](const std::string& s) { return s.find("# / TYPES OF OBSERV") != std::string::npos; });
    EXPECT_THROW(parseRinexObs(join(l), "broken.o", gpsScales()), InputError);
  }
}

}  // namespace michi::io
