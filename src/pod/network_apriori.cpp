#include "pod/network_apriori.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <atomic>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/parallel.hpp"
#include "io/sp3.hpp"
#include "pod/broadcast_apriori.hpp"
#include "pod/dynamics.hpp"
#include "pod/parameter_selection.hpp"
#include "pod/precise_orbit.hpp"

namespace michi::pod::detail {

namespace {

// The a priori SP3 files, or the broadcast orbits of RINEX navigation files sampled over the
// arc as one SP3 (pod/broadcast_apriori.hpp); the kind is told by content, not by name.
std::vector<io::Sp3Data> aprioriFiles(const std::vector<std::filesystem::path>& paths, const PodOptions& opt,
                                      const io::AntennaCatalogue& antennas,
                                      const NetworkOrbits& orbits, const time::TimeScales& scales,
                                      PodResult& res, StepTimer& step) {
  std::vector<std::filesystem::path> nav;
  std::vector<io::Sp3Data> files;
  for (const auto& f : paths) {
    if (isNavigationFile(f)) nav.push_back(f);
    else files.push_back(io::readSp3(f, scales, io::Sp3Mode::Lenient));
  }
  if (nav.empty()) return files;
  if (!files.empty())
    throw Error("pod --apriori: give either SP3 files or RINEX navigation files, not both");
  BroadcastSampling smp;
  smp.from = orbits.arcStart();
  smp.to = orbits.arcStart() + opt.arc_h * 3600.0;
  smp.interval_s = 300.0;
  smp.systems = opt.station.systems;
  smp.antennas = &antennas;
  BroadcastApriori b = broadcastApriori(nav, smp, scales);
  for (auto& w : b.warnings) res.warnings.push_back("broadcast a priori: " + w);
  if (!b.withoutPco.empty())
    res.warnings.push_back(fmt::format("broadcast a priori: no ANTEX PCO for {}: antenna phase centre kept "
                                       "(~1 m radial a priori error, estimated)", fmt::join(b.withoutPco, " ")));
  step.count("broadcast ephemerides", static_cast<double>(b.ephemerides));
  step.count("unhealthy ephemerides", static_cast<double>(b.unhealthy));
  files.push_back(std::move(b.orbits));
  return files;
}

// One a priori source (SP3 files or navigation files): positions in GCRS and clock records.
struct AprioriSamples {
  PreciseOrbits orbits;
  std::map<std::string, ClockSamples> clocks;
};

AprioriSamples aprioriSamples(const std::vector<std::filesystem::path>& paths, const PodOptions& opt,
                              const force::EnvironmentProvider& env, const io::AntennaCatalogue& antennas,
                              const NetworkOrbits& orbits, PodResult& res, StepTimer& step) {
  const auto& scales = env.timeScales();
  std::vector<io::Sp3Data> files = aprioriFiles(paths, opt, antennas, orbits, scales, res, step);
  std::vector<const io::Sp3Data*> ptr;
  for (const auto& f : files) ptr.push_back(&f);
  std::sort(ptr.begin(), ptr.end(), [](auto* a, auto* b) { return a->header.firstEpoch < b->header.firstEpoch; });
  const time::Epoch first = ptr.front()->epochs.front().time, last = ptr.back()->epochs.back().time;
  // The a priori must be of the arc or end just before it (the previous day's product): the
  // environment of the run covers no more, and a fit extrapolated over days is no a priori.
  const auto iso = [&](const time::Epoch& t) { return scales.iso(t, time::TimeScale::GPST, 0); };
  if (last < orbits.arcStart() - 36 * 3600.0 || orbits.arcEnd() < first)
    throw Error(fmt::format("pod: the a priori orbits ({}{}) cover {} .. {}, not the arc {} .. {}: "
                            "give SP3 files of the day or of the day before",
                            paths.front().string(), paths.size() > 1 ? ", ..." : "",
                            iso(first), iso(last), iso(orbits.arcStart()), iso(orbits.arcEnd())));
  AprioriSamples out{preciseOrbitsInGcrs(ptr, env, first, last), {}};
  for (const auto* f : ptr)
    for (const auto& e : f->epochs)
      for (const auto& r : e.records)
        if (r.clock_s && !r.clockEvent) {
          auto& c = out.clocks[r.sat];
          if (!c.t.empty() && !(c.t.back() < e.time)) continue;  // midnight epoch in both files
          c.t.push_back(e.time);
          c.clock_s.push_back(*r.clock_s);
        }
  return out;
}

}  // namespace

// The a priori orbits and clocks: the dynamic model fitted to the a priori SP3 (or sampled
// broadcast) positions and propagated over the arc (2 threads), clocks from their clock records.
void aprioriOrbits(const PodInputs& in, const PodOptions& opt, const Config& config,
                   const std::filesystem::path& dataDir, const force::EnvironmentProvider& env,
                   const io::AntennaCatalogue& antennas, NetworkOrbits& orbits, PodResult& res,
                   StepTimer& step) {
  // A long arc's positions must be a precise product's: broadcast orbits are metres off.
  if (opt.longArc_h > 0)
    for (const auto& f : in.apriori)
      if (isNavigationFile(f))
        throw Error(fmt::format("pod: a long arc (pod.long_arc_h / --long-arc {}) needs an SP3 a priori (a previous "
                                "day's product) for the positions before the day, not the navigation file {}",
                                opt.longArc_h, f.string()));
  AprioriSamples a = aprioriSamples(in.apriori, opt, env, antennas, orbits, res, step);
  std::set<std::string> fromFallback;
  if (!in.aprioriFallback.empty()) {
    // The fallback gives the satellites that the a priori lacks (a campaign's previous arc
    // without a satellite left out that day), never a second set of samples for one satellite.
    AprioriSamples fb = aprioriSamples(in.aprioriFallback, opt, env, antennas, orbits, res, step);
    std::vector<std::string> added;
    for (auto& [prn, smp] : fb.orbits.samples)
      if (const auto it = a.orbits.samples.find(prn); it == a.orbits.samples.end() || it->second.size() < 8) {
        a.orbits.samples[prn] = std::move(smp);
        a.clocks[prn] = std::move(fb.clocks[prn]);
        added.push_back(prn);
        fromFallback.insert(prn);
      }
    if (!added.empty())
      res.warnings.push_back(fmt::format("a priori of {} from the fallback ({}){}", fmt::join(added, " "),
                                         in.aprioriFallback.front().string(),
                                         opt.longArc_h > 0 ? ", without long-arc positions" : ""));
    step.count("from the fallback", static_cast<double>(added.size()));
  }
  const PreciseOrbits& samples = a.orbits;
  std::map<std::string, ClockSamples>& clocks = a.clocks;
  std::vector<std::string> sats;
  for (const auto& [prn, s] : samples.samples) {
    const bool wanted = in.satellites.empty()
                            ? opt.station.systems.find(prn[0]) != std::string::npos
                            : std::find(in.satellites.begin(), in.satellites.end(), prn) != in.satellites.end();
    if (wanted) sats.push_back(prn);
  }
  const DynamicsFactory factory(DynamicsOptions::fromConfig(config, dataDir), dataDir, env);
  const std::vector<ParameterSigma> sigmas = parseParameterSigmas(opt.parameterSigmas);
  OrbitFitOptions fit;
  fit.sigma_m = config.section("fit").getDouble("sigma_m");
  fit.propagation.rtol = config.section("fit").getDouble("rtol");
  std::mutex m;
  std::atomic<int> done{0};
  parallelFor(sats.size(), opt.threads, [&](std::size_t i) {
    const std::string& prn = sats[i];
    const std::string srp = prn[0] == 'J' ? opt.srpQzss : opt.srpGps;
    const auto& smp = samples.samples.at(prn);
    try {
      // The spans set the empirical-acceleration pieces (force/empirical_acceleration.hpp:
      // the first and last extend beyond them): those of the fit over its samples, those of
      // the estimation over the arc (a span with margins would add a 20-minute piece).
      SatelliteDynamics ad = factory.make(prn, smp.front().epoch, smp.back().epoch, srp);
      SatelliteDynamics bd = factory.make(prn, orbits.dynamicsStart(), orbits.arcEnd(), srp);
      NetworkOrbits one(orbits.grid(), env, fit.propagation);
      // Only the a priori's own positions observe a long arc, never a fallback's.
      if (!fromFallback.count(prn)) one.setLongArc(orbits.longArcBefore_s(), orbits.longArcUntil());
      one.addSatellite(prn, std::move(ad), smp, clocks[prn], std::move(bd), fit, sigmas,
                       opt.forceApriori == "fit");
      std::lock_guard<std::mutex> lock(m);
      orbits.satellites()[prn] = std::move(one.satellites().at(prn));
    } catch (const Error& e) {
      std::lock_guard<std::mutex> lock(m);
      res.warnings.push_back(fmt::format("{}: no dynamic model ({}): left out", prn, e.what()));
    }
    step.say(fmt::format("  a priori orbit {} ({}/{})", prn, ++done, sats.size()));
  });
  std::size_t used = 0;
  for (const auto& [prn, s] : orbits.satellites()) {
    if (s.skip.empty()) ++used;
    else res.warnings.push_back(prn + ": " + s.skip);
  }
  step.count("satellites", static_cast<double>(used));
  step.count("left out", static_cast<double>(orbits.satellites().size() - used));
  if (used == 0)
    throw Error(fmt::format("pod: no satellite has a usable a priori orbit from {}{}",
                            in.apriori.front().string(),
                            res.warnings.empty() ? "" : " (" + res.warnings.back() + ")"));
}


}  // namespace michi::pod::detail
