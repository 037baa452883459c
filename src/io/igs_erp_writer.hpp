#pragma once
// IGS ERP version 2 writer, and a reader of every column it writes (readIgsErp in igs_erp.hpp
// keeps only the EOP values). Two layouts, byte for byte as the centres write them:
//   Igs  (the IGS column names, as WUM writes them): "version 2", free text, the names line
//        "  MJD      Xpole   Ypole  UT1-UTC    LOD  Xsig  Ysig   UTsig  LODsig  Nr Nf Nt    Xrt
//        Yrt  Xrtsig  Yrtsig", its units line, records F8.2,2I8,I9,I7,2I6,2I8,I4,2I3,4I7;
//   Code (CODE):      "VERSION 2", free text, names "MJD X-P Y-P UT1UTC LOD S-X S-Y S-UT S-LD
//        NR NF NT X-RT Y-RT S-XR S-YR C-XY C-XT C-YT DPSI DEPS S-DP S-DE", units line, records
//        F8.2,3I9,I7,4I6,3I4,2I7,2I6,3I5,2I7,2I6.
// Units of the format: pole 1e-6 arcsec, UT1 1e-7 s, LOD 1e-7 s/day, rates 1e-6 arcsec/day,
// correlations 1e-2; values are rounded to integers of these units. Epochs are MJD in UTC.
#include <filesystem>
#include <string>
#include <vector>

namespace michi::io {

enum class IgsErpLayout { Igs, Code };

struct IgsErpRecord {
  double mjd = 0.0;  // UTC
  double xp_rad = 0.0, yp_rad = 0.0, ut1MinusUtc_s = 0.0, lod_s = 0.0;  // LOD in s per day
  double xpSigma_rad = 0.0, ypSigma_rad = 0.0, ut1Sigma_s = 0.0, lodSigma_s = 0.0;
  int nr = 0, nf = 0, nt = 0;  // number of receivers, of satellites ("fixed"), of transmitters
  double xpRate_radPerDay = 0.0, ypRate_radPerDay = 0.0;
  double xpRateSigma_radPerDay = 0.0, ypRateSigma_radPerDay = 0.0;
  // Code layout only: correlations x-y, x-UT1, y-UT1 and nutation offsets with sigmas.
  double corrXY = 0.0, corrXT = 0.0, corrYT = 0.0;
  double dpsi_rad = 0.0, deps_rad = 0.0, dpsiSigma_rad = 0.0, depsSigma_rad = 0.0;
};

struct IgsErpFile {
  IgsErpLayout layout = IgsErpLayout::Igs;
  std::vector<std::string> text;  // free lines between the version line and the names line
  std::vector<IgsErpRecord> records;
};

// The text of the file; throws michi::Error naming the epoch and column of a value that does
// not fit its column.
std::string formatIgsErp(const IgsErpFile& f);
void writeIgsErp(const std::filesystem::path& path, const IgsErpFile& f);  // atomic

// Every column of a version 2 file (.gz/.Z allowed), by the names of its names line (either
// layout's spelling; columns a file lacks stay 0). The layout is Code when the names are
// CODE's ("X-P"). Throws InputError(file, line).
IgsErpFile readIgsErpFile(const std::filesystem::path& path);

}  // namespace michi::io
