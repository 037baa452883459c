#include "pod/arc_inputs.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <regex>
#include <sstream>

#include "core/error.hpp"
#include "io/inspect.hpp"

namespace michi::pod {

namespace {

std::string upper(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::toupper(c); });
  return s;
}

// "  2020     6    25     0     0    0.0000000     GPS         TIME OF FIRST OBS" (RINEX 3.05
// Table A2: 5I6, F13.7, 5X, A3; the same columns in RINEX 2.11 Table A1).
time::Epoch headerTime(const std::string& line, const std::string& file, std::size_t no,
                       const time::TimeScales& scales) {
  time::CivilTime c;
  std::istringstream in(line.substr(0, 43));
  if (!(in >> c.year >> c.month >> c.day >> c.hour >> c.minute >> c.second))
    throw InputError(file, no, "expected year month day hour minute second in columns 1-43 of " + line.substr(60));
  const std::string sys = line.size() >= 51 ? line.substr(48, 3) : "";
  time::TimeScale scale = time::TimeScale::GPST;
  if (sys == "UTC" || sys == "GLO") scale = time::TimeScale::UTC;
  else if (sys == "BDT") scale = time::TimeScale::BDT;
  return scales.fromCivil(c, scale);
}

// The file period of an IGS long name ("..._20201770000_01D_30S_MO.rnx"), in s, or 0.
double longNamePeriod_s(const std::string& name) {
  static const std::regex re("^[A-Z0-9]{9}_[A-Z]_[0-9]{11}_([0-9]{2})([MHDY])_");
  std::smatch m;
  if (!std::regex_search(name, m, re)) return 0.0;
  const double n = std::stod(m[1].str());
  switch (m[2].str()[0]) {
    case 'M': return 60.0 * n;
    case 'H': return 3600.0 * n;
    case 'D': return 86400.0 * n;
    default: return 365.25 * 86400.0 * n;
  }
}

}  // namespace

ObservationSpan observationSpan(const std::filesystem::path& file, const time::TimeScales& scales) {
  ObservationSpan s;
  s.file = file;
  s.station = upper(file.filename().string().substr(0, 4));
  std::error_code ec;
  s.bytes = std::filesystem::file_size(file, ec);
  std::istringstream head(io::fileHead(file, 256 * 1024));
  std::string line;
  bool first = false, last = false;
  for (std::size_t no = 1; std::getline(head, line); ++no) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string label = line.size() > 60 ? line.substr(60) : "";
    if (label.rfind("TIME OF FIRST OBS", 0) == 0) {
      s.start = headerTime(line, file.string(), no, scales);
      first = true;
    } else if (label.rfind("TIME OF LAST OBS", 0) == 0) {
      s.end = headerTime(line, file.string(), no, scales) + 1.0;  // the end is excluded
      last = true;
    } else if (label.rfind("END OF HEADER", 0) == 0) {
      break;
    }
  }
  if (!first) throw InputError(file.string(), 0, "no TIME OF FIRST OBS in the header (RINEX: mandatory)");
  if (!last) {
    const double p = longNamePeriod_s(file.filename().string());
    s.end = s.start + (p > 0 ? p : 86400.0);
  }
  return s;
}

ArcSelection selectArcFiles(const std::vector<std::filesystem::path>& files,
                            const time::Epoch& dayStart, double arc_h, double interval_s,
                            const time::TimeScales& scales) {
  ArcSelection a;
  a.dayStart = dayStart;
  a.requested_h = arc_h;
  const double margin = 0.5 * (arc_h - 24.0) * 3600.0;
  const time::Epoch wantStart = dayStart - margin, wantEnd = dayStart + 86400.0 + margin;
  std::map<std::string, std::vector<ObservationSpan>> by;
  for (const auto& f : files) {
    try {
      ObservationSpan s = observationSpan(f, scales);
      if (s.end <= wantStart || !(s.start < wantEnd)) {
        a.warnings.push_back(fmt::format("{}: {} .. {} is outside the arc: not used", f.filename().string(),
                                         scales.iso(s.start, time::TimeScale::GPST, 0), scales.iso(s.end, time::TimeScale::GPST, 0)));
        continue;
      }
      by[s.station].push_back(std::move(s));
    } catch (const std::exception&) {
      // Unreadable header: kept as a day-D file, so that reading it reports file and line.
      by[upper(f.filename().string().substr(0, 4))].push_back({f, upper(f.filename().string().substr(0, 4)), dayStart, dayStart + 86400.0, 0});
    }
  }
  time::Epoch first = wantEnd, last = wantStart;
  for (auto& [sta, spans] : by) {
    // Larger first, so that of two overlapping files the larger stays.
    std::sort(spans.begin(), spans.end(), [](const auto& x, const auto& y) { return x.bytes > y.bytes; });
    std::vector<ObservationSpan> kept;
    for (const auto& s : spans) {
      const auto over = std::find_if(kept.begin(), kept.end(), [&](const auto& k) { return s.start < k.end && k.start < s.end; });
      if (over != kept.end()) {
        a.warnings.push_back(fmt::format("{}: {} left out, {} is the larger file of the station", sta,
                                         s.file.string(), over->file.filename().string()));
        continue;
      }
      kept.push_back(s);
    }
    std::sort(kept.begin(), kept.end(), [](const auto& x, const auto& y) { return x.start < y.start; });
    for (const auto& k : kept) {
      a.stations[sta].push_back(k.file);
      first = std::min(first, k.start);
      last = std::max(last, k.end);
    }
  }
  // The arc the files cover, never inside day D, on the interval grid from 00:00.
  auto onGrid = [&](const time::Epoch& t, bool up) {
    const double k = (t - dayStart) / interval_s;
    return dayStart + interval_s * (up ? std::ceil(k - 1e-9) : std::floor(k + 1e-9));
  };
  a.start = std::min(std::max(wantStart, onGrid(first, true)), dayStart);
  a.end = std::max(std::min(wantEnd, onGrid(last, false)), dayStart + 86400.0);
  if (margin > 0 && a.start > wantStart)
    a.warnings.push_back(fmt::format("no observations of the previous day before {}: the arc starts at {} ({:.1f} h instead of {:.1f} h)",
                                     scales.iso(a.start, time::TimeScale::GPST, 0), scales.iso(a.start, time::TimeScale::GPST, 0), a.hours(), arc_h));
  if (margin > 0 && a.end < wantEnd)
    a.warnings.push_back(fmt::format("no observations of the next day after {}: the arc ends there ({:.1f} h instead of {:.1f} h)",
                                     scales.iso(a.end, time::TimeScale::GPST, 0), a.hours(), arc_h));
  return a;
}

io::RinexObsData mergeObservations(std::vector<io::RinexObsData> parts) {
  if (parts.empty()) throw Error("mergeObservations: no file");
  io::RinexObsData out = std::move(parts.front());
  for (std::size_t p = 1; p < parts.size(); ++p) {
    io::RinexObsData& d = parts[p];
    // Value index of the part -> index in out, per system (-1: not in the first file).
    std::map<char, std::vector<int>> map;
    for (const auto& [sys, types] : d.header.obsTypes)
      for (const auto& t : types) map[sys].push_back(out.header.obsIndex(sys, t));
    for (auto& e : d.epochs) {
      if (!out.epochs.empty() && !(out.epochs.back().epoch < e.epoch)) continue;
      for (auto& s : e.sats) {
        const auto it = map.find(s.system());
        const std::size_t n = out.header.obsTypes[s.system()].size();
        io::SatObs m{s.sat, std::vector<double>(n, std::nan("")), std::vector<std::uint8_t>(n, 0), std::vector<std::uint8_t>(n, 0)};
        for (std::size_t i = 0; it != map.end() && i < s.values.size() && i < it->second.size(); ++i) {
          const int j = it->second[i];
          if (j < 0) continue;
          m.values[j] = s.values[i];
          if (i < s.lli.size()) m.lli[j] = s.lli[i];
          if (i < s.ssi.size()) m.ssi[j] = s.ssi[i];
        }
        s = std::move(m);
      }
      out.epochs.push_back(std::move(e));
    }
    for (auto& pr : d.problems) out.problems.push_back(std::move(pr));
    for (const auto& [k, v] : d.skippedCounts) out.skippedCounts[k] += v;
    for (const auto& [sys, idx] : map)
      if (std::count(idx.begin(), idx.end(), -1) > 0) out.skippedCounts["types not in the first file of the station"] += 1;
  }
  return out;
}

std::size_t clipToWindow(io::RinexObsData& data, const std::optional<time::Epoch>& from,
                         const std::optional<time::Epoch>& to) {
  const auto outside = [&](const time::Epoch& t) { return (from && t < *from) || (to && !(t < *to)); };
  const std::size_t before = data.epochs.size();
  std::erase_if(data.epochs, [&](const io::ObsEpoch& e) { return outside(e.epoch); });
  std::erase_if(data.cycleSlipRecords, [&](const io::ObsEpoch& e) { return outside(e.epoch); });
  std::erase_if(data.events, [&](const io::ObsEvent& e) { return e.hasEpoch && outside(e.epoch); });
  return before - data.epochs.size();
}

}  // namespace michi::pod
