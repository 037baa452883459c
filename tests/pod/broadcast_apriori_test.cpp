// The broadcast a priori of michi pod (pod/broadcast_apriori.hpp) against an independent truth:
// the real GPS+QZSS LNAV ephemerides of 2020-177 (ESBC and MOJN navigation files) sampled every
// 5 min against CODE's final MGEX orbits of the day (COD0MGXFIN, centre of mass), per system.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include "core/error.hpp"
#include "io/antex.hpp"
#include "io/ngs_antenna.hpp"
#include "io/sp3.hpp"
#include "pod/broadcast_apriori.hpp"
#include "support/real_environment.hpp"
#include "support/test_data.hpp"

namespace michi {
namespace {

constexpr const char* kNavEsbc = "obs/2020_177/ESBC00DNK_R_20201770000_01D_MN.rnx.gz";
constexpr const char* kNavMojn = "obs/2020_177/MOJN00DNK_R_20201770000_01D_MN.rnx.gz";
constexpr const char* kCod = "sp3/2020_176-177/COD0MGXFIN_20201770000_01D_05M_ORB.SP3";
constexpr const char* kAtx = "antex/sidereon_igs20_gps_sats_plus_TRM59800_LEIAR20.atx";
constexpr const char* kAtxQzss = "antex/orekit_igs20-small.atx";

struct Stats {
  double sum3d = 0, sumR = 0, meanR = 0;
  int n = 0;
  double rms3d() const { return std::sqrt(sum3d / n); }
  double rmsR() const { return std::sqrt(sumR / n); }
};

// Broadcast minus truth per system: 3D and radial, over every common record of the day.
std::map<char, Stats> against(const io::Sp3Data& b, const io::Sp3Data& truth) {
  std::map<char, Stats> s;
  for (const auto& e : b.epochs)
    for (const auto& t : truth.epochs) {
      if (std::abs(t.time - e.time) > 0.5) continue;
      for (const auto& r : e.records) {
        const io::Sp3Record* x = t.find(r.sat);
        if (!x || !x->position_m) continue;
        const Eigen::Vector3d pt((*x->position_m)[0], (*x->position_m)[1], (*x->position_m)[2]);
        const Eigen::Vector3d d = Eigen::Vector3d((*r.position_m)[0], (*r.position_m)[1], (*r.position_m)[2]) - pt;
        auto& st = s[r.sat[0]];
        st.sum3d += d.squaredNorm();
        const double dr = d.dot(pt.normalized());
        st.sumR += dr * dr;
        st.meanR += dr;
        ++st.n;
      }
    }
  for (auto& [k, st] : s) st.meanR /= st.n;
  return s;
}

pod::BroadcastSampling dayOf2020177(const io::AntennaCatalogue* atx) {
  pod::BroadcastSampling smp;
  smp.from = test::realTimeScales()->fromYearDoy(2020, 177, 0.0, time::TimeScale::GPST);
  smp.to = smp.from + 86100.0;
  smp.interval_s = 300.0;
  smp.antennas = atx;
  return smp;
}

}  // namespace

// Measured (2026-12-21), broadcast - CODE over 00:00..23:55: GPS 6436 records, 3D RMS 1.08 m
// (1.40 m at the antenna phase centre), radial mean +0.35 m (-0.84 m at the APC); QZSS 267
// records, 3D RMS 1.32 m (2.32 m APC), radial mean +0.06 m (-1.48 m APC). Broadcast errors are
// ~1 m (GPS SISRE budget); a wrong frame, time scale or ephemeris selection gives tens of metres
// to kilometres. The GPS radial mean left after the IGS ANTEX z offset (+0.35 m) is the
// difference between the control segment's antenna offsets and the IGS's.
TEST(BroadcastApriori, Real2020177AgainstCodeFinal) {
  MICHI_REQUIRE_DATA(kNavEsbc);
  MICHI_REQUIRE_DATA(kNavMojn);
  MICHI_REQUIRE_DATA(kCod);
  MICHI_REQUIRE_DATA(kAtx);
  MICHI_REQUIRE_DATA(kAtxQzss);
  const auto& scales = *test::realTimeScales();
  const io::Sp3Data cod = io::readSp3(test::dataFile(kCod), scales, io::Sp3Mode::Lenient);
  io::AntennaCatalogue atx;
  atx.add(io::readAntennaFile(test::dataFile(kAtx)));
  atx.add(io::readAntennaFile(test::dataFile(kAtxQzss)));
  const std::vector<std::filesystem::path> nav = {test::dataFile(kNavEsbc), test::dataFile(kNavMojn)};
  const pod::BroadcastApriori apc = pod::broadcastApriori(nav, dayOf2020177(nullptr), scales);
  const pod::BroadcastApriori com = pod::broadcastApriori(nav, dayOf2020177(&atx), scales);
  EXPECT_EQ(com.orbits.epochs.size(), 288u);
  EXPECT_GE(com.orbits.header.satellites.size(), 32u);  // 31 GPS + J01..J03 (G unhealthy left out)
  const auto a = against(apc.orbits, cod), c = against(com.orbits, cod);
  for (const auto& [sys, st] : c)
    std::printf("%c: %d records, 3D RMS %.3f m (APC %.3f m), radial mean %.3f m (APC %.3f m) RMS %.3f m\n",
                sys, st.n, st.rms3d(), a.at(sys).rms3d(), st.meanR, a.at(sys).meanR, st.rmsR());
  ASSERT_TRUE(c.count('G') && c.count('J'));
  // Station navigation files hold what a Danish receiver heard: about 2/3 of the GPS epochs and
  // the QZSS epochs while visible (QZSS fit interval 2 h).
  EXPECT_GT(c.at('G').n, 6000);
  EXPECT_GT(c.at('J').n, 200);
  EXPECT_LT(c.at('G').rms3d(), 2.0);
  EXPECT_LT(c.at('J').rms3d(), 3.0);
  EXPECT_GT(c.at('G').rms3d(), 0.05);  // not the truth itself
  // The radial PCO shift brings the broadcast nearer the centre of mass (metre-level offsets
  // of the IGS ANTEX z; GPS mean radial bias below 0.5 m after it).
  EXPECT_LT(std::abs(c.at('G').meanR), std::abs(a.at('G').meanR));
  EXPECT_LT(std::abs(c.at('G').meanR), 0.5);
}

TEST(BroadcastApriori, DetectsByContentNotName) {
  MICHI_REQUIRE_DATA(kNavEsbc);
  MICHI_REQUIRE_DATA(kCod);
  EXPECT_TRUE(pod::isNavigationFile(test::dataFile(kNavEsbc)));
  EXPECT_FALSE(pod::isNavigationFile(test::dataFile(kCod)));
  const auto dir = test::tempDir("broadcast_detect");
  std::filesystem::copy_file(test::dataFile(kCod), dir / "misnamed.rnx", std::filesystem::copy_options::overwrite_existing);
  EXPECT_FALSE(pod::isNavigationFile(dir / "misnamed.rnx"));
}

TEST(BroadcastApriori, BadInputNamesTheFileAndWhy) {
  constexpr const char* kKlobuchar = "obs/2016_044_orekit/CGIM0440.16N";  // ionosphere only
  constexpr const char* kOtherDay = "nav/BRD400DLR_S_20230710000_01D_MN.rnx.gz";
  MICHI_REQUIRE_DATA(kKlobuchar);
  MICHI_REQUIRE_DATA(kOtherDay);
  const auto& scales = *test::realTimeScales();
  try {
    pod::broadcastApriori({test::dataFile(kKlobuchar)}, dayOf2020177(nullptr), scales);
    FAIL() << "no exception";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("CGIM0440.16N"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no GJ LNAV ephemeris"), std::string::npos) << e.what();
  }
  try {
    pod::broadcastApriori({test::dataFile(kOtherDay)}, dayOf2020177(nullptr), scales);
    FAIL() << "no exception";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("BRD400DLR"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("another day"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("2023-03-1"), std::string::npos) << e.what();
  }
}

}  // namespace michi
