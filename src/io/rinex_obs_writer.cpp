// RINEX 3.04 observation writer (rinex_obs_writer.hpp; RINEX 3.04 Tables A2 and A3).
#include "io/rinex_obs_writer.hpp"

#include <fmt/format.h>
#include <zlib.h>

#include <cmath>
#include <set>

#include "core/atomic_file.hpp"
#include "core/error.hpp"

namespace michi::io {

namespace {

std::string headerLine(const std::string& content, const std::string& label) {
  return fmt::format("{:<60.60}{:<20}\n", content, label);
}

char systemOf(const RinexObsData& d) {
  std::set<char> systems;
  for (const auto& [sys, types] : d.header.obsTypes) systems.insert(sys);
  if (systems.size() == 1) return *systems.begin();
  return 'M';
}

// Civil time with the seconds rounded to 1e-7 s (F11.7 / F13.7), carried into the minute when
// they round to 60.
time::CivilTime civilOf(const time::TimeScales& scales, const time::Epoch& t, time::TimeScale scale) {
  time::CivilTime c = scales.toCivil(t, scale);
  if (std::round(c.second * 1e7) >= 60e7) c = scales.toCivil(t + (60.0 - c.second), scale);
  c.second = std::round(c.second * 1e7) / 1e7;
  return c;
}

// SYS / # / OBS TYPES: A1,2X,I3,13(1X,A3), continuation 6X,13(1X,A3).
std::string obsTypesRecords(char sys, const std::vector<std::string>& types) {
  if (types.size() > 999) throw Error(fmt::format("RINEX obs writer: {} has {} observation types (max 999)", sys, types.size()));
  std::string out;
  std::string content = fmt::format("{}  {:3d}", sys, types.size());
  for (std::size_t i = 0; i < types.size(); ++i) {
    if (i > 0 && i % 13 == 0) {
      out += headerLine(content, "SYS / # / OBS TYPES");
      content = std::string(6, ' ');
    }
    content += fmt::format(" {:<3.3}", types[i]);
  }
  return out + headerLine(content, "SYS / # / OBS TYPES");
}

std::string vec3(const Eigen::Vector3d& v) {
  return fmt::format("{:14.4f}{:14.4f}{:14.4f}", v(0), v(1), v(2));
}

std::string header(const RinexObsData& d, const time::TimeScales& scales,
                   const RinexObsWriteOptions& o) {
  const RinexObsHeader& h = d.header;
  std::string out;
  out += headerLine(fmt::format("{:9.2f}{:11}{:<20}{:1}", 3.04, "", "OBSERVATION DATA", systemOf(d)),
                    "RINEX VERSION / TYPE");
  out += headerLine(fmt::format("{:<20.20}{:<20.20}{:<20.20}", o.program, o.runBy, o.date),
                    "PGM / RUN BY / DATE");
  for (const auto& c : h.comments) out += headerLine(c, "COMMENT");
  out += headerLine(h.markerName, "MARKER NAME");
  if (!h.markerNumber.empty()) out += headerLine(fmt::format("{:<20.20}", h.markerNumber), "MARKER NUMBER");
  out += headerLine(fmt::format("{:<20.20}", o.markerType), "MARKER TYPE");
  out += headerLine(fmt::format("{:<20.20}{:<40.40}", o.observer, o.agency), "OBSERVER / AGENCY");
  out += headerLine(fmt::format("{:<20.20}{:<20.20}{:<20.20}", h.receiverNumber, h.receiverType,
                                h.receiverVersion),
                    "REC # / TYPE / VERS");
  out += headerLine(fmt::format("{:<20.20}{:<20.20}", h.antennaSerial, h.antennaType), "ANT # / TYPE");
  out += headerLine(vec3(h.approxPosition_m), "APPROX POSITION XYZ");
  out += headerLine(vec3(h.antennaDeltaHEN_m), "ANTENNA: DELTA H/E/N");
  for (const auto& [sys, types] : h.obsTypes) out += obsTypesRecords(sys, types);
  if (!o.signalStrengthUnit.empty())
    out += headerLine(fmt::format("{:<20.20}", o.signalStrengthUnit), "SIGNAL STRENGTH UNIT");
  if (h.interval_s > 0) out += headerLine(fmt::format("{:10.3f}", h.interval_s), "INTERVAL");
  const time::Epoch first = h.hasFirstObs ? h.firstObs : (d.epochs.empty() ? time::Epoch() : d.epochs.front().epoch);
  const time::CivilTime c = civilOf(scales, first, h.timeScale);
  const std::string ts = h.timeSystem.empty() ? "GPS" : h.timeSystem;
  out += headerLine(fmt::format("{:6d}{:6d}{:6d}{:6d}{:6d}{:13.7f}{:5}{:<3.3}", c.year, c.month,
                                c.day, c.hour, c.minute, c.second, "", ts),
                    "TIME OF FIRST OBS");
  // SYS / PHASE SHIFT: A1,1X,A3,1X,F8.5 (one record per phase type; no satellite list: all).
  for (const auto& [sys, types] : h.obsTypes) {
    const auto shifts = o.phaseShifts.find(sys);
    for (const auto& t : types) {
      if (t.empty() || t[0] != 'L') continue;
      double v = 0.0;
      if (shifts != o.phaseShifts.end())
        if (auto it = shifts->second.find(t); it != shifts->second.end()) v = it->second;
      out += headerLine(fmt::format("{} {:<3.3} {:8.5f}", sys, t, v), "SYS / PHASE SHIFT");
    }
  }
  if (h.leapSeconds != 0) out += headerLine(fmt::format("{:6d}", h.leapSeconds), "LEAP SECONDS");
  out += headerLine("", "END OF HEADER");
  return out;
}

void rtrim(std::string& s) {
  while (!s.empty() && s.back() == ' ') s.pop_back();
}

// "> yyyy mm dd hh mm ss.sssssss  f nnn      clock" (A1,1X,I4,4(1X,I2.2),F11.7,2X,I1,I3,6X,F15.12).
std::string epochRecord(const ObsEpoch& e, const time::TimeScales& scales, time::TimeScale scale) {
  const time::CivilTime c = civilOf(scales, e.epoch, scale);
  std::string out = fmt::format("> {:4d} {:02d} {:02d} {:02d} {:02d}{:11.7f}  {:1d}{:3d}", c.year,
                                c.month, c.day, c.hour, c.minute, c.second, e.flag, e.sats.size());
  if (e.hasClockOffset) out += fmt::format("{:6}{:15.12f}", "", e.receiverClockOffset_s);
  return out + "\n";
}

std::string satRecord(const SatObs& s, std::size_t nTypes) {
  if (s.values.size() != nTypes)
    throw Error(fmt::format("RINEX obs writer: {} has {} values, its system {} types", s.sat,
                            s.values.size(), nTypes));
  std::string line = fmt::format("{:<3.3}", s.sat);
  for (std::size_t i = 0; i < s.values.size(); ++i) {
    const double v = s.values[i];
    if (std::isnan(v)) {
      line += std::string(16, ' ');
      continue;
    }
    if (std::abs(v) >= 1e10) throw Error(fmt::format("RINEX obs writer: {} value {} does not fit F14.3", s.sat, v));
    const std::uint8_t lli = i < s.lli.size() ? s.lli[i] : 0;
    const std::uint8_t ssi = i < s.ssi.size() ? s.ssi[i] : 0;
    line += fmt::format("{:14.3f}", v);
    line += lli ? static_cast<char>('0' + lli % 10) : ' ';
    line += ssi ? static_cast<char>('0' + ssi % 10) : ' ';
  }
  rtrim(line);
  return line + "\n";
}

}  // namespace

std::string formatRinexObs(const RinexObsData& data, const time::TimeScales& scales,
                           const RinexObsWriteOptions& options) {
  std::string out = header(data, scales, options);
  out.reserve(out.size() + data.epochs.size() * 2000);
  for (const auto& e : data.epochs) {
    out += epochRecord(e, scales, data.header.timeScale);
    for (const auto& s : e.sats) {
      const auto it = data.header.obsTypes.find(s.system());
      if (it == data.header.obsTypes.end())
        throw Error(fmt::format("RINEX obs writer: {} of a system without SYS / # / OBS TYPES", s.sat));
      out += satRecord(s, it->second.size());
    }
  }
  return out;
}

std::string gzipText(const std::string& text) {
  z_stream z{};
  // windowBits 15 + 16: a gzip wrapper with the default header (MTIME 0, no name).
  if (deflateInit2(&z, Z_BEST_COMPRESSION, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) != Z_OK)
    throw Error("gzip: deflateInit2 failed");
  std::string out(deflateBound(&z, static_cast<uLong>(text.size())) + 64, '\0');
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(text.data()));
  z.avail_in = static_cast<uInt>(text.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = static_cast<uInt>(out.size());
  const int rc = deflate(&z, Z_FINISH);
  const std::size_t n = z.total_out;
  deflateEnd(&z);
  if (rc != Z_STREAM_END) throw Error("gzip: deflate did not finish");
  out.resize(n);
  return out;
}

void writeRinexObs(const std::filesystem::path& path, const RinexObsData& data,
                   const time::TimeScales& scales, const RinexObsWriteOptions& options) {
  const std::string text = formatRinexObs(data, scales, options);
  writeFileAtomically(path, options.gzip ? gzipText(text) : text);
}

}  // namespace michi::io
