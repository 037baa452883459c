// The files of a 30 h arc (pod/arc_inputs.hpp): time spans from the RINEX headers, the
// neighbour days' files selected, overlapping windows left out, the arc shortened to what the
// files cover (said), and one station's consecutive files read as one.
#include <gtest/gtest.h>
#include <fmt/format.h>

#include <cmath>
#include <fstream>

#include "io/rinex_obs.hpp"
#include "pod/arc_inputs.hpp"
#include "support/real_environment.hpp"
#include "support/test_data.hpp"

namespace michi {
namespace {

const time::TimeScales& scales() { return *test::realTimeScales(); }

// A RINEX 3.04 file of station `sta` whose first epoch is (doy of 2020, hour), with `types`
// as the GPS observation types and two epochs 5 min apart, G01 only (values 1, 2, 3 ... by type).
std::string rinex(int doy, int hour, const std::string& types, bool lastObs = false) {
  int m = 6, d = doy - 152;  // 2020: day 153 = June 1
  std::string t;
  std::size_t n = (types.size() + 1) / 4;
  auto line = [](const std::string& body, const std::string& label) { return fmt::format("{:<60}{}\n", body, label); };
  t += line("     3.04           OBSERVATION DATA    M", "RINEX VERSION / TYPE");
  t += line("TEST", "MARKER NAME");
  t += line(fmt::format("G{:5d} {}", n, types), "SYS / # / OBS TYPES");
  t += line(fmt::format("  2020{:6d}{:6d}{:6d}     0    0.0000000     GPS", m, d, hour), "TIME OF FIRST OBS");
  if (lastObs) t += line(fmt::format("  2020{:6d}{:6d}{:6d}     5    0.0000000     GPS", m, d, hour), "TIME OF LAST OBS");
  t += line("", "END OF HEADER");
  for (int k = 0; k < 2; ++k) {
    t += fmt::format("> 2020 {:02d} {:02d} {:02d} {:02d}  0.0000000  0  1\n", m, d, hour, 5 * k);
    t += "G01";
    for (std::size_t i = 0; i < n; ++i) t += fmt::format("{:14.3f}  ", 20000000.0 + 1000.0 * (i + 1) + k);
    t += "\n";
  }
  return t;
}

std::filesystem::path write(const std::filesystem::path& dir, const std::string& name, const std::string& text) {
  std::ofstream(dir / name) << text;
  return dir / name;
}

time::Epoch at(int doy, double hour) { return scales().fromYearDoy(2020, doy, hour * 3600.0, time::TimeScale::GPST); }

}  // namespace

TEST(ArcInputs, ThirtyHoursFromThreeDaysAndOneSpanningFile) {
  const auto dir = test::tempDir("arc_inputs");
  std::vector<std::filesystem::path> f = {
      write(dir, "AAAA00XXX_S_20201760000_01D_05M_MO.rnx", rinex(176, 0, "C1C L1C")),
      write(dir, "AAAA00XXX_S_20201770000_01D_05M_MO.rnx", rinex(177, 0, "C1C L1C")),
      write(dir, "AAAA00XXX_S_20201780000_01D_05M_MO.rnx", rinex(178, 0, "C1C L1C")),
      write(dir, "AAAA00XXX_S_20201800000_01D_05M_MO.rnx", rinex(180, 0, "C1C L1C")),  // outside
      write(dir, "aaaa1770.20o", rinex(177, 8, "C1C L1C", true)),  // a 5-min window of day 177
      write(dir, "BBBB00XXX_S_20201762100_30H_05M_MO.rnx", rinex(176, 21, "C1C L1C")),
  };
  const pod::ArcSelection a = pod::selectArcFiles(f, at(177, 0), 30.0, 300.0, scales());
  EXPECT_EQ(a.start, at(176, 21));
  EXPECT_EQ(a.end, at(178, 3));
  EXPECT_DOUBLE_EQ(a.hours(), 30.0);
  ASSERT_EQ(a.stations.size(), 2u);
  ASSERT_EQ(a.stations.at("AAAA").size(), 3u);  // 176, 177, 178 in time order
  EXPECT_EQ(a.stations.at("AAAA")[0], f[0]);
  EXPECT_EQ(a.stations.at("AAAA")[2], f[2]);
  EXPECT_EQ(a.stations.at("BBBB").size(), 1u);
  int outside = 0, larger = 0;
  for (const auto& w : a.warnings) {
    outside += w.find("20201800000") != std::string::npos && w.find("outside the arc") != std::string::npos;
    larger += w.find("aaaa1770.20o") != std::string::npos && w.find("larger file") != std::string::npos;
  }
  EXPECT_EQ(outside, 1);
  EXPECT_EQ(larger, 1);
  // The span of a file: from TIME OF FIRST OBS, to TIME OF LAST OBS, else the long name's period.
  EXPECT_EQ(pod::observationSpan(f[5], scales()).end, at(178, 3));
  EXPECT_EQ(pod::observationSpan(f[4], scales()).end, at(177, 8) + 301.0);
}

TEST(ArcInputs, MissingNeighbourDayShortensTheArcAndSaysSo) {
  const auto dir = test::tempDir("arc_inputs_short");
  const std::vector<std::filesystem::path> f = {
      write(dir, "AAAA00XXX_S_20201770000_01D_05M_MO.rnx", rinex(177, 0, "C1C L1C")),
      write(dir, "AAAA00XXX_S_20201780000_01D_05M_MO.rnx", rinex(178, 0, "C1C L1C"))};
  const pod::ArcSelection a = pod::selectArcFiles(f, at(177, 0), 30.0, 300.0, scales());
  EXPECT_EQ(a.start, at(177, 0));
  EXPECT_EQ(a.end, at(178, 3));
  EXPECT_DOUBLE_EQ(a.hours(), 27.0);
  bool said = false;
  for (const auto& w : a.warnings) said = said || w.find("no observations of the previous day") != std::string::npos;
  EXPECT_TRUE(said);
  // 24 h arcs: only the day.
  const pod::ArcSelection d = pod::selectArcFiles(f, at(177, 0), 24.0, 300.0, scales());
  EXPECT_EQ(d.start, at(177, 0));
  EXPECT_EQ(d.end, at(178, 0));
  EXPECT_EQ(d.stations.at("AAAA").size(), 1u);  // day 178's file starts at the arc end
}

TEST(ArcInputs, MergedFilesKeepTheFirstFilesTypes) {
  const auto dir = test::tempDir("arc_inputs_merge");
  const auto a = io::readRinexObs(write(dir, "a.rnx", rinex(176, 23, "C1C L1C")), scales());
  const auto b = io::readRinexObs(write(dir, "b.rnx", rinex(177, 0, "L1C C2W C1C")), scales());
  const io::RinexObsData m = pod::mergeObservations({a, b});
  ASSERT_EQ(m.epochs.size(), 4u);
  const int c1 = m.header.obsIndex('G', "C1C"), l1 = m.header.obsIndex('G', "L1C");
  // File b wrote L1C, C2W, C1C = 20001000, 20002000, 20003000 (+ epoch index).
  EXPECT_DOUBLE_EQ(m.epochs[2].sats[0].values[c1], 20003000.0);
  EXPECT_DOUBLE_EQ(m.epochs[3].sats[0].values[l1], 20001001.0);
  EXPECT_EQ(m.epochs[3].sats[0].values.size(), 2u);
  EXPECT_GT(m.skippedCounts.at("types not in the first file of the station"), 0);
}

// The preprocessing sees only the processing window (pod::clipToWindow): the real ESBC 30 s file
// (TIME OF FIRST / LAST OBS 00:00:00 / 23:59:30, INTERVAL 30: 2880 epochs, none missing) cut to 06:00-12:00 keeps
// the 720 epochs of 6 h at 30 s, the first at 06:00:00 and the last at 11:59:30.
TEST(ArcInputs, ClipToWindowKeepsOnlyTheProcessingWindow) {
  MICHI_REQUIRE_DATA("obs/2020_177/ESBC00DNK_R_20201770000_01D_30S_MO.crx.gz");
  const auto file = test::dataFile("obs/2020_177/ESBC00DNK_R_20201770000_01D_30S_MO.crx.gz");
  io::RinexObsOptions ro;
  ro.systems = {'G'};
  io::RinexObsData d = io::readRinexObs(file, scales(), ro);
  ASSERT_EQ(d.epochs.size(), 2880u);
  const std::size_t dropped = pod::clipToWindow(d, at(177, 6.0), at(177, 12.0));
  EXPECT_EQ(dropped, 2160u);
  ASSERT_EQ(d.epochs.size(), 720u);
  EXPECT_NEAR(d.epochs.front().epoch - at(177, 6.0), 0.0, 1e-6);
  EXPECT_NEAR(d.epochs.back().epoch - at(177, 12.0), -30.0, 1e-6);
  // Open ends keep everything on that side.
  io::RinexObsData e = io::readRinexObs(file, scales(), ro);
  EXPECT_EQ(pod::clipToWindow(e, std::nullopt, at(177, 1.0)), 2760u);
}

}  // namespace michi
