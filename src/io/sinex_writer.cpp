// SINEX 2.02 writer (sinex_writer.hpp). Columns, in Fortran notation, as SINEX 2.02 gives them:
//   header   A5 "%=SNX",1X,F4.2,1X,A3,1X,A12,1X,A3,1X,A12,1X,A12,1X,A1,1X,I5,1X,A1,1X,A1...
//   FILE/REFERENCE 1X,A18,1X,A60          FILE/COMMENT 1X,A79
//   INPUT/ACKNOWLEDGEMENTS 1X,A3,1X,A75
//   SITE/ID  1X,A4,1X,A2,1X,A9,1X,A1,1X,A22,1X,I3,1X,I2,1X,F4.1,1X,I3,1X,I2,1X,F4.1,1X,F7.1
//   SITE/RECEIVER 1X,A4,1X,A2,1X,A4,1X,A1,1X,A12,1X,A12,1X,A20,1X,A5,1X,A11
//   SITE/ANTENNA  1X,A4,1X,A2,1X,A4,1X,A1,1X,A12,1X,A12,1X,A20,1X,A5
//   SITE/ECCENTRICITY 1X,A4,1X,A2,1X,A4,1X,A1,1X,A12,1X,A12,1X,A3,3(1X,F8.4)
//   SOLUTION/EPOCHS 1X,A4,1X,A2,1X,A4,1X,A1,1X,A12,1X,A12,1X,A12
//   SOLUTION/STATISTICS 1X,A30,1X,F22.15 (integers as I22)
//   SOLUTION/ESTIMATE, /APRIORI 1X,I5,1X,A6,1X,A4,1X,A2,1X,A4,1X,A12,1X,A4,1X,A1,1X,E21.15,1X,E11.6
//   SOLUTION/MATRIX_ESTIMATE L COVA 1X,I5,1X,I5,3(1X,E21.14)
// Numbers in E form are written as IGS's igs20P*.snx write them: one digit before the point
// ("-2.58361490947259e+06", "5.84252e-04").
#include "io/sinex_writer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "time/time_scales.hpp"

namespace michi::io {

namespace {

const std::string kRule = std::string(1, '*').append(79, '-');

// Left-justified text in exactly width characters; longer text is an error.
std::string fit(const std::string& text, std::size_t width, const std::string& what) {
  if (text.size() > width)
    throw Error(fmt::format("SINEX writer: {} '{}' is longer than {} characters", what, text, width));
  return fmt::format("{:<{}}", text, width);
}

// A character field without information is written as dashes over its width (SINEX 2.02,
// section 2: "A character field without information will have '-'s within its field").
std::string fitOrDashes(const std::string& text, std::size_t width, const std::string& what) {
  return text.empty() ? std::string(width, '-') : fit(text, width, what);
}

std::string right(const std::string& text, std::size_t width, const std::string& what) {
  if (text.size() > width)
    throw Error(fmt::format("SINEX writer: {} '{}' is longer than {} characters", what, text, width));
  return fmt::format("{:>{}}", text, width);
}

// "DDD MM SS.S" (I3,1X,I2,1X,F4.1) with the seconds rounded to 0.1 and carried.
std::string sexagesimal(double deg) {
  const bool negative = deg < 0.0;
  const long tenths = std::lround(std::abs(deg) * 36000.0);
  const long d = tenths / 36000, m = (tenths / 600) % 60;
  const double s = static_cast<double>(tenths % 600) / 10.0;
  const std::string ds = negative ? fmt::format("-{}", d) : fmt::format("{}", d);
  return fmt::format("{:>3} {:>2} {:4.1f}", ds, m, s);
}

std::string eNumber(double v, int decimals, int width) {
  return fmt::format("{:>{}.{}e}", v, width, decimals);
}

// The fixed site part " CODE PT SOLN T ".
std::string siteFields(const SinexStationOut& st, const std::string& solution) {
  return fmt::format(" {} {} {} {}", fit(st.code, 4, "site code"), right(st.point, 2, "point code"),
                     right(solution, 4, "solution number"), fit(st.technique, 1, "technique"));
}

}  // namespace

std::string sinexEpochText(const std::optional<time::Epoch>& t) {
  if (!t) return "00:000:00000";
  static const time::TimeScales scales(nullptr);
  const auto yd = scales.yearDoy(*t + 0.5, time::TimeScale::GPST);
  const int sod = static_cast<int>(std::floor(yd.sod));
  return fmt::format("{:02d}:{:03d}:{:05d}", yd.year % 100, yd.doy, sod);
}

std::string formatSinex(const SinexSolutionOut& s) {
  const std::size_t n = s.stations.size();
  const bool withMatrix = s.covariance.size() > 0;
  if (withMatrix && (s.covariance.rows() != static_cast<Eigen::Index>(3 * n) ||
                     s.covariance.cols() != static_cast<Eigen::Index>(3 * n)))
    throw Error(fmt::format("SINEX writer: covariance is {}x{}, expected {}x{} (X, Y, Z of {} stations)",
                            s.covariance.rows(), s.covariance.cols(), 3 * n, 3 * n, n));
  std::string o;
  auto line = [&](const std::string& l) {
    o += l;
    o += '\n';
  };
  auto open = [&](const std::string& block, const std::string& columns) {
    line(kRule);
    line(fmt::format("+{}", block));
    if (!columns.empty()) line(columns);
  };
  auto close = [&](const std::string& block) { line(fmt::format("-{}", block)); };

  const std::string start = sinexEpochText(s.dataStart), end = sinexEpochText(s.dataEnd);
  const std::string dataAgency = s.dataAgency.empty() ? s.agency : s.dataAgency;
  const std::size_t estimates = 3 * n;
  if (estimates > 99999) throw Error("SINEX writer: more than 99999 estimates");
  line(fmt::format("%=SNX 2.02 {} {} {} {} {} {} {:5d} {} S", fit(s.agency, 3, "agency"),
                   sinexEpochText(s.created), fit(dataAgency, 3, "data agency"), start, end,
                   fit(s.technique, 1, "technique"), estimates, s.constraint));

  if (!s.reference.empty()) {
    open("FILE/REFERENCE", "*INFO_TYPE_________ INFO________________________________________________________");
    for (const auto& [k, v] : s.reference)
      line(fmt::format(" {} {}", fit(k, 18, "FILE/REFERENCE type"), fit(v, 60, "FILE/REFERENCE info")));
    close("FILE/REFERENCE");
  }
  if (!s.comments.empty()) {
    open("FILE/COMMENT", "");
    for (const auto& c : s.comments) line(fmt::format(" {}", fit(c, 79, "FILE/COMMENT line")));
    close("FILE/COMMENT");
  }
  if (!s.acknowledgements.empty()) {
    open("INPUT/ACKNOWLEDGEMENTS",
         "*AGY ______________________________FULL_DESCRIPTION_____________________________");
    for (const auto& [k, v] : s.acknowledgements)
      line(fmt::format(" {} {}", fit(k, 3, "agency"), fit(v, 75, "agency description")));
    close("INPUT/ACKNOWLEDGEMENTS");
  }

  open("SITE/ID", "*CODE PT __DOMES__ T _STATION DESCRIPTION__ _LONGITUDE_ _LATITUDE__ HEIGHT_");
  for (const auto& st : s.stations) {
    const double lon = st.lon_deg < 0.0 ? st.lon_deg + 360.0 : st.lon_deg;
    const std::string h = fmt::format("{:7.1f}", st.height_m);
    if (h.size() > 7) throw Error(fmt::format("SINEX writer: height of {} does not fit F7.1", st.code));
    line(fmt::format(" {} {} {} {} {} {} {} {}", fit(st.code, 4, "site code"),
                     right(st.point, 2, "point code"), fitOrDashes(st.domes, 9, "DOMES number"),
                     fit(st.technique, 1, "technique"), fitOrDashes(st.description, 22, "site description"),
                     sexagesimal(lon), sexagesimal(st.lat_deg), h));
  }
  close("SITE/ID");

  open("SITE/RECEIVER", "*CODE PT SOLN T _DATA START_ __DATA_END__ ___RECEIVER_TYPE____ _S/N_ _FIRMWARE__");
  for (const auto& st : s.stations) {
    if (st.receiverType.empty()) continue;
    line(fmt::format("{} {} {} {} {} {}", siteFields(st, st.siteSolution), sinexEpochText(st.receiverFrom),
                     sinexEpochText(st.receiverUntil), fit(st.receiverType, 20, "receiver type"),
                     fitOrDashes(st.receiverSerial, 5, "receiver serial"),
                     fitOrDashes(st.receiverFirmware, 11, "receiver firmware")));
  }
  close("SITE/RECEIVER");

  open("SITE/ANTENNA", "*CODE PT SOLN T _DATA START_ __DATA_END__ ____ANTENNA_TYPE____ _S/N_");
  for (const auto& st : s.stations) {
    if (st.antennaType.empty()) continue;
    line(fmt::format("{} {} {} {} {}", siteFields(st, st.siteSolution), sinexEpochText(st.antennaFrom),
                     sinexEpochText(st.antennaUntil), fit(st.antennaType, 20, "antenna type"),
                     fitOrDashes(st.antennaSerial, 5, "antenna serial")));
  }
  close("SITE/ANTENNA");

  open("SITE/ECCENTRICITY", "*CODE PT SOLN T _DATA START_ __DATA_END__ REF __DX_U__ __DX_N__ __DX_E__");
  for (const auto& st : s.stations) {
    if (!st.eccentricity_m) continue;
    std::string values;
    for (int k = 0; k < 3; ++k) {
      const std::string v = fmt::format(" {:8.4f}", (*st.eccentricity_m)[k]);
      if (v.size() > 9)
        throw Error(fmt::format("SINEX writer: eccentricity of {} does not fit F8.4", st.code));
      values += v;
    }
    line(fmt::format("{} {} {} {}{}", siteFields(st, st.siteSolution), sinexEpochText(st.eccFrom),
                     sinexEpochText(st.eccUntil), fit(st.eccentricityReference, 3, "eccentricity reference"),
                     values));
  }
  close("SITE/ECCENTRICITY");

  open("SOLUTION/EPOCHS", "*CODE PT SOLN T _DATA_START_ __DATA_END__ _MEAN_EPOCH_");
  for (const auto& st : s.stations) {
    const time::Epoch a = st.dataStart.value_or(s.dataStart), b = st.dataEnd.value_or(s.dataEnd);
    const time::Epoch mean = st.meanEpoch.value_or(a + 0.5 * (b - a));
    line(fmt::format("{} {} {} {}", siteFields(st, st.solution), sinexEpochText(a), sinexEpochText(b),
                     sinexEpochText(mean)));
  }
  close("SOLUTION/EPOCHS");

  if (!s.statistics.empty()) {
    open("SOLUTION/STATISTICS", "*_STATISTICAL PARAMETER________ __VALUE(S)____________");
    for (const auto& x : s.statistics) {
      const std::string v = x.integer ? fmt::format("{:22d}", std::llround(x.value))
                                      : fmt::format("{:22.15e}", x.value);
      if (v.size() > 22) throw Error(fmt::format("SINEX writer: statistic '{}' does not fit 22 columns", x.name));
      line(fmt::format(" {} {}", fit(x.name, 30, "statistic name"), v));
    }
    close("SOLUTION/STATISTICS");
  }

  // ESTIMATE and APRIORI lines: parameter index 1.. in station order, STAX STAY STAZ.
  auto parameters = [&](const std::string& block, const std::string& valueTitle, bool apriori) {
    open(block, fmt::format("*INDEX _TYPE_ CODE PT SOLN _REF_EPOCH__ UNIT S {} __STD_DEV__", valueTitle));
    for (std::size_t i = 0; i < n; ++i) {
      const auto& st = s.stations[i];
      const std::string ref = sinexEpochText(st.referenceEpoch.value_or(s.referenceEpoch));
      for (int k = 0; k < 3; ++k) {
        const std::size_t index = 3 * i + static_cast<std::size_t>(k) + 1;
        double value = apriori ? st.apriori_m[k] : st.position_m[k];
        double sigma = apriori ? st.aprioriSigma_m[k] : st.positionSigma_m[k];
        if (!apriori && withMatrix) {
          const auto j = static_cast<Eigen::Index>(index - 1);
          sigma = std::sqrt(std::max(0.0, s.covariance(j, j)));
        }
        if (!std::isfinite(value) || !std::isfinite(sigma))
          throw Error(fmt::format("SINEX writer: {} of {} is not finite", block, st.code));
        line(fmt::format(" {:5d} {} {} {} {} {} {} {} {} {}", index,
                         fit(std::string("STA") + static_cast<char>('X' + k), 6, "type"),
                         fit(st.code, 4, "site code"), right(st.point, 2, "point code"),
                         right(st.solution, 4, "solution number"), ref, fit("m", 4, "unit"),
                         st.constraint, eNumber(value, 14, 21), eNumber(sigma, 5, 11)));
      }
    }
    close(block);
  };
  parameters("SOLUTION/ESTIMATE", "___ESTIMATED_VALUE___", false);
  if (s.writeApriori) parameters("SOLUTION/APRIORI", "____APRIORI_VALUE____", true);

  if (withMatrix) {
    const std::string block = "SOLUTION/MATRIX_ESTIMATE L COVA";
    open(block, "*PARA1 PARA2 ____PARA2+0__________ ____PARA2+1__________ ____PARA2+2__________");
    for (std::size_t r = 0; r < 3 * n; ++r)
      for (std::size_t c = 0; c <= r; c += 3) {
        std::string l = fmt::format(" {:5d} {:5d}", r + 1, c + 1);
        for (std::size_t k = c; k < std::min(c + 3, r + 1); ++k) {
          const double v = s.covariance(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(k));
          if (!std::isfinite(v)) throw Error("SINEX writer: covariance is not finite");
          l += fmt::format(" {}", eNumber(v, 14, 21));
        }
        line(l);
      }
    close(block);
  }
  line(kRule);
  line("%ENDSNX");
  return o;
}

void writeSinex(const std::filesystem::path& path, const SinexSolutionOut& s) {
  writeFileAtomically(path, formatSinex(s));
}

}  // namespace michi::io
