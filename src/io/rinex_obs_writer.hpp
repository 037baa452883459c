#pragma once
// RINEX 3.04 observation writer (IGS/RTCM RINEX 3.04, 2018, section 5 and Tables A1-A3): the
// header records of Table A2 that a GPS/QZSS file needs, then one epoch record per ObsEpoch.
//
// Header (columns 1-60 content, 61-80 label, Table A2):
//   RINEX VERSION / TYPE   F9.2,11X,A1,19X,A1,19X        "3.04", 'O', system ('M' when mixed)
//   PGM / RUN BY / DATE    A20,A20,A20                   date "yyyymmdd hhmmss UTC"
//   COMMENT                A60 (header.comments)
//   MARKER NAME            A60;  MARKER NUMBER A20;  MARKER TYPE A20 (3.04: mandatory)
//   OBSERVER / AGENCY      A20,A40
//   REC # / TYPE / VERS    3A20;  ANT # / TYPE 2A20
//   APPROX POSITION XYZ    3F14.4;  ANTENNA: DELTA H/E/N 3F14.4
//   SYS / # / OBS TYPES    A1,2X,I3,13(1X,A3), continuation lines 6X,13(1X,A3)
//   SIGNAL STRENGTH UNIT   A20 (optional: written when options.signalStrengthUnit is set)
//   INTERVAL               F10.3 (when header.interval_s > 0)
//   TIME OF FIRST OBS      5I6,F13.7,5X,A3
//   SYS / PHASE SHIFT      A1,1X,A3,1X,F8.5 per phase type (3.04: mandatory; the shifts of
//                          options.phaseShifts, default 0.00000 for every phase type written)
//   LEAP SECONDS           I6 (when header.leapSeconds != 0)
//   END OF HEADER
// GLONASS SLOT / FRQ # and GLONASS COD/PHS/BIS are not written (GLONASS files are not written).
// Epoch record (Table A3): "> yyyy mm dd hh mm ss.sssssss  f nnn" A1,1X,I4,4(1X,I2.2),F11.7,2X,I1,
// I3,6X,F15.12 (receiver clock offset, when hasClockOffset); observation records A3 then per
// type F14.3,I1,I1 (value, LLI, SSI; blank when NaN / 0), trailing blanks removed (RINEX 3.04
// section 5.2.1 allows it). Epochs in header.timeScale.
#include <filesystem>
#include <map>
#include <string>

#include "io/rinex_obs.hpp"
#include "time/time_scales.hpp"

namespace michi::io {

struct RinexObsWriteOptions {
  std::string program = "michi";
  std::string runBy;
  std::string date;             // "yyyymmdd hhmmss UTC" (caller's choice: reproducible files)
  std::string markerType = "GEODETIC";
  std::string observer, agency;
  std::string signalStrengthUnit;  // "DBHZ" or empty (record omitted)
  // Phase shift corrections applied, per system and phase type ("L2L" -> 0.0); a phase type of
  // the header absent here is written with 0.00000.
  std::map<char, std::map<std::string, double>> phaseShifts;
  bool gzip = false;            // writeRinexObs: gzip the text (zlib, deterministic: no mtime)
};

// The file text. Throws Error for more than 999 observation types of a system or a satellite
// whose value count differs from its system's types.
std::string formatRinexObs(const RinexObsData& data, const time::TimeScales& scales,
                           const RinexObsWriteOptions& options = {});
// Writes formatRinexObs (gzip when options.gzip) through writeFileAtomically.
void writeRinexObs(const std::filesystem::path& path, const RinexObsData& data,
                   const time::TimeScales& scales, const RinexObsWriteOptions& options = {});

// gzip (RFC 1952) of a text in memory, MTIME 0: the same text gives the same bytes.
std::string gzipText(const std::string& text);

}  // namespace michi::io
