#include "pod/broadcast_apriori.hpp"

#include <fmt/format.h>

#include <Eigen/Core>
#include <algorithm>
#include <map>
#include <set>

#include "core/error.hpp"
#include "io/broadcast_orbit.hpp"
#include "io/rinex_nav.hpp"
#include "obs/antenna_correction.hpp"

namespace michi::pod {

bool isNavigationFile(const std::filesystem::path& path) {
  static const io::FormatInspector nav = io::rinexNavInspector();
  // The name is not looked at: an SP3 named *.rnx or a navigation file named *.sp3 is what its
  // content says.
  return nav.detect(std::filesystem::path("content"), io::fileHead(path, 2048));
}

namespace {

// The ionosphere-free z offset of the satellite antenna at t (m), if ANTEX has it.
std::optional<double> pcoZ(const io::AntennaCatalogue* antennas, const std::string& prn,
                           const time::Epoch& t) {
  if (!antennas) return std::nullopt;
  const io::Antenna* a = antennas->satellite(prn, t);
  if (!a) return std::nullopt;
  obs::IfPatternSource source;
  const Eigen::Vector3d pco = obs::satellitePcoIf_body(*a, prn[0], &source);
  if (!source.complete()) return std::nullopt;
  return pco.z();
}

std::string fileList(const std::vector<std::filesystem::path>& files) {
  std::string s;
  for (const auto& f : files) s += (s.empty() ? "" : ", ") + f.string();
  return s;
}

}  // namespace

BroadcastApriori broadcastApriori(const std::vector<std::filesystem::path>& files,
                                  const BroadcastSampling& smp, const time::TimeScales& scales) {
  BroadcastApriori out;
  std::map<std::string, std::vector<io::NavEphemeris>> bySat;
  for (const auto& f : files) {
    const io::RinexNavData nav = io::readRinexNav(f);
    for (const auto& e : nav.ephemerides) {
      if (smp.systems.find(e.sat[0]) == std::string::npos) continue;
      ++out.ephemerides;
      out.unhealthy += !e.healthy();
      bySat[e.sat].push_back(e);
    }
  }
  if (out.ephemerides == 0)
    throw InputError(fileList(files), 0,
                     fmt::format("no {} LNAV ephemeris in the navigation file(s): expected GPS (G) "
                                 "or QZSS (J) broadcast orbit records", smp.systems));
  auto& h = out.orbits.header;
  h.version = 'd';
  h.firstEpoch = smp.from;
  h.interval_s = smp.interval_s;
  h.dataUsed = "BCT";
  h.coordinateSystem = "IGS20";  // WGS84 (G1762) agrees with ITRF at the cm level
  h.orbitType = "BCT";
  h.agency = "BRD";
  h.comments = {"broadcast LNAV orbits (centre of mass: radial ANTEX PCO) and clocks (no "
                "periodic relativity)"};
  std::set<std::string> used;
  std::map<std::string, int> gaps;
  const int n = static_cast<int>(std::floor((smp.to - smp.from) / smp.interval_s + 1e-9)) + 1;
  for (int k = 0; k < n; ++k) {
    io::Sp3Epoch ep;
    ep.time = smp.from + k * smp.interval_s;
    for (const auto& [sat, ephs] : bySat) {
      const io::NavEphemeris* e = io::selectEphemeris(ephs, sat, ep.time);
      if (!e) {
        ++gaps[sat];
        continue;
      }
      const auto p = io::broadcastPosition(*e, ep.time);
      Eigen::Vector3d r(p[0], p[1], p[2]);
      if (const auto z = pcoZ(smp.antennas, sat, ep.time)) r += *z * r.normalized();
      else if (smp.antennas && std::find(out.withoutPco.begin(), out.withoutPco.end(), sat) == out.withoutPco.end())
        out.withoutPco.push_back(sat);
      io::Sp3Record rec;
      rec.sat = sat;
      rec.position_m = std::array<double, 3>{r.x(), r.y(), r.z()};
      rec.clock_s = io::broadcastClock(*e, ep.time, false);
      ep.records.push_back(rec);
      used.insert(sat);
    }
    out.orbits.epochs.push_back(std::move(ep));
  }
  if (used.empty()) {
    time::Epoch first = bySat.begin()->second.front().toe, last = first;
    for (const auto& [sat, ephs] : bySat)
      for (const auto& e : ephs) {
        first = std::min(first, e.toe);
        last = std::max(last, e.toe);
      }
    throw InputError(fileList(files), 0,
                     fmt::format("no healthy ephemeris valid inside the arc {} .. {}: the "
                                 "ephemerides have Toe {} .. {} (a navigation file of another day?)",
                                 scales.iso(smp.from, time::TimeScale::GPST, 0),
                                 scales.iso(smp.to, time::TimeScale::GPST, 0),
                                 scales.iso(first, time::TimeScale::GPST, 0),
                                 scales.iso(last, time::TimeScale::GPST, 0)));
  }
  for (const auto& sat : used) h.satellites.push_back({sat, 0});
  for (const auto& [sat, g] : gaps)
    if (used.count(sat) && g > 0)
      out.warnings.push_back(fmt::format("{}: no valid healthy ephemeris at {} of {} epochs", sat, g, n));
  h.numberOfEpochs = n;
  return out;
}

}  // namespace michi::pod
