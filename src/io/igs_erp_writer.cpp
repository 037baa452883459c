// IGS ERP version 2 writer and full-column reader (igs_erp_writer.hpp). The column widths are
// those of the centres' files: IGS/WUM (e.g. WUM0MGXFIN_20193650000_01D_01D_ERP.ERP) and CODE
// (COM21684.ERP); the names and units lines are theirs, character for character.
#include "io/igs_erp_writer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <functional>
#include <map>
#include <optional>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "io/eop_row.hpp"
#include "io/text_source.hpp"

namespace michi::io {

namespace {

constexpr double kPole = 1e-6 * kArcsecToRad;  // 1e-6 arcsec
constexpr double kTime = 1e-7;                 // 0.1 microsecond
constexpr double kCorr = 1e-2;

// One column: its name in either layout, its unit (value in SI per file unit) and its field.
struct Column {
  const char* igsName;
  const char* codeName;
  double unit;
  std::function<double&(IgsErpRecord&)> field;
};

const std::vector<Column>& columns() {
  static const std::vector<Column> c = {
      {"Xpole", "X-P", kPole, [](IgsErpRecord& r) -> double& { return r.xp_rad; }},
      {"Ypole", "Y-P", kPole, [](IgsErpRecord& r) -> double& { return r.yp_rad; }},
      {"UT1-UTC", "UT1UTC", kTime, [](IgsErpRecord& r) -> double& { return r.ut1MinusUtc_s; }},
      {"LOD", "LOD", kTime, [](IgsErpRecord& r) -> double& { return r.lod_s; }},
      {"Xsig", "S-X", kPole, [](IgsErpRecord& r) -> double& { return r.xpSigma_rad; }},
      {"Ysig", "S-Y", kPole, [](IgsErpRecord& r) -> double& { return r.ypSigma_rad; }},
      {"UTsig", "S-UT", kTime, [](IgsErpRecord& r) -> double& { return r.ut1Sigma_s; }},
      {"LODsig", "S-LD", kTime, [](IgsErpRecord& r) -> double& { return r.lodSigma_s; }},
      {"Nr", "NR", 0.0, nullptr},
      {"Nf", "NF", 0.0, nullptr},
      {"Nt", "NT", 0.0, nullptr},
      {"Xrt", "X-RT", kPole, [](IgsErpRecord& r) -> double& { return r.xpRate_radPerDay; }},
      {"Yrt", "Y-RT", kPole, [](IgsErpRecord& r) -> double& { return r.ypRate_radPerDay; }},
      {"Xrtsig", "S-XR", kPole, [](IgsErpRecord& r) -> double& { return r.xpRateSigma_radPerDay; }},
      {"Yrtsig", "S-YR", kPole, [](IgsErpRecord& r) -> double& { return r.ypRateSigma_radPerDay; }},
      {nullptr, "C-XY", kCorr, [](IgsErpRecord& r) -> double& { return r.corrXY; }},
      {nullptr, "C-XT", kCorr, [](IgsErpRecord& r) -> double& { return r.corrXT; }},
      {nullptr, "C-YT", kCorr, [](IgsErpRecord& r) -> double& { return r.corrYT; }},
      {nullptr, "DPSI", kPole, [](IgsErpRecord& r) -> double& { return r.dpsi_rad; }},
      {nullptr, "DEPS", kPole, [](IgsErpRecord& r) -> double& { return r.deps_rad; }},
      {nullptr, "S-DP", kPole, [](IgsErpRecord& r) -> double& { return r.dpsiSigma_rad; }},
      {nullptr, "S-DE", kPole, [](IgsErpRecord& r) -> double& { return r.depsSigma_rad; }},
  };
  return c;
}

int* countField(IgsErpRecord& r, std::size_t column) {
  return column == 8 ? &r.nr : column == 9 ? &r.nf : column == 10 ? &r.nt : nullptr;
}

// Widths after the F8.2 MJD, in the order of columns().
const std::vector<int> kIgsWidths = {8, 8, 9, 7, 6, 6, 8, 8, 4, 3, 3, 7, 7, 7, 7};
const std::vector<int> kCodeWidths = {9, 9, 9, 7, 6, 6, 6, 6, 4, 4, 4, 7, 7, 6, 6, 5, 5, 5, 7, 7, 6, 6};

const char* kIgsNames =
    "  MJD      Xpole   Ypole  UT1-UTC    LOD  Xsig  Ysig   UTsig  LODsig  Nr Nf Nt    Xrt    Yrt  "
    "Xrtsig  Yrtsig";
const char* kIgsUnits =
    "             (10**-6\")       (0.1 usec)    (10**-6\")     (0.1 usec)              (10**-6\"/d)  "
    "  (10**-6\"/d)";
const char* kCodeNames =
    "  MJD         X-P      Y-P   UT1UTC    LOD   S-X   S-Y  S-UT  S-LD  NR  NF  NT   X-RT   Y-RT  "
    "S-XR  S-YR C-XY C-XT C-YT   DPSI   DEPS  S-DP  S-DE";
const char* kCodeUnits =
    "              E-6\"     E-6\"    E-7S E-7S/D   E-6\"  E-6\" E-7S E-7S/D                 E-6\"/D "
    "     E-6\"/D    E-2  E-2  E-2    E-6\"   E-6\"  E-6\"  E-6\"";

std::string upper(std::string_view s) {
  std::string u(s);
  for (char& ch : u) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  return u;
}

}  // namespace

std::string formatIgsErp(const IgsErpFile& f) {
  const bool code = f.layout == IgsErpLayout::Code;
  const auto& widths = code ? kCodeWidths : kIgsWidths;
  std::string o = code ? "VERSION 2\n" : "version 2\n";
  for (const auto& t : f.text) o += t + "\n";
  o += std::string(code ? kCodeNames : kIgsNames) + "\n";
  o += std::string(code ? kCodeUnits : kIgsUnits) + "\n";
  for (const auto& rec : f.records) {
    IgsErpRecord r = rec;
    const std::string mjd = fmt::format("{:8.2f}", r.mjd);
    if (mjd.size() > 8) throw Error(fmt::format("IGS ERP writer: MJD {} does not fit F8.2", r.mjd));
    o += mjd;
    for (std::size_t k = 0; k < widths.size(); ++k) {
      const auto& c = columns()[k];
      long long v = 0;
      if (const int* n = countField(r, k)) v = *n;
      else {
        const double x = c.field(r) / c.unit;
        if (!std::isfinite(x))
          throw Error(fmt::format("IGS ERP writer: {} at MJD {:.2f} is not finite", c.codeName, r.mjd));
        v = std::llround(x);
      }
      const std::string s = fmt::format("{:>{}}", v, widths[k]);
      // At least one blank before each value: the format is read by whitespace.
      if (s.size() >= static_cast<std::size_t>(widths[k]) && s[0] != ' ')
        throw Error(fmt::format("IGS ERP writer: {} = {} at MJD {:.2f} does not fit its {} columns",
                                code ? c.codeName : c.igsName, v, r.mjd, widths[k]));
      o += s;
    }
    o += "\n";
  }
  return o;
}

void writeIgsErp(const std::filesystem::path& path, const IgsErpFile& f) {
  writeFileAtomically(path, formatIgsErp(f));
}

IgsErpFile readIgsErpFile(const std::filesystem::path& path) {
  LineReader r(path);
  IgsErpFile f;
  if (!r.next() || upper(trim(r.line())) != "VERSION 2")
    r.fail("expected 'version 2' on the first line (IGS ERP format version 2)");
  std::optional<std::vector<std::optional<std::size_t>>> map;  // file field -> column index
  bool unitsSeen = false;
  while (r.next()) {
    const auto fields = splitFields(r.line());
    if (!map) {
      if (!fields.empty() && upper(fields[0]) == "MJD") {
        map.emplace();
        for (std::size_t i = 1; i < fields.size(); ++i) {
          const std::string n = upper(fields[i]);
          std::optional<std::size_t> which;
          for (std::size_t k = 0; k < columns().size(); ++k) {
            const auto& c = columns()[k];
            if ((c.igsName && upper(c.igsName) == n) || upper(c.codeName) == n) which = k;
          }
          if (n == "UT1-TAI" || n == "UT1TAI" || n.starts_with("UT1R"))
            r.fail(fmt::format("column '{}': only UT1-UTC is written and read back here", fields[i]));
          map->push_back(which);
          if (n == "X-P") f.layout = IgsErpLayout::Code;
        }
      } else {
        f.text.emplace_back(r.line());
      }
      continue;
    }
    if (fields.empty()) continue;
    if (!unitsSeen && f.records.empty() && !std::isdigit(static_cast<unsigned char>(fields[0][0]))) {
      unitsSeen = true;
      continue;
    }
    if (fields.size() != map->size() + 1)
      r.fail(fmt::format("expected {} fields as in the names line, found {}", map->size() + 1, fields.size()));
    IgsErpRecord rec;
    rec.mjd = parseDouble(r, fields[0], "MJD");
    for (std::size_t i = 0; i < map->size(); ++i) {
      if (!(*map)[i]) continue;
      const std::size_t k = *(*map)[i];
      if (int* n = countField(rec, k)) *n = static_cast<int>(parseLong(r, fields[i + 1], "count"));
      else columns()[k].field(rec) = parseDouble(r, fields[i + 1], "ERP value") * columns()[k].unit;
    }
    f.records.push_back(rec);
  }
  if (!map) r.fail("no column-name line (starting with 'MJD') found");
  if (f.records.empty()) r.fail("no ERP records found");
  return f;
}

}  // namespace michi::io
