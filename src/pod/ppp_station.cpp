#include "pod/ppp_station.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>

#include "attitude/attitude_law.hpp"
#include "core/error.hpp"
#include "obs/antenna_correction.hpp"
#include "obs/gnss_signals.hpp"
#include "obs/station_displacement.hpp"
#include "obs/troposphere.hpp"
#include "pod/arc_inputs.hpp"

namespace michi::pod::detail {

namespace {

constexpr double kDeg = M_PI / 180.0;

// The dual-frequency IF observations at the processing interval.
obs::PreprocessingResult preprocessObservations(const io::RinexObsData& data, const PppOptions& opt,
                                                const Reporter& rep, const obs::ElevationFunction& elevation) {
  obs::PreprocessingOptions po;
  po.interval_s = opt.interval_s;
  po.maxGap_s = std::max(opt.maxGap_s, 2.0 * opt.interval_s);
  po.minArcEpochs = opt.minArcEpochs;
  rep.say("preprocessing");
  // GPS code on L1: C1W (P(Y)) first, as the IGS clocks are P1/P2 (C1W/C2W) IF clocks
  // (model-reference 5.5); C1C only where C1W is absent (then with the P1-C1 bias in the
  // residuals).
  obs::SignalSelectionOptions signals;
  if (auto it = signals.systems.find('G'); it != signals.systems.end())
    it->second.code1 = {"C1W", "P1", "C1C", "C1"};
  return obs::preprocess(data, po, signals, elevation);
}

// Receiver antenna (a missing one: zero offsets, as the brief's fallback; warned).
const io::Antenna* receiverAntenna(const io::AntennaCatalogue& antennas, const std::string& type,
                                   const Reporter& rep) {
  io::AntennaMatch how = io::AntennaMatch::None;
  const io::Antenna* rcvAnt = antennas.receiver(type, &how);
  if (!rcvAnt)
    rep.warn(fmt::format("receiver antenna '{}' not in the antenna files: PCO/PCV zero", type));
  else if (how == io::AntennaMatch::RadomeNone)
    rep.warn(fmt::format("receiver antenna '{}': radome not calibrated, using radome NONE", type));
  return rcvAnt;
}

// A priori position: the override, else the SINEX if it has the station, else the header.
Eigen::Vector3d aprioriPosition(const std::filesystem::path& file, const io::RinexObsData& data,
                                const StationTables& tables, const time::Epoch& firstObs,
                                const std::optional<Eigen::Vector3d>& override,
                                const Reporter& rep) {
  PppResult& res = rep.res;
  Eigen::Vector3d apriori = data.header.approxPosition_m;
  res.aprioriSource = "rinex header";
  if (override) {
    apriori = *override;
    res.aprioriSource = "given";
  } else if (tables.sinex) {
    if (auto p = tables.sinex->positionAt(res.station.substr(0, 4), firstObs, true)) {
      apriori = *p;
      res.aprioriSource = "sinex";
    } else if (!tables.notInSinex) {
      rep.warn(fmt::format("station {} not in {}: a priori from the RINEX header", res.station,
                           tables.sinexName));
    } else if (const auto q = tables.notInSinex(file, data, rep)) {
      apriori = *q;
      res.aprioriSource = "spp";
    }
  }
  if (apriori.norm() < 6.0e6)
    throw Error(file.string() + ": no usable approximate position (APPROX POSITION XYZ)");
  res.apriori_m = apriori;
  return apriori;
}

// Ocean loading coefficients of the station, if any.
std::optional<io::OceanLoadingCoefficients> oceanLoading(const StationTables& tables,
                                                         const Reporter& rep) {
  const std::string& station = rep.res.station;
  if (!tables.blq) {
    rep.warn("no BLQ file: no ocean loading");
    return std::nullopt;
  }
  if (const auto* c = io::findOceanLoading(*tables.blq, station)) return *c;
  rep.warn(fmt::format("station {} not in {}: no ocean loading", station, tables.blqName));
  return std::nullopt;
}

// Epochs in time order (the map is ordered; renumber), the candidates sorted by epoch.
void sortByEpoch(const std::map<time::Epoch, std::size_t>& epochOf,
                 std::vector<EpochGeometry>& epochs, std::vector<Candidate>& cand) {
  std::vector<std::size_t> remap(epochs.size());
  std::vector<EpochGeometry> sorted;
  for (const auto& [t, i] : epochOf) {
    remap[i] = sorted.size();
    sorted.push_back(epochs[i]);
  }
  epochs = std::move(sorted);
  for (auto& c : cand) c.epoch = remap[c.epoch];
  std::stable_sort(cand.begin(), cand.end(),
                   [](const Candidate& a, const Candidate& b) { return a.epoch < b.epoch; });
}

// The candidates in the processing window of satellites with products, and their epochs.
void collectCandidates(const obs::PreprocessingResult& pre, const PppOptions& opt,
                       SatelliteRegistry& registry, PppResult& res, std::vector<Candidate>& cand,
                       std::vector<EpochGeometry>& epochs) {
  std::map<time::Epoch, std::size_t> epochOf;
  for (const auto& o : pre.observations) {
    if (opt.from && o.epoch < *opt.from) continue;
    if (opt.to && !(o.epoch < *opt.to)) continue;
    const auto s = registry.of(o.sat);
    if (!s) {
      ++res.rejected["no products"];
      continue;
    }
    auto [it, inserted] = epochOf.emplace(o.epoch, epochs.size());
    if (inserted) {
      EpochGeometry g;
      g.t = o.epoch;
      epochs.push_back(g);
    }
    Candidate c;
    c.epoch = it->second;
    c.sat = *s;
    c.arc = o.arc;
    c.code_m = o.code_m;
    c.phase_m = o.phase_m;
    cand.push_back(c);
  }
  for (const auto& p : registry.withoutProducts()) res.skippedSatellites.push_back(p);
  if (cand.empty())
    throw Error(res.station + ": no observation of a satellite with orbit and clock");
  sortByEpoch(epochOf, epochs, cand);
}

State initialState(const Eigen::Vector3d& apriori, std::size_t nEpochs, const ParameterBins& bins) {
  State st;
  st.position = apriori;
  st.epochOffset.assign(nEpochs, Eigen::Vector3d::Zero());
  st.clock_m.assign(nEpochs, 0.0);
  st.clockSet.assign(nEpochs, false);
  st.zwd_m.assign(bins.ztdCount(), 0.0);
  st.gradient_m.assign(bins.gradientCount(), Eigen::Vector2d::Zero());
  return st;
}

// Mean per ambiguity arc of the code-minus-phase residual lCode - lPhase over the observations
// with code and phase used (PppStats::codeNoise_m).
std::map<int, double> codeMinusPhaseArcMeans(const std::vector<Candidate>& cand) {
  std::map<int, std::pair<double, std::size_t>> sum;
  for (const auto& c : cand) {
    if (!c.modelled || !c.codeUsed || !c.phaseUsed) continue;
    auto& [s, n] = sum[c.arc];
    s += c.lCode - c.lPhase;
    ++n;
  }
  std::map<int, double> mean;
  for (const auto& [arc, sn] : sum) mean[arc] = sn.first / static_cast<double>(sn.second);
  return mean;
}

// RMS accumulator of the used residuals and of the arc-demeaned code-minus-phase.
struct Acc {
  double c2 = 0, p2 = 0, f2 = 0;
  std::size_t nc = 0, np = 0, nf = 0;
  void add(const Candidate& c, const std::map<int, double>& cmcMean) {
    if (c.codeUsed) { c2 += c.lCode * c.lCode; ++nc; }
    if (c.phaseUsed) { p2 += c.lPhase * c.lPhase; ++np; }
    if (c.codeUsed && c.phaseUsed) {
      const double f = c.lCode - c.lPhase - cmcMean.at(c.arc);
      f2 += f * f;
      ++nf;
    }
  }
  PppStats stats() const {
    const auto rms = [](double s2, std::size_t n) { return n ? std::sqrt(s2 / static_cast<double>(n)) : 0.0; };
    PppStats s;
    s.codeRms_m = rms(c2, nc);
    s.phaseRms_m = rms(p2, np);
    s.codeNoise_m = rms(f2, nf);
    s.codeObservations = nc;
    s.phaseObservations = np;
    s.codeNoiseObservations = nf;
    return s;
  }
};

// The 10-degree elevation band of an elevation above the mask: [mask, next multiple of 10),
// then [10k, 10k + 10) up to 90.
std::pair<double, double> elevationBand(double elevation_deg, double mask_deg) {
  const double high = std::min(90.0, 10.0 * (std::floor(elevation_deg / 10.0) + 1.0));
  return {std::max(mask_deg, high - 10.0), high};
}

PppResidual residualOf(const Candidate& c, const Satellite& s, const EpochGeometry& g) {
  PppResidual r;
  r.epoch = g.t;
  r.sat = s.prn;
  r.elevation_deg = c.elevation / kDeg;
  r.code_m = c.lCode;
  r.phase_m = c.lPhase;
  r.arc = c.arc;
  r.codeUsed = c.codeUsed;
  r.phaseUsed = c.phaseUsed;
  r.flag = c.phaseFlag + (c.phaseFlag.empty() || c.codeFlag.empty() ? "" : ",") + c.codeFlag;
  return r;
}

}  // namespace

void applyBiases(const obs::ObservableBiases& biases, obs::PreprocessingResult& pre, PreparedStation& st,
                 const Reporter& rep) {
  const time::Epoch& first = pre.observations.front().epoch;
  if (!biases.covers(first)) {
    rep.warn(fmt::format("{} (span {}) does not cover the observations' first epoch (another day?): not applied, "
                         "all ambiguities float",
                         biases.files(), biases.spans()));
    return;
  }
  const obs::BiasApplication a = obs::applyObservableBiases(biases, pre);
  st.integerArcs = a.integerArcs;
  st.floatSatellites = a.floatSatellites;
  for (const auto& [sat, why] : a.floatSatellites) rep.warn(fmt::format("{}: {}: its ambiguities stay float", sat, why));
  rep.say(fmt::format("biases: {} code and {} phase observations corrected, {} of {} arcs with every OSB",
                      a.codeCorrected, a.phaseCorrected, a.integerArcs.size(), pre.arcs.size()));
}

void stationStatistics(const PppOptions& opt, const std::vector<Satellite>& sats,
                const std::vector<Candidate>& cand, const std::vector<EpochGeometry>& epochs,
                PppResult& res) {
  const std::map<int, double> cmcMean = codeMinusPhaseArcMeans(cand);
  Acc all;
  std::map<std::string, Acc> bySys, bySat;
  std::map<std::pair<double, double>, Acc> byBand;
  for (const auto& c : cand) {
    const Satellite& s = sats[c.sat];
    if (!c.modelled) {
      ++res.rejected[c.skip.empty() ? "not modelled" : c.skip];
      continue;
    }
    ++res.candidates;
    all.add(c, cmcMean);
    bySys[std::string(1, s.system)].add(c, cmcMean);
    bySat[s.prn].add(c, cmcMean);
    byBand[elevationBand(c.elevation / kDeg, opt.elevationMask_deg)].add(c, cmcMean);
    if (!c.phaseUsed) ++res.rejected[c.phaseFlag];
    if (!c.codeUsed) ++res.rejected[c.codeFlag];
    res.residuals.push_back(residualOf(c, s, epochs[c.epoch]));
  }
  const PppStats a = all.stats();
  res.overall = a;
  res.phaseRms_m = a.phaseRms_m;
  res.codeRms_m = a.codeRms_m;
  res.keptPhase = a.phaseObservations;
  res.keptCode = a.codeObservations;
  res.keptFraction = res.candidates ? static_cast<double>(res.keptPhase) / static_cast<double>(res.candidates) : 0.0;
  for (const auto& [k, v] : bySys) res.perSystem[k] = v.stats();
  for (const auto& [k, v] : bySat) res.perSatellite[k] = v.stats();
  for (const auto& [band, v] : byBand) res.perElevation.push_back({band.first, band.second, v.stats()});
  std::set<int> arcsUsed;
  for (const auto& c : cand)
    if (c.modelled && c.phaseUsed) arcsUsed.insert(c.arc);
  res.arcs = arcsUsed.size();
}


void Reporter::say(const std::string& s) const {
  if (progress) progress(s);
}

void Reporter::warn(const std::string& w) const {
  spdlog::warn("{}: {}", res.station.empty() ? "ppp" : res.station, w);
  res.warnings.push_back(w);
}

std::optional<std::size_t> SatelliteRegistry::of(const std::string& prn) {
  if (auto it = satIndex_.find(prn); it != satIndex_.end()) return it->second;
  if (noProducts_.count(prn)) return std::nullopt;
  if (!source_.has(prn)) {
    noProducts_.insert(prn);
    rep_.warn(fmt::format("{}: no {}: skipped", prn, source_.missing(prn)));
    return std::nullopt;
  }
  Satellite s;
  s.prn = prn;
  s.system = prn[0];
  try {
    const auto info = tables_.catalogue.lookup(prn, firstObs_);
    s.law = attitude::makeAttitudeLaw(info.block);
  } catch (const Error& e) {
    noProducts_.insert(prn);
    rep_.warn(fmt::format("{}: no attitude law ({}): skipped", prn, e.what()));
    return std::nullopt;
  }
  setAntenna(s);
  satIndex_[prn] = sats_.size();
  sats_.push_back(std::move(s));
  return sats_.size() - 1;
}

void SatelliteRegistry::setAntenna(Satellite& s) const {
  const std::string& prn = s.prn;
  s.antenna = tables_.antennas.satellite(prn, firstObs_);
  if (!s.antenna && s.system == 'J') {
    // QZS-4 (SVN J004, PRN J03) is absent from the igs20 subset: QZS-2 (J002) flies the same
    // bus and antenna panel, so its values are the documented fallback (model-reference 5.2).
    for (const auto& a : tables_.antennas.antennas())
      if (a.isSatellite && a.svn == "J002") {
        s.antenna = &a;
        break;
      }
    if (s.antenna) {
      rep_.res.antennaFallbacks.push_back(prn + ": QZS-2 (J002) antenna");
      rep_.warn(fmt::format("{}: satellite antenna not in the antenna files: QZS-2 (J002) values used", prn));
    }
  }
  if (!s.antenna) {
    rep_.res.antennaFallbacks.push_back(prn + ": zero PCO/PCV");
    rep_.warn(fmt::format("{}: satellite antenna not in the antenna files: PCO/PCV zero", prn));
  } else {
    s.pcoBody = obs::satellitePcoIf_body(*s.antenna, s.system);
  }
}

PreparedStation readStation(const std::filesystem::path& observations, const PppOptions& opt,
                            const time::TimeScales& scales, const SatelliteSource& source,
                            const StationTables& tables, const Reporter& rep,
                            const std::optional<Eigen::Vector3d>& aprioriOverride) {
  return readStation(std::vector<std::filesystem::path>{observations}, opt, scales, source, tables,
                     rep, aprioriOverride);
}

PreparedStation readStation(const std::vector<std::filesystem::path>& files, const PppOptions& opt,
                            const time::TimeScales& scales, const SatelliteSource& source,
                            const StationTables& tables, const Reporter& rep,
                            const std::optional<Eigen::Vector3d>& aprioriOverride) {
  PppResult& res = rep.res;
  const std::filesystem::path& observations = files.front();
  io::RinexObsOptions ro;
  for (char s : opt.systems) ro.systems.insert(s);
  std::vector<io::RinexObsData> parts;
  for (const auto& f : files) {
    rep.say("reading " + f.filename().string());
    parts.push_back(io::readRinexObs(f, scales, ro));
  }
  io::RinexObsData data = mergeObservations(std::move(parts));
  if (opt.preprocessWindowOnly) clipToWindow(data, opt.from, opt.to);
  PreparedStation st;
  res.station = data.header.markerName;
  // Corrupt records are skipped by the lenient reader: say how many, and where the first is.
  if (!data.problems.empty())
    rep.warn(fmt::format("{} corrupt record(s) skipped, the first at {}:{}: {}", data.problems.size(),
                         observations.filename().string(), data.problems.front().line,
                         data.problems.front().message));
  st.header = data.header;
  st.name = data.header.markerName;
  res.receiverAntenna = data.header.antennaType;
  if (data.epochs.empty())
    throw Error(observations.string() + (opt.from || opt.to ? ": no observations in the processing window" : ": no observations"));
  // The a priori position first: the preprocessing's slip tests scale with the elevations.
  st.apriori = aprioriPosition(observations, data, tables, data.epochs.front().epoch, aprioriOverride, rep);
  obs::PreprocessingResult pre = preprocessObservations(
      data, opt, rep,
      obs::elevationsFrom([&source](const time::Epoch& t, const std::vector<std::string>& sats,
                                    std::vector<std::optional<Eigen::Vector3d>>& r) { source.positionsItrs(t, sats, r); },
                          st.apriori));
  res.preprocessing = pre.report.counts;
  for (const auto& [sys, v] : pre.report.gfSigmaZenith_m) res.noiseGfZenith_m[std::string(1, sys)] = v;
  for (const auto& [sys, v] : pre.report.mwSigmaZenith_cycles) res.noiseMwZenith_cycles[std::string(1, sys)] = v;
  if (pre.observations.empty()) throw Error(observations.string() + ": no dual-frequency observations");
  if (tables.biases) applyBiases(*tables.biases, pre, st, rep);
  st.rcvAnt = receiverAntenna(tables.antennas, data.header.antennaType, rep);
  const time::Epoch firstObs = pre.observations.front().epoch;
  st.blq = oceanLoading(tables, rep);
  SatelliteRegistry registry(source, tables, firstObs, rep);
  collectCandidates(pre, opt, registry, res, st.cand, st.epochs);
  st.sats = std::move(registry.satellites());
  for (const auto& a : pre.arcs) st.arcs[a.arc] = a;
  res.first = st.epochs.front().t;
  res.last = st.epochs.back().t;
  res.epochs = st.epochs.size();
  return st;
}

void setGeometry(const force::EnvironmentProvider& env, const PppOptions& opt, PreparedStation& st) {
  // Station displacements per epoch (a priori position: a cm change of the position changes the
  // displacements by far below a micrometre): solid Earth tide + pole tide [+ ocean loading].
  const time::TimeScales& scales = env.timeScales();
  for (auto& g : st.epochs) {
    g.env = env.at(g.t);
    g.mjd = scales.julianDate(g.t, time::TimeScale::TT).mjd();
    g.displacement = obs::stationDisplacement(g.env, st.apriori, st.blq ? &*st.blq : nullptr);
  }
  const frames::Geodetic geod0 = frames::ecefToGeodetic(st.apriori);
  // ARP = marker + delta (H/E/N, RINEX ANTENNA: DELTA H/E/N) as a north-east-up vector.
  const Eigen::Vector3d& hen = st.header.antennaDeltaHEN_m;
  st.arpOffset = obs::neuToItrs(geod0, Eigen::Vector3d(hen(2), hen(1), hen(0)));
  const double pressure =
      obs::gpt(st.epochs.front().mjd, geod0.lat_rad, geod0.lon_rad, geod0.h_m).pressure_hPa;
  st.zhd = obs::saastamoinenZhd(pressure, geod0.lat_rad, geod0.h_m);
  st.bins = std::make_unique<ParameterBins>(st.epochs, opt);
  st.state = initialState(st.apriori, st.epochs.size(), *st.bins);
}

ModelContext modelContext(const PppOptions& opt, const SatelliteSource& source,
                          const force::EnvironmentProvider& env, const PreparedStation& st) {
  static const obs::IonosphereFree iff;
  return ModelContext{opt,     source, env,
                      st.rcvAnt, st.arpOffset, st.zhd,
                      iff.narrowLaneWavelength(), std::sin(opt.elevationMask_deg * kDeg), *st.bins};
}

}  // namespace michi::pod::detail
