// IGS ERP version 2 writer: the real CODE (COM21684.ERP), WUM (3 daily .ERP.gz) and IGS rapid
// (igr22260/1.erp) files read with every column, written again byte for byte, and read back by
// michi's EOP reader with the same values; a record from SI values; values too large for their
// columns refused; a broken record named by its line.
#include "io/igs_erp_writer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "core/error.hpp"
#include "io/igs_erp.hpp"
#include "io/text_source.hpp"
#include "support/test_data.hpp"

namespace michi::io {

namespace {

constexpr const char* kCode = "sp3/code_mgex_2021_207-211/COM21684.ERP";
const char* const kWum[] = {"sp3/wum_2019365-2020002/WUM0MGXFIN_20193650000_01D_01D_ERP.ERP.gz",
                            "sp3/wum_2019365-2020002/WUM0MGXFIN_20200010000_01D_01D_ERP.ERP.gz",
                            "sp3/wum_2019365-2020002/WUM0MGXFIN_20200020000_01D_01D_ERP.ERP.gz",
                            "eop/igr22260.erp", "eop/igr22261.erp"};  // IGS rapid: the same layout

constexpr double kUas = 1e-6 * kArcsecToRad;

// The file's text with "\n" line ends (the reader decompresses .gz).
std::string text(const std::filesystem::path& p) {
  std::string out;
  LineReader r(p);
  while (r.next()) out += std::string(r.line()) + "\n";
  return out;
}

void expectSameRows(const EopData& a, const EopData& b) {
  ASSERT_EQ(a.rows.size(), b.rows.size());
  for (std::size_t i = 0; i < a.rows.size(); ++i) {
    EXPECT_EQ(a.rows[i].mjdUtc, b.rows[i].mjdUtc);
    EXPECT_EQ(a.rows[i].xp_rad, b.rows[i].xp_rad);
    EXPECT_EQ(a.rows[i].yp_rad, b.rows[i].yp_rad);
    EXPECT_EQ(a.rows[i].ut1MinusUtc_s, b.rows[i].ut1MinusUtc_s);
    EXPECT_EQ(a.rows[i].lod_s, b.rows[i].lod_s);
    EXPECT_EQ(a.rows[i].hasLod, b.rows[i].hasLod);
  }
}

}  // namespace

// COM21684.ERP: 7 records, 12 h apart, 23 columns. First record (line 7 of the file):
// 59423.00 243895 387064 -1451690 -3996 8 8 0 4 146 60 118 253 -2525 6 6 -1 0 0 0 0 0 0.
TEST(IgsErpWriter, CodeFileByteForByte) {
  MICHI_REQUIRE_DATA(kCode);
  const auto path = test::dataFile(kCode);
  const auto f = readIgsErpFile(path);
  EXPECT_EQ(f.layout, IgsErpLayout::Code);
  ASSERT_EQ(f.text.size(), 3u);
  ASSERT_EQ(f.records.size(), 7u);
  const auto& r = f.records[0];
  EXPECT_DOUBLE_EQ(r.mjd, 59423.0);
  EXPECT_DOUBLE_EQ(r.xp_rad, 243895 * kUas);
  EXPECT_DOUBLE_EQ(r.ut1MinusUtc_s, -1451690e-7);
  EXPECT_DOUBLE_EQ(r.lod_s, -3996e-7);
  EXPECT_DOUBLE_EQ(r.lodSigma_s, 4e-7);
  EXPECT_EQ(r.nr, 146);
  EXPECT_EQ(r.nf, 60);
  EXPECT_EQ(r.nt, 118);
  EXPECT_DOUBLE_EQ(r.ypRate_radPerDay, -2525 * kUas);
  EXPECT_DOUBLE_EQ(r.corrXY, -0.01);
  EXPECT_DOUBLE_EQ(f.records[1].corrYT, -0.08);
  EXPECT_EQ(formatIgsErp(f), text(path));

  const auto dir = test::tempDir("igs_erp_writer_code");
  writeIgsErp(dir / "COM21684.ERP", f);
  expectSameRows(readIgsErp(dir / "COM21684.ERP"), readIgsErp(path));
}

// WUM daily files and IGS rapid files (IGS layout, 16 columns, one record each): 58848.50 77468 282086 -1770421 3919
// 5 5 248 11 120 0 51 -1510 351 20 25 in the first.
TEST(IgsErpWriter, WumAndIgsRapidFilesByteForByte) {
  for (const char* rel : kWum) {
    SCOPED_TRACE(rel);
    MICHI_REQUIRE_DATA(rel);
    const auto path = test::dataFile(rel);
    const auto f = readIgsErpFile(path);
    EXPECT_EQ(f.layout, IgsErpLayout::Igs);
    ASSERT_EQ(f.records.size(), 1u);
    EXPECT_EQ(formatIgsErp(f), text(path));
    const auto dir = test::tempDir("igs_erp_writer_wum");
    writeIgsErp(dir / "wum.erp", f);
    expectSameRows(readIgsErp(dir / "wum.erp"), readIgsErp(path));
    const auto back = readIgsErpFile(dir / "wum.erp");
    EXPECT_EQ(back.records[0].xpRateSigma_radPerDay, f.records[0].xpRateSigma_radPerDay);
    EXPECT_EQ(back.records[0].nt, f.records[0].nt);
  }
  EXPECT_EQ(readIgsErpFile(test::dataFile(kWum[0])).text.size(), 1u);
  EXPECT_EQ(readIgsErpFile(test::dataFile(kWum[3])).text.size(), 6u);  // with 2 blank lines
  const auto f = readIgsErpFile(test::dataFile(kWum[0]));
  EXPECT_DOUBLE_EQ(f.records[0].mjd, 58848.5);
  EXPECT_DOUBLE_EQ(f.records[0].yp_rad, 282086 * kUas);
  EXPECT_DOUBLE_EQ(f.records[0].ut1Sigma_s, 248e-7);
  EXPECT_EQ(f.records[0].nr, 120);
  EXPECT_EQ(f.records[0].nf, 0);
  EXPECT_DOUBLE_EQ(f.records[0].xpRate_radPerDay, -1510 * kUas);
  EXPECT_DOUBLE_EQ(f.records[0].ypRateSigma_radPerDay, 25 * kUas);
}

// A product record from SI values: rounded to the units of the format, the record line has the
// IGS columns (F8.2,2I8,I9,I7,2I6,2I8,I4,2I3,4I7, written out here by hand).
TEST(IgsErpWriter, RecordFromSiValues) {
  IgsErpFile f;
  f.text = {"Source: michi network POD"};
  IgsErpRecord r;
  r.mjd = 57431.5;
  r.xp_rad = 0.0123456 * kArcsecToRad;          // 12345.6 -> 12346
  r.yp_rad = 0.3456784 * kArcsecToRad;          // 345678.4 -> 345678
  r.ut1MinusUtc_s = -0.06012346;                // -601234.6 -> -601235
  r.lod_s = 0.0012344;                          // 12344
  r.xpSigma_rad = 12e-6 * kArcsecToRad;
  r.ypSigma_rad = 13e-6 * kArcsecToRad;
  r.ut1Sigma_s = 5e-7;
  r.lodSigma_s = 7e-7;
  r.nr = 26, r.nf = 31, r.nt = 31;
  r.xpRate_radPerDay = -250e-6 * kArcsecToRad;
  r.ypRate_radPerDay = 1500e-6 * kArcsecToRad;
  r.xpRateSigma_radPerDay = 30e-6 * kArcsecToRad;
  r.ypRateSigma_radPerDay = 31e-6 * kArcsecToRad;
  f.records = {r};
  const std::string t = formatIgsErp(f);
  const std::string expected =
      "57431.50   12346  345678  -601235  12344    12    13       5       7  26 31 31   -250   "
      "1500     30     31\n";
  ASSERT_GE(t.size(), expected.size());
  EXPECT_EQ(t.substr(t.size() - expected.size()), expected);
  EXPECT_TRUE(t.starts_with("version 2\nSource: michi network POD\n  MJD      Xpole"));

  const auto dir = test::tempDir("igs_erp_writer_si");
  writeIgsErp(dir / "m.erp", f);
  const auto e = readIgsErp(dir / "m.erp");
  ASSERT_EQ(e.rows.size(), 1u);
  EXPECT_NEAR(e.rows[0].xp_rad, r.xp_rad, 0.5 * kUas);
  EXPECT_NEAR(e.rows[0].ut1MinusUtc_s, r.ut1MinusUtc_s, 0.5e-7);
  EXPECT_NEAR(e.rows[0].lod_s, r.lod_s, 0.5e-7);

  f.records[0].xp_rad = 1e3 * kArcsecToRad;  // 1e9 micro-arcseconds: no room in I8
  try {
    formatIgsErp(f);
    ADD_FAILURE() << "no error";
  } catch (const Error& x) {
    EXPECT_NE(std::string(x.what()).find("Xpole"), std::string::npos) << x.what();
  }
  EXPECT_THROW(writeIgsErp(dir / "bad.erp", f), Error);
  EXPECT_FALSE(std::filesystem::exists(dir / "bad.erp"));
}

// A record with a missing field: InputError naming the file and the line.
TEST(IgsErpWriter, ReaderNamesTheBadLine) {
  const auto dir = test::tempDir("igs_erp_writer_bad");
  std::ofstream(dir / "bad.erp")
      << "version 2\nSource: test\n"
      << "  MJD      Xpole   Ypole  UT1-UTC    LOD  Xsig  Ysig   UTsig  LODsig  Nr Nf Nt    Xrt    Yrt  "
         "Xrtsig  Yrtsig\n"
      << "             (10**-6\")       (0.1 usec)    (10**-6\")     (0.1 usec)              (10**-6\"/d)  "
         "  (10**-6\"/d)\n"
      << "58848.50   77468  282086 -1770421   3919     5     5     248      11 120  0 51  -1510    351     20\n";
  try {
    readIgsErpFile(dir / "bad.erp");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 5u);
    EXPECT_NE(e.message().find("expected 16 fields"), std::string::npos) << e.message();
  }
}

}  // namespace michi::io
