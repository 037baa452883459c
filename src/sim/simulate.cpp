// michi simulate: set-up (stations, satellites, truth clocks), the stations in parallel, and the
// files of DIR/obs, DIR/truth and DIR/apriori (simulate.hpp).
#include "sim/simulate.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <set>
#include <thread>

#include "attitude/satellite_catalogue.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "io/blq.hpp"
#include "io/ngs_antenna.hpp"
#include "io/rinex_clock.hpp"
#include "io/rinex_obs_writer.hpp"
#include "io/sinex.hpp"
#include "io/sp3.hpp"
#include "obs/antenna_correction.hpp"
#include "obs/gnss_signals.hpp"
#include "sim/apriori_orbit.hpp"
#include "sim/random.hpp"
#include "sim/station_simulation.hpp"

namespace michi::sim {

using detail::Grid;
using detail::SatelliteTruth;
using detail::StationResult;
using detail::StationSetup;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string iso(const time::TimeScales& s, const time::Epoch& e) { return s.iso(e, time::TimeScale::GPST, 1); }

// "yyyymmdd hhmmss UTC" of an epoch (PGM / RUN BY / DATE). The files carry the end of the
// simulated span, not the wall clock, so that a seed reproduces them byte for byte.
std::string fileDate(const time::TimeScales& s, const time::Epoch& e) {
  const time::CivilTime c = s.toCivil(e, time::TimeScale::UTC);
  return fmt::format("{:04d}{:02d}{:02d} {:02d}{:02d}{:02d} UTC", c.year, c.month, c.day, c.hour,
                     c.minute, static_cast<int>(c.second));
}

// ---- stations ---------------------------------------------------------------------------------

std::vector<std::string> selectSites(const io::SinexData& snx, const SimulationInputs& in,
                                     const time::Epoch& t) {
  std::vector<std::string> codes;
  if (!in.sites.empty()) {
    for (const auto& s : in.sites) {
      std::string c = s.substr(0, 4);
      std::transform(c.begin(), c.end(), c.begin(), ::toupper);
      if (!snx.positionAt(c, t, true))
        throw InputError(in.stations.string(), 0, "station " + c + " has no position in the SINEX");
      codes.push_back(c);
    }
    return codes;
  }
  for (const auto& site : snx.sites)
    if (snx.positionAt(site.code, t, true)) codes.push_back(site.code);
  if (in.maxStations > 0 && codes.size() > static_cast<std::size_t>(in.maxStations))
    codes.resize(static_cast<std::size_t>(in.maxStations));
  return codes;
}

struct StationInputs {
  const io::SinexData& snx;
  const io::AntennaCatalogue& antennas;
  const std::vector<std::pair<std::filesystem::path, std::map<std::string, io::OceanLoadingCoefficients>>>& blq;
};

StationSetup stationSetup(const StationInputs& in, const std::string& code, const time::Epoch& t) {
  StationSetup s;
  s.code = code;
  s.longName = code + "00XXX";  // IGS 9-character name; the country is not in the SINEX
  s.position = *in.snx.positionAt(code, t, true);
  s.geodetic = frames::ecefToGeodetic(s.position);
  if (const io::SinexSite* site = in.snx.site(code)) s.domes = site->domes;
  if (const io::SinexReceiver* r = in.snx.receiverAt(code, t)) {
    s.receiverType = r->type;
    s.receiverSerial = r->serial;
    s.receiverFirmware = r->firmware;
  }
  if (const io::SinexAntenna* a = in.snx.antennaAt(code, t)) {
    s.antennaTypeRadome = a->typeAndRadome;
    s.antennaSerial = a->serial;
  }
  if (const io::SinexEccentricity* e = in.snx.eccentricityAt(code, t)) {
    if (e->reference == "XYZ") {
      const Eigen::Vector3d enu = frames::ecefToEnu(s.geodetic, e->values_m);
      s.eccentricityUne = Eigen::Vector3d(enu(2), enu(1), enu(0));
    } else {
      s.eccentricityUne = e->values_m;
    }
  }
  io::AntennaMatch how = io::AntennaMatch::None;
  s.antenna = s.antennaTypeRadome.empty() ? nullptr : in.antennas.receiver(s.antennaTypeRadome, &how);
  s.antennaModel = !s.antenna ? "absent (no PCO/PCV)" : how == io::AntennaMatch::RadomeNone ? "radome NONE" : "exact";
  for (const auto& [file, table] : in.blq)
    if (const auto* c = io::findOceanLoading(table, code)) {
      s.blq = *c;
      s.blqSource = file.filename().string();
      break;
    }
  return s;
}

// ---- satellites -------------------------------------------------------------------------------

// The satellite antenna as PPP picks it (pod/ppp.cpp SatelliteRegistry::setAntenna): the PRN's
// at the epoch, for a QZSS satellite without one QZS-2 (J002).
const io::Antenna* satelliteAntenna(const io::AntennaCatalogue& antennas, const std::string& prn,
                                    const time::Epoch& t) {
  const io::Antenna* a = antennas.satellite(prn, t);
  if (!a && prn[0] == 'J')
    for (const auto& x : antennas.antennas())
      if (x.isSatellite && x.svn == "J002") return &x;
  return a;
}

// Satellite code biases (m, subtracted from the code): zero in the IF combination of the pair
// the product clocks refer to (GPS C1W/C2W, QZSS C1C/C2L), C1C - C1W of +-0.3 ns for GPS;
// fractional phase biases (cycles).
void satelliteBiases(SatelliteTruth& s, std::uint64_t seed) {
  Random r(seed, "satellite " + s.prn);
  const obs::IonosphereFree iff;
  const double d1 = r.uniform(-0.6, 0.6);
  const double d2 = -iff.alpha() * d1 / iff.beta();
  if (s.system == 'G') {
    s.codeBias_m = {{"C1W", d1}, {"C2W", d2}, {"C1C", d1 + r.uniform(-0.09, 0.09)}};
  } else {
    s.codeBias_m = {{"C1C", d1}, {"C2L", d2}};
  }
  s.phaseBias1_cycles = r.uniform(-0.5, 0.5);
  s.phaseBias2_cycles = r.uniform(-0.5, 0.5);
}

// Truth clock samples: the product clock interpolated to the clock grid, or a seeded process
// (offset +-0.5 ms, drift +-1e-11, random walk 1e-12 s/sqrt(s): an Rb-class clock).
void truthClock(SatelliteTruth& s, const obs::PreciseEphemeris& eph, const Grid& g, std::uint64_t seed) {
  s.clock_s.assign(g.count, kNaN);
  if (eph.hasClock(s.prn)) {
    for (std::size_t k = 0; k < g.count; ++k)
      if (auto c = eph.clock(s.prn, g.at(k))) s.clock_s[k] = *c;
    return;
  }
  s.modelClock = true;
  Random r(seed, "clock " + s.prn);
  double x = r.uniform(-5e-4, 5e-4);
  const double drift = r.uniform(-1e-11, 1e-11);
  for (std::size_t k = 0; k < g.count; ++k) {
    if (k > 0) x += drift * g.interval_s + 1e-12 * std::sqrt(g.interval_s) * r.normal();
    s.clock_s[k] = x;
  }
}

struct SatelliteSet {
  std::vector<SatelliteTruth> sats;
  std::vector<std::string> skipped;
};

SatelliteSet satellites(const SimulationInputs& in, const SimulationOptions& opt,
                        const obs::PreciseEphemeris& eph, const io::AntennaCatalogue& antennas,
                        const time::TimeScales& scales, const Grid& clockGrid) {
  const auto catalogue = attitude::SatelliteCatalogue::fromFile(
      in.satelliteCatalogue.empty() ? attitude::SatelliteCatalogue::defaultPath() : in.satelliteCatalogue, scales);
  std::set<std::string> prns;
  for (const auto& p : eph.satellites()) prns.insert(p);
  for (const auto& p : eph.satellitesWithoutClock())
    if (eph.hasOrbit(p)) prns.insert(p);
  SatelliteSet out;
  for (const auto& prn : prns) {
    if (opt.systems.find(prn[0]) == std::string::npos) continue;
    SatelliteTruth s;
    s.prn = prn;
    s.system = prn[0];
    try {
      s.law = attitude::makeAttitudeLaw(catalogue.lookup(prn, opt.start).block);
    } catch (const Error& e) {
      out.skipped.push_back(prn + ": " + e.what());
      continue;
    }
    s.antenna = satelliteAntenna(antennas, prn, opt.start);
    if (s.antenna) {
      const auto codes = obs::antexIfFrequencyCodes(s.system);
      if (const auto* p = s.antenna->pattern(codes.first)) s.pco1 = p->pco_m;
      if (const auto* p = s.antenna->pattern(codes.second)) s.pco2 = p->pco_m;
    }
    satelliteBiases(s, opt.seed);
    truthClock(s, eph, clockGrid, opt.seed);
    out.sats.push_back(std::move(s));
  }
  if (out.sats.empty()) throw Error("simulate: no satellite with an orbit in the truth SP3 files");
  return out;
}

// ---- output files -----------------------------------------------------------------------------

std::string obsFileName(const StationSetup& s, const time::TimeScales& sc, const SimulationOptions& o) {
  const time::CivilTime c = sc.toCivil(o.start, time::TimeScale::GPST);
  const int doy = time::dayOfYear(c.year, c.month, c.day);
  const std::string period = o.span_s >= 86400.0 && std::fmod(o.span_s, 86400.0) == 0
                                 ? fmt::format("{:02d}D", static_cast<int>(o.span_s / 86400.0))
                                 : fmt::format("{:02d}H", static_cast<int>(std::round(o.span_s / 3600.0)));
  const std::string freq = o.interval_s < 60 ? fmt::format("{:02d}S", static_cast<int>(o.interval_s))
                                             : fmt::format("{:02d}M", static_cast<int>(o.interval_s / 60));
  return fmt::format("{}_S_{:04d}{:03d}{:02d}{:02d}_{}_{}_MO.rnx{}", s.longName, c.year, doy, c.hour,
                     c.minute, period, freq, o.gzip ? ".gz" : "");
}

io::RinexClockHeader clockHeader(const SimulationOptions& o, const std::string& date,
                                 const std::string& comment) {
  io::RinexClockHeader h;
  h.version = 3.04;
  h.system = o.systems.size() == 1 ? o.systems[0] : 'M';
  h.program = "michi simulate";
  h.runBy = o.centre;
  h.date = date;
  h.analysisCentre = o.centre;
  h.analysisCentreName = "michi simulate truth";
  h.timeSystemText = "GPS";
  h.comments = {comment};
  return h;
}

struct Writer {
  const SimulationInputs& in;
  const SimulationOptions& opt;
  const time::TimeScales& scales;
  SimulationSummary& sum;
  std::string date;

  std::filesystem::path path(const std::string& sub, const std::string& name) const {
    std::filesystem::create_directories(in.out / sub);
    return in.out / sub / name;
  }
  void text(const std::filesystem::path& p, const std::string& t) const {
    writeFileAtomically(p, t);
    sum.files.push_back(p);
  }
  void json(const std::filesystem::path& p, const nlohmann::json& j) const { text(p, j.dump(1) + "\n"); }
};

void writeSatelliteClocks(const Writer& w, const std::vector<SatelliteTruth>& sats, const Grid& g) {
  io::RinexClockData d;
  d.header = clockHeader(w.opt, w.date, "TRUTH SATELLITE CLOCKS (product clocks interpolated)");
  d.header.dataTypes = {"AS"};
  for (const auto& s : sats) {
    d.header.satellites.push_back(s.prn);
    auto& v = d.satellites[s.prn];
    for (std::size_t k = 0; k < g.count; ++k)
      if (!std::isnan(s.clock_s[k])) v.push_back({g.at(k), s.clock_s[k], std::nullopt, std::nullopt, 0});
  }
  // RINEX clock 3.00 (3-character names suffice for satellites; readers such as rtklib 2.4.3
  // do not read the 3.04 layout).
  d.header.version = 3.00;
  const auto p = w.path("truth", "satellite_clocks.clk");
  io::writeRinexClock(p, d, w.scales, 3.00);
  w.sum.files.push_back(p);
}

void writeReceiverClocks(const Writer& w, const std::vector<StationSetup>& st,
                         const std::vector<StationResult>& res, const Grid& g) {
  io::RinexClockData d;
  d.header = clockHeader(w.opt, w.date, "TRUTH RECEIVER CLOCKS (code clock, incl. ms jumps)");
  d.header.dataTypes = {"AR"};
  d.header.trf = "IGS20";
  for (std::size_t i = 0; i < st.size(); ++i) {
    d.header.stations.push_back({st[i].longName, "", std::array<double, 3>{st[i].position(0), st[i].position(1), st[i].position(2)}});
    auto& v = d.stations[st[i].longName];
    for (std::size_t k = 0; k < g.count; ++k) v.push_back({g.at(k), res[i].clock_s[k], std::nullopt, std::nullopt, 0});
  }
  const auto p = w.path("truth", "receiver_clocks.clk");
  io::writeRinexClock(p, d, w.scales, 3.04);
  w.sum.files.push_back(p);
}

void writeTroposphere(const Writer& w, const StationSetup& s, const StationResult& r, const Grid& g) {
  std::string t = fmt::format("# {} truth troposphere (m): epoch(GPST) ZHD ZWD ZTD; gradients N {:.5f} E {:.5f} m (constant)\n",
                              s.longName, r.gradient_m(0), r.gradient_m(1));
  for (std::size_t k = 0; k < g.count; ++k)
    t += fmt::format("{} {:.5f} {:.5f} {:.5f}\n", iso(w.scales, g.at(k)), r.zhd_m[k], r.zwd_m[k], r.zhd_m[k] + r.zwd_m[k]);
  w.text(w.path("truth/troposphere", s.longName + ".txt"), t);
}

nlohmann::json stationJson(const StationSetup& s, const StationResult& r, const std::string& file) {
  return {{"code", s.code}, {"name", s.longName}, {"domes", s.domes}, {"file", file},
          {"position_ecef_m", {s.position(0), s.position(1), s.position(2)}},
          {"approx_position_ecef_m", {r.approxPosition(0), r.approxPosition(1), r.approxPosition(2)}},
          {"lat_deg", s.geodetic.lat_rad * 180 / M_PI}, {"lon_deg", s.geodetic.lon_rad * 180 / M_PI},
          {"h_m", s.geodetic.h_m}, {"receiver", s.receiverType}, {"antenna", s.antennaTypeRadome},
          {"antenna_model", s.antennaModel}, {"eccentricity_une_m", {s.eccentricityUne(0), s.eccentricityUne(1), s.eccentricityUne(2)}},
          {"ocean_loading", s.blqSource}, {"gradient_ne_m", {r.gradient_m(0), r.gradient_m(1)}},
          {"biases", r.biases}, {"epochs", r.rinex.epochs.size()}, {"observations", r.observations}};
}

void writeApriori(const Writer& w) {
  for (const auto& f : w.in.truthSp3) {
    const io::Sp3Data truth = io::readSp3(f, w.scales);
    std::string name = f.filename().string();
    if (name.size() > 3 && name.substr(name.size() - 3) == ".gz") name.resize(name.size() - 3);
    if (name.size() > 10 && name[3] == '0') name = w.opt.centre.substr(0, 3) + name.substr(3, 4) + "APR" + name.substr(10);
    const io::Sp3Data apr = perturbSp3(truth, w.opt.start, w.opt.seed, w.opt.centre);
    const auto p = w.path("apriori", name);
    io::writeSp3(p, apr, w.scales);
    w.sum.files.push_back(p);
  }
}

// ---- stations in parallel ---------------------------------------------------------------------

std::vector<StationResult> runStations(const detail::SharedTruth& truth, const std::vector<StationSetup>& st,
                                       int threads, const SimulationProgress& progress) {
  std::vector<StationResult> res(st.size());
  std::atomic<std::size_t> next{0};
  std::mutex m;
  std::exception_ptr failure;
  std::size_t done = 0;
  const auto work = [&] {
    for (std::size_t i = next++; i < st.size(); i = next++) {
      try {
        res[i] = detail::simulateStation(truth, st[i]);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(m);
        if (!failure) failure = std::current_exception();
        return;
      }
      const std::lock_guard<std::mutex> lock(m);
      ++done;
      if (progress)
        progress(fmt::format("station {}/{} {}: {} epochs, {} observations", done, st.size(),
                             st[i].longName, res[i].rinex.epochs.size(), res[i].observations));
    }
  };
  std::vector<std::thread> pool;
  for (int k = 0; k < std::max(1, threads); ++k) pool.emplace_back(work);
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  return res;
}

}  // namespace

SimulationOptions SimulationOptions::fromConfig(const Config& root) {
  const Config c = root.section("simulate");
  SimulationOptions o;
  o.span_s = c.getDouble("span_h") * 3600.0;
  o.interval_s = c.getDouble("interval_s");
  o.seed = static_cast<std::uint64_t>(c.getInt("seed"));
  o.elevationMask_deg = c.getDouble("elevation_mask_deg");
  o.codeSigma_m = c.getDouble("code_sigma_m");
  o.phaseSigma_m = c.getDouble("phase_sigma_m");
  o.zwdRandomWalk_m_per_sqrt_s = c.getDouble("zwd_random_walk_mm_per_sqrt_h") * 1e-3 / 60.0;
  o.vtecPeak_tecu = c.getDouble("vtec_peak_tecu");
  o.receiverClockRandomWalk_s_per_sqrt_s = c.getDouble("receiver_clock_random_walk_s_per_sqrt_s");
  o.slipsPerStation = static_cast<int>(c.getInt("slips_per_station"));
  o.outlierRate = c.getDouble("outlier_rate");
  o.clockJumpsPerStation = static_cast<int>(c.getInt("clock_jumps_per_station"));
  o.gapsPerStation = static_cast<int>(c.getInt("gaps_per_station"));
  o.gapLength_s = c.getDouble("gap_length_s");
  o.aprioriPositionSigma_m = c.getDouble("approx_position_sigma_m");
  o.systems = c.getString("systems");
  o.gzip = c.getBool("gzip");
  o.threads = static_cast<int>(c.getInt("threads"));
  o.centre = c.getString("centre");
  return o;
}

SimulationSummary simulate(const SimulationInputs& in, const SimulationOptions& opt,
                           const time::TimeScales& scales, const EnvironmentFactory& environment,
                           const SimulationProgress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto say = [&](const std::string& s) { if (progress) progress(s); };
  if (opt.interval_s <= 0 || opt.span_s < opt.interval_s) throw Error("simulate: bad span or interval");
  SimulationSummary sum;
  say("reading the truth orbits and clocks");
  const obs::PreciseEphemeris eph(in.truthSp3, in.truthClk, scales);
  say("reading " + in.stations.filename().string());
  const io::SinexData snx = io::readSinex(in.stations);
  io::AntennaCatalogue antennas;
  for (const auto& f : in.antennas) antennas.add(io::readAntennaFile(f));
  std::vector<std::pair<std::filesystem::path, std::map<std::string, io::OceanLoadingCoefficients>>> blq;
  for (const auto& f : in.blq) blq.emplace_back(f, io::readBlq(f));

  Grid grid{opt.start, opt.interval_s, static_cast<std::size_t>(std::floor(opt.span_s / opt.interval_s + 1e-9))};
  const Grid clockGrid{opt.start - opt.interval_s, opt.interval_s, grid.count + 2};
  const SatelliteSet sats = satellites(in, opt, eph, antennas, scales, clockGrid);
  sum.satellitesSkipped = sats.skipped;
  for (const auto& s : sats.sats) (s.modelClock ? sum.satellitesModelClock : sum.satellites).push_back(s.prn);

  std::vector<StationSetup> stations;
  const StationInputs si{snx, antennas, blq};
  for (const auto& code : selectSites(snx, in, opt.start)) stations.push_back(stationSetup(si, code, opt.start));
  if (stations.empty()) throw Error("simulate: no station with a position in " + in.stations.string());
  std::set<std::string> noPcv;
  for (const auto& s : stations) {
    if (!s.antenna) noPcv.insert(s.antennaTypeRadome);
    if (!s.blq) sum.warnings.push_back(s.code + ": in no BLQ file, simulated without ocean loading");
  }
  for (const auto& s : sats.sats)
    if (!s.antenna) sum.warnings.push_back(s.prn + ": satellite antenna in no antenna file, zero PCO/PCV");
  for (const auto& w : sum.warnings) spdlog::warn("simulate: {}", w);
  sum.antennasWithoutPcv.assign(noPcv.begin(), noPcv.end());

  say(fmt::format("{} stations, {} satellites, {} epochs of {} s: environment", stations.size(),
                  sats.sats.size(), grid.count, grid.interval_s));
  const auto env = environment(opt.start - 3600.0, opt.start + opt.span_s + 3600.0);
  const detail::SharedTruth truth{opt, eph, *env, scales, grid, clockGrid, sats.sats};
  const std::vector<StationResult> res = runStations(truth, stations, opt.threads, progress);

  say("writing files");
  const Writer w{in, opt, scales, sum, fileDate(scales, opt.start + opt.span_s)};
  io::RinexObsWriteOptions ro;
  ro.program = "michi simulate";
  ro.runBy = opt.centre;
  ro.date = w.date;
  ro.observer = "SIMULATED";
  ro.agency = "michi";
  ro.gzip = opt.gzip;
  nlohmann::json stationsJson = nlohmann::json::array(), events = nlohmann::json::array();
  nlohmann::json ambiguities = nlohmann::json::object();
  for (std::size_t i = 0; i < stations.size(); ++i) {
    const auto p = w.path("obs", obsFileName(stations[i], scales, opt));
    io::writeRinexObs(p, res[i].rinex, scales, ro);
    sum.files.push_back(p);
    writeTroposphere(w, stations[i], res[i], grid);
    stationsJson.push_back(stationJson(stations[i], res[i], "obs/" + p.filename().string()));
    for (const auto& e : res[i].events) events.push_back(e);
    ambiguities[stations[i].longName] = res[i].ambiguities;
    SimulatedStation s{stations[i].code, stations[i].longName, p, stations[i].position,
                       stations[i].antennaTypeRadome, stations[i].antennaModel, stations[i].blqSource,
                       res[i].rinex.epochs.size(), res[i].observations, res[i].slips, res[i].outliers,
                       res[i].clockJumps, res[i].gaps};
    sum.stations.push_back(s);
  }
  w.json(w.path("truth", "stations.json"),
         {{"frame", "SINEX " + in.stations.filename().string() + " (positions at the SINEX epoch, no velocity applied where none)"},
          {"seed", opt.seed}, {"start", iso(scales, opt.start)}, {"span_s", opt.span_s},
          {"interval_s", opt.interval_s}, {"stations", stationsJson}});
  w.json(w.path("truth", "events.json"), events);
  w.json(w.path("truth", "ambiguities.json"), ambiguities);
  nlohmann::json satJson = nlohmann::json::object();
  for (const auto& s : sats.sats)
    satJson[s.prn] = {{"code_bias_m", s.codeBias_m}, {"phase_bias_cycles", {s.phaseBias1_cycles, s.phaseBias2_cycles}},
                      {"clock", s.modelClock ? "seeded process" : eph.clockSource(s.prn)},
                      {"antenna", s.antenna ? s.antenna->type + " " + s.antenna->svn : "none (zero PCO/PCV)"}};
  w.json(w.path("truth", "satellites.json"), satJson);
  writeSatelliteClocks(w, sats.sats, clockGrid);
  writeReceiverClocks(w, stations, res, grid);
  say("writing the a priori orbits");
  writeApriori(w);
  sum.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return sum;
}

}  // namespace michi::sim
