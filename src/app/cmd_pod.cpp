// michi pod: the network POD of one day (issue 10): orbits, clocks, stations and troposphere
// from the RINEX files of a station network, products with IGS long names, pod.json.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <iostream>

#include "app/commands.hpp"
#include "app/epoch_arg.hpp"
#include "report/beta_angle.hpp"
#include "app/table.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "io/text_source.hpp"
#include "app/pod_overlap.hpp"
#include "pod/network_pod.hpp"
#include "report/clock_comparison.hpp"
#include "report/clock_fit.hpp"
#include "report/orbit_comparison.hpp"

namespace michi::app {

namespace {

struct PodArgs {
  std::string day, out = "out/pod", json, sats;
  std::vector<std::string> obs, apriori, aprioriFallback, atx, navigation;
  std::string stations, blq;
  std::vector<std::string> refSp3, refClk, previous;
  double interval = 0, mask = -1, arc = 0, longArc = -1;
  std::string systems, ambiguities, ambiguityTruth;
};

// The ambiguity resolution's figures (pod.json "ambiguities").
nlohmann::json ambiguityJson(const pod::PodAmbiguityReport& a) {
  const auto rate = [&](std::size_t n) { return a.arcs ? static_cast<double>(n) / static_cast<double>(a.arcs) : 0.0; };
  nlohmann::json j{{"mode", a.mode}};
  if (a.mode != "fixed") return j;
  j["arcs"] = a.arcs;
  j["wide_lane_fixed"] = a.wideLaneFixed;
  j["narrow_lane_fixed"] = a.narrowLaneFixed;
  j["wide_lane_fixed_fraction"] = rate(a.wideLaneFixed);
  j["narrow_lane_fixed_fraction"] = rate(a.narrowLaneFixed);
  j["conditions"] = a.constraints;
  j["station_systems_fixed"] = a.stationsFixed;
  j["seconds"] = a.seconds;
  j["narrow_lane_float_scatter_cycles"] = a.narrowLaneScatter_cycles;
  j["narrow_lane_float_core_scatter_cycles"] = a.narrowLaneCoreScatter_cycles;
  j["rounds"] = a.rounds;
  if (a.truthArcs >= 0)
    j["truth"] = {{"arcs_found", a.truthArcs},
                  {"wide_lane_wrong", a.wideLaneWrong},
                  {"narrow_lane_wrong", a.narrowLaneWrong},
                  {"wide_lane_wrong_fraction", a.wideLaneFixed ? static_cast<double>(a.wideLaneWrong) / static_cast<double>(a.wideLaneFixed) : 0.0},
                  {"narrow_lane_wrong_fraction", a.narrowLaneFixed ? static_cast<double>(a.narrowLaneWrong) / static_cast<double>(a.narrowLaneFixed) : 0.0}};
  j["satellite_wide_lane_bias_cycles"] = a.wideLaneBias_cycles;
  j["satellite_narrow_lane_bias_cycles"] = a.narrowLaneBias_cycles;
  return j;
}

// RINEX observation files: files as given, folders expanded to the RINEX files in them
// (".??o", ".??d", ".rnx", ".crx", optionally compressed), sorted.
std::vector<std::filesystem::path> observationFiles(const std::vector<std::string>& args) {
  std::vector<std::filesystem::path> out;
  auto isRinex = [](const std::filesystem::path& p) {
    std::string n = p.filename().string();
    for (const char* z : {".gz", ".Z"})
      if (n.size() > 3 && n.ends_with(z)) n.erase(n.size() - std::string(z).size());
    if (n.ends_with(".rnx") || n.ends_with(".crx")) return n.find("_MO") != std::string::npos || n.find("_GO") != std::string::npos;
    return n.size() > 4 && n[n.size() - 4] == '.' && (n.back() == 'o' || n.back() == 'd' || n.back() == 'O' || n.back() == 'D');
  };
  for (const auto& a : args) {
    const std::filesystem::path p(a);
    if (std::filesystem::is_directory(p)) {
      std::vector<std::filesystem::path> v;
      for (const auto& e : std::filesystem::directory_iterator(p))
        if (e.is_regular_file() && isRinex(e.path())) v.push_back(e.path());
      if (v.empty()) throw Error(fmt::format("{}: no RINEX observation file in the folder", a));
      std::sort(v.begin(), v.end());
      out.insert(out.end(), v.begin(), v.end());
    } else if (std::filesystem::exists(p)) {
      out.push_back(p);
    } else {
      throw Error(fmt::format("{}: no such file or folder", a));
    }
  }
  return out;
}

std::vector<std::string> splitList(const std::string& s) {
  std::vector<std::string> v;
  std::string cur;
  for (char ch : s + ",") {
    if (ch == ',') {
      if (!cur.empty()) v.push_back(cur);
      cur.clear();
    } else if (ch != ' ') {
      cur += ch;
    }
  }
  return v;
}

// The EOP solution of the previous day's run (--previous DIR with its pod.json), for the pole
// continuity (pod.eop_continuity_sigma_mas); none for SP3 files, a folder without pod.json or
// a pod.json of an older michi without eop.reference (warned).
std::optional<pod::EopCorrection> previousEop(const std::vector<std::string>& previous,
                                              const time::TimeScales& scales) {
  if (previous.size() != 1 || !std::filesystem::is_directory(previous.front())) return std::nullopt;
  const std::filesystem::path f = std::filesystem::path(previous.front()) / "pod.json";
  if (!std::filesystem::exists(f)) return std::nullopt;
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(io::readFileBytes(f));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(f.string(), 0, std::string("not a pod.json: ") + e.what());
  }
  const auto it = j.find("eop");
  if (it == j.end() || !it->value("estimated", false)) return std::nullopt;
  if (!it->contains("reference")) {
    spdlog::warn("{}: no eop.reference (an older michi): no EOP continuity with it", f.string());
    return std::nullopt;
  }
  try {
    pod::EopCorrection e;
    e.estimated = true;
    e.reference = EpochArg{it->at("reference").get<std::string>(), "gpst"}.epoch(scales);
    const auto& c = it->at("corrections");
    e.xp_mas = c.at("xp_mas").get<double>();
    e.yp_mas = c.at("yp_mas").get<double>();
    e.xpRate_masPerDay = c.at("xp_rate_mas_per_day").get<double>();
    e.ypRate_masPerDay = c.at("yp_rate_mas_per_day").get<double>();
    e.lod_msPerDay = c.at("lod_ms_per_day").get<double>();
    return e;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(f.string(), 0, std::string("eop: expected reference and corrections: ") + e.what());
  }
}

nlohmann::json podJson(const pod::PodResult& r, const time::TimeScales& scales) {
  nlohmann::json j;
  j["day"] = r.day;
  j["start"] = scales.iso(r.start, time::TimeScale::GPST, 0);
  j["end"] = scales.iso(r.end, time::TimeScale::GPST, 0);
  j["observations"] = r.observations;
  j["parameters"] = r.parameters;
  j["epoch_parameters"] = r.epochParameters;
  j["sigma0"] = r.sigma0;
  j["arc_splits"] = r.arcSplits;
  j["phase_rms_m"] = r.phaseRms_m;
  j["code_rms_m"] = r.codeRms_m;
  j["peak_rss_mb"] = r.peakRss_MB;
  j["arc_h"] = r.arc_h;
  j["long_arc_h"] = r.longArc_h;
  if (r.longArc_h > 0) j["long_arc_sigma_m"] = r.longArcSigma_m;
  j["products"] = {{"orbits", r.sp3File.string()}, {"clocks", r.clockFile.string()},
                   {"stations", r.sinexFile.string()}, {"eop", r.erpFile.string()}};
  if (!r.biasFile.empty()) j["products"]["biases"] = r.biasFile.string();
  if (!r.arcSp3File.empty()) j["products"]["arc_orbits"] = r.arcSp3File.string();
  const auto& e = r.eop;
  j["eop"] = {{"estimated", e.estimated},
              {"reference", scales.iso(e.reference, time::TimeScale::GPST, 3)},
              {"corrections", {{"xp_mas", e.xp_mas}, {"yp_mas", e.yp_mas},
                               {"xp_rate_mas_per_day", e.xpRate_masPerDay},
                               {"yp_rate_mas_per_day", e.ypRate_masPerDay},
                               {"lod_ms_per_day", e.lod_msPerDay}}},
              {"sigmas", {{"xp_mas", e.xpSigma_mas}, {"yp_mas", e.ypSigma_mas},
                          {"xp_rate_mas_per_day", e.xpRateSigma_masPerDay},
                          {"yp_rate_mas_per_day", e.ypRateSigma_masPerDay},
                          {"lod_ms_per_day", e.lodSigma_msPerDay}}}};
  if (r.eopJoin)  // the continuity condition with the previous day, and how the day met it
    j["eop"]["join"] = {{"at", scales.iso(r.eopJoin->at, time::TimeScale::GPST, 0)},
                        {"sigma_mas", r.eopJoin->sigma_mas},
                        {"previous_xp_mas", r.eopJoin->xp_mas}, {"previous_yp_mas", r.eopJoin->yp_mas},
                        {"xp_mas", e.xpAt_mas(r.eopJoin->at)}, {"yp_mas", e.ypAt_mas(r.eopJoin->at)}};
  j["ambiguities"] = ambiguityJson(r.ambiguity);
  j["steps"] = nlohmann::json::array();
  for (const auto& s : r.steps)
    j["steps"].push_back({{"name", s.name}, {"seconds", s.seconds}, {"cached", s.cached}, {"counts", s.counts}});
  j["iterations"] = nlohmann::json::array();
  for (const auto& i : r.iterations)
    j["iterations"].push_back({{"number", i.number},
                               {"sigma0", i.sigma0},
                               {"max_orbit_correction_m", i.maxOrbitCorrection_m},
                               {"max_station_correction_m", i.maxStationCorrection_m},
                               {"rejected", i.rejected},
                               {"parameters", i.parameters},
                               {"observations", i.observations},
                               {"seconds", {{"model", i.model_s}, {"normals", i.normals_s}, {"solve", i.solve_s}}}});
  j["stations"] = nlohmann::json::array();
  for (const auto& s : r.stations) {
    nlohmann::json e;
    e["station"] = s.station.station;
    e["used"] = s.used;
    if (!s.used) {
      e["reason"] = s.skip;
      j["stations"].push_back(e);
      continue;
    }
    const auto& p = s.station;
    e["fiducial"] = s.fiducial;
    e["receiver_antenna"] = p.receiverAntenna;
    e["apriori_source"] = p.aprioriSource;
    e["position_ecef_m"] = {p.position_m.x(), p.position_m.y(), p.position_m.z()};
    e["difference_to_apriori_m"] = {{"east", p.differenceEnu_m.x()}, {"north", p.differenceEnu_m.y()}, {"up", p.differenceEnu_m.z()}};
    e["phase_rms_m"] = p.phaseRms_m;
    e["code_rms_m"] = p.codeRms_m;
    e["kept_phase"] = p.keptPhase;
    e["kept_code"] = p.keptCode;
    e["candidates"] = p.candidates;
    e["arcs"] = p.arcs;
    e["epochs"] = p.epochs;
    e["isb_m"] = p.isb_m;
    e["ztd_m"] = nlohmann::json::array();
    for (const auto& z : p.ztd)
      e["ztd_m"].push_back({{"epoch", scales.iso(z.start, time::TimeScale::GPST, 0)}, {"value", z.value_m}, {"wet", z.wet_m}});
    e["rejected"] = p.rejected;
    // The residual RMS per 10-degree elevation band (the report's residuals vs elevation).
    e["elevation_bands"] = nlohmann::json::array();
    for (const auto& b : p.perElevation)
      e["elevation_bands"].push_back({{"low_deg", b.low_deg}, {"high_deg", b.high_deg},
                                      {"phase_rms_m", b.stats.phaseRms_m}, {"code_rms_m", b.stats.codeRms_m},
                                      {"phase_observations", b.stats.phaseObservations}});
    e["preprocessing"] = p.preprocessing;  // slips (new arcs), outliers, clock jumps found
    for (const auto& [sys, v] : p.noiseGfZenith_m) e["preprocessing_noise"][sys]["gf_residual_zenith_m"] = v;
    for (const auto& [sys, v] : p.noiseMwZenith_cycles) e["preprocessing_noise"][sys]["mw_zenith_cycles"] = v;
    e["warnings"] = p.warnings;
    j["stations"].push_back(e);
  }
  j["satellites"] = nlohmann::json::array();
  for (const auto& s : r.satellites) {
    nlohmann::json e{{"prn", s.prn}, {"block", s.block}, {"used", s.used}};
    if (!s.used) e["reason"] = s.skip;
    e["observations"] = s.observations;
    e["phase_rms_m"] = s.phaseRms_m;
    e["code_rms_m"] = s.codeRms_m;
    e["apriori_fit_rms_m"] = s.aprioriFitRms_m;
    e["x0_correction_m"] = s.x0Correction_m;
    e["x0_sigma_m"] = s.x0Sigma_m;
    if (s.longArcSamples) {
      e["long_arc_samples"] = s.longArcSamples;
      e["long_arc_rms_m"] = s.longArcRms_m;
    }
    e["force_parameters"] = s.forceParameters;
    j["satellites"].push_back(e);
  }
  j["warnings"] = r.warnings;
  return j;
}

void printSummary(const pod::PodResult& r) {
  std::size_t used = 0;
  for (const auto& s : r.stations) used += s.used;
  std::cout << fmt::format("POD {}: {} stations used ({} left out), {} observations, {} parameters "
                           "(+{} epoch parameters pre-eliminated), sigma0 {:.3f}\n",
                           r.day, used, r.stations.size() - used, r.observations, r.parameters,
                           r.epochParameters, r.sigma0);
  if (r.arc_h != 24.0)
    std::cout << fmt::format("arc of {:.1f} h (products of the day: 24 h; the whole arc: {})\n", r.arc_h,
                             r.arcSp3File.string());
  if (r.longArc_h > 0) {
    std::vector<double> rms;
    std::size_t n = 0;
    for (const auto& s : r.satellites)
      if (s.used && s.longArcSamples) {
        rms.push_back(s.longArcRms_m);
        n += s.longArcSamples;
      }
    std::sort(rms.begin(), rms.end());
    std::cout << fmt::format("long arc: {:.1f} h before the arc, {} a priori positions as observations (sigma {:.1f} cm), "
                             "the orbit against them: median 3D RMS {:.2f} cm\n",
                             r.longArc_h, n, 100 * r.longArcSigma_m, rms.empty() ? 0.0 : 100 * rms[rms.size() / 2]);
  }
  Table steps({"step", "s"});
  for (const auto& s : r.steps) steps.add({s.name, fmt::format("{:.1f}", s.seconds) + (s.cached ? " (cached)" : "")});
  steps.print(std::cout);
  if (const auto& a = r.ambiguity; a.mode == "fixed" && a.arcs > 0)
    std::cout << fmt::format("ambiguities: {} arcs, wide-lane fixed {:.1f} %, narrow-lane fixed {:.1f} %{}\n", a.arcs,
                             100.0 * static_cast<double>(a.wideLaneFixed) / static_cast<double>(a.arcs),
                             100.0 * static_cast<double>(a.narrowLaneFixed) / static_cast<double>(a.arcs),
                             a.truthArcs >= 0 ? fmt::format(" (wrong vs truth: wide-lane {}, narrow-lane {})",
                                                            a.wideLaneWrong, a.narrowLaneWrong) : "");
  Table st({"station", "fid", "phase RMS cm", "code RMS m", "phase obs", "dE cm", "dN cm", "dU cm"});
  for (const auto& s : r.stations) {
    if (!s.used) {
      st.add({s.station.station, "", "left out: " + s.skip, "", "", "", "", ""});
      continue;
    }
    const auto& p = s.station;
    st.add({p.station.substr(0, 4), s.fiducial ? "y" : "", fmt::format("{:.2f}", 100 * p.phaseRms_m),
            fmt::format("{:.3f}", p.codeRms_m), std::to_string(p.keptPhase),
            fmt::format("{:.1f}", 100 * p.differenceEnu_m.x()), fmt::format("{:.1f}", 100 * p.differenceEnu_m.y()),
            fmt::format("{:.1f}", 100 * p.differenceEnu_m.z())});
  }
  st.print(std::cout);
  Table sv({"sat", "block", "phase obs", "phase RMS cm", "x0 correction m"});
  for (const auto& s : r.satellites)
    sv.add({s.prn, s.block, s.used ? std::to_string(s.observations) : "left out: " + s.skip,
            s.used ? fmt::format("{:.2f}", 100 * s.phaseRms_m) : "", s.used ? fmt::format("{:.3f}", s.x0Correction_m) : ""});
  sv.print(std::cout);
  if (r.eop.estimated) {
    const auto& e = r.eop;
    std::cout << fmt::format("EOP corrections: xp {:+.3f} +- {:.3f} mas, yp {:+.3f} +- {:.3f} mas, "
                             "rates {:+.3f} / {:+.3f} mas/day, LOD {:+.4f} +- {:.4f} ms/day\n",
                             e.xp_mas, e.xpSigma_mas, e.yp_mas, e.ypSigma_mas, e.xpRate_masPerDay,
                             e.ypRate_masPerDay, e.lod_msPerDay, e.lodSigma_msPerDay);
  }
  std::cout << fmt::format("phase RMS {:.2f} cm, code RMS {:.3f} m; products: {} {} {}\n", 100 * r.phaseRms_m,
                           r.codeRms_m, r.sp3File.string(), r.clockFile.string(), r.erpFile.string());
}

// The day's products against a reference (issue 10 acceptance 0/1): orbits in R/A/C after a
// 7-parameter Helmert transformation, satellite clocks after one offset per epoch and per
// satellite, and the clock linear fits of the product.
struct Validation {
  std::optional<report::OrbitComparison> orbits;
  std::optional<report::ClockComparison> clocks;
  std::optional<report::ClockFitReport> clockFit;
};

Validation validate(const pod::PodResult& r, const PodArgs& a, Context& ctx) {
  Validation v;
  const auto& scales = ctx.timeScales();
  const auto catalogue = attitude::SatelliteCatalogue::fromFile(attitude::SatelliteCatalogue::defaultPath(), scales);
  const report::ClockSource ours = report::clockSource(r.clocks, r.clockFile.filename().string());
  report::ClockFitOptions cf = report::ClockFitOptions::fromConfig(ctx.config());
  v.clockFit = report::computeClockFit({ours}, cf, &catalogue);
  if (a.refSp3.empty()) return v;
  std::vector<std::filesystem::path> files(a.refSp3.begin(), a.refSp3.end());
  const std::vector<io::Sp3Data> ref = report::readOrbitProduct(files, scales);
  report::OrbitComparisonOptions oc = report::OrbitComparisonOptions::fromConfig(ctx.config());
  oc.helmert = true;
  v.orbits = report::compareOrbits({r.orbits}, ref, catalogue, oc);
  report::ClockSource refClk;
  if (!a.refClk.empty()) {
    for (const auto& f : a.refClk) {
      const auto c = report::clockSource(io::readRinexClock(f, scales), f);
      if (refClk.satellites.empty()) refClk = c;
      else report::appendClockSource(refClk, c);
    }
  } else {
    for (const auto& f : ref) {
      const auto c = report::clockSource(f, "reference SP3");
      if (refClk.satellites.empty()) refClk = c;
      else report::appendClockSource(refClk, c);
    }
  }
  v.clocks = report::compareClocks(ours, refClk);
  return v;
}

nlohmann::json validationJson(const Validation& v) {
  nlohmann::json j = nlohmann::json::object();
  if (v.orbits) {
    const auto& o = *v.orbits;
    nlohmann::json sys = nlohmann::json::object();
    for (const auto& [k, g] : o.perSystem)
      sys[k] = {{"satellites", g.satellites}, {"median_rms_3d_m", g.medianRms3d_m},
                {"rms_rac_m", {g.pooled.rms_m.x(), g.pooled.rms_m.y(), g.pooled.rms_m.z()}}};
    nlohmann::json sats = nlohmann::json::array();
    for (const auto& s : o.satellites)
      sats.push_back({{"sat", s.sat}, {"rms_3d_m", s.stats.rms3d_m},
                      {"rms_rac_m", {s.stats.rms_m.x(), s.stats.rms_m.y(), s.stats.rms_m.z()}},
                      {"excluded", s.excluded}, {"flag", s.flag}});
    const auto& h = o.helmert;
    j["orbits"] = {{"per_system", sys}, {"satellites", sats},
                   {"helmert", {{"translation_m", {h.translation_m.x(), h.translation_m.y(), h.translation_m.z()}},
                                {"rotation_mas", {h.rotation_rad.x() * 206264806.2, h.rotation_rad.y() * 206264806.2,
                                                  h.rotation_rad.z() * 206264806.2}},
                                {"scale_ppb", h.scale * 1e9}, {"rms_before_m", h.rmsBefore_m}, {"rms_after_m", h.rmsAfter_m}}}};
  }
  if (v.clocks) {
    nlohmann::json sats = nlohmann::json::array();
    for (const auto& s : v.clocks->satellites)
      sats.push_back({{"sat", s.sat}, {"rms_ns", s.rms_s * 1e9}, {"epochs", s.epochs}, {"excluded", s.excluded}, {"flag", s.flag}});
    j["clocks"] = {{"median_rms_ns", v.clocks->medianRms_s * 1e9}, {"epochs", v.clocks->epochs}, {"satellites", sats}};
  }
  if (v.clockFit) {
    nlohmann::json sys = nlohmann::json::object();
    for (const auto& [k, g] : v.clockFit->systems)
      sys[std::string(1, k)] = {{"satellites", g.satellites}, {"median_rms_ns", g.medianRms_s * 1e9}};
    nlohmann::json sats = nlohmann::json::array();
    for (const auto& s : v.clockFit->satellites)
      sats.push_back({{"sat", s.sat}, {"rms_ns", s.rms_s * 1e9}, {"used", s.used}, {"segments", s.segments}});
    j["clock_fit"] = {{"per_system", sys}, {"satellites", sats}};
  }
  return j;
}

void printValidation(const Validation& v) {
  if (v.orbits) {
    const auto& h = v.orbits->helmert;
    for (const auto& [k, g] : v.orbits->perSystem)
      std::cout << fmt::format("orbits vs reference, {}: {} satellites, median 3D RMS {:.2f} cm, RMS R/A/C {:.2f} / {:.2f} / {:.2f} cm\n",
                               k, g.satellites, 100 * g.medianRms3d_m, 100 * g.pooled.rms_m.x(),
                               100 * g.pooled.rms_m.y(), 100 * g.pooled.rms_m.z());
    std::cout << fmt::format("Helmert: T {:.1f} {:.1f} {:.1f} mm, R {:.3f} {:.3f} {:.3f} mas, D {:.3f} ppb\n",
                             1e3 * h.translation_m.x(), 1e3 * h.translation_m.y(), 1e3 * h.translation_m.z(),
                             h.rotation_rad.x() * 206264806.2, h.rotation_rad.y() * 206264806.2,
                             h.rotation_rad.z() * 206264806.2, h.scale * 1e9);
  }
  if (v.clockFit)
    for (const auto& [k, g] : v.clockFit->systems)
      std::cout << fmt::format("clock linear fits ({}): {} satellites, median RMS {:.3f} ns\n", k, g.satellites, g.medianRms_s * 1e9);
  if (v.clocks)
    std::cout << fmt::format("satellite clocks vs reference (offset per epoch and per satellite removed): median RMS {:.3f} ns over {} epochs\n",
                             v.clocks->medianRms_s * 1e9, v.clocks->epochs);
}

}  // namespace

void addPodCommand(CLI::App& app, Context& ctx) {
  auto* cmd = app.add_subcommand("pod", "Network POD of one day: orbits, clocks, stations, troposphere");
  auto a = std::make_shared<PodArgs>();
  cmd->add_option("--day", a->day, "The day, YYYY-DDD (GPST)")->required();
  cmd->add_option("--obs", a->obs, "RINEX observation files or folders of them (one station per file)")->required();
  cmd->add_option("--apriori", a->apriori, "A priori orbits: SP3 (a previous day's product, a perturbed truth) or RINEX navigation files (GPS/QZSS LNAV broadcast orbits and clocks, sampled every 5 min), told apart by content; fitted and propagated")->required();
  cmd->add_option("--navigation", a->navigation, "RINEX navigation files for the SPP a priori of the stations the SINEX lacks (pod.stations_not_in_sinex; default: the a priori orbits and clocks)")->check(CLI::ExistingFile);
  cmd->add_option("--apriori-fallback", a->aprioriFallback, "A priori orbits of the same kinds for the satellites that --apriori lacks (a campaign: the previous day's arc first, the day's navigation files or SP3 for a satellite left out of it)");
  cmd->add_option("--atx", a->atx, "Antenna files (ANTEX/NGS) (default: pod.antennas)");
  cmd->add_option("--stations", a->stations, "SINEX station coordinates (default: pod.stations; 'none')");
  cmd->add_option("--blq", a->blq, "Ocean loading BLQ (default: pod.ocean_loading)");
  cmd->add_option("--sats", a->sats, "Satellites, e.g. G01,G02 (default: every satellite of pod.systems)");
  cmd->add_option("--arc", a->arc, "Arc length in hours: 24, or 30 = 3+24+3 h from the neighbour days' RINEX in --obs (default: pod.arc_h); products stay 24 h, the whole arc goes to OUT/products/arc/");
  cmd->add_option("--long-arc", a->longArc, "Hours before the arc (0-36) over which the dynamics continue back with the a priori SP3's positions (a previous day's product) as observations of the orbit, sigma pod.long_arc_sigma_m (default: pod.long_arc_h; 0: none)")
      ->check(CLI::Range(0.0, 36.0));
  cmd->add_option("--interval", a->interval, "Processing interval in s (default: pod.interval_s)");
  cmd->add_option("--elevation-mask", a->mask, "Elevation mask in degrees (default: pod.elevation_mask_deg)");
  cmd->add_option("--systems", a->systems, "Systems, e.g. G or GJ (default: pod.systems)");
  cmd->add_option("--ambiguities", a->ambiguities, "float or fixed (default: pod.ambiguities)")
      ->check(CLI::IsMember({"float", "fixed"}));
  cmd->add_option("--ambiguity-truth", a->ambiguityTruth, "Simulation truth/ambiguities.json: wrong fixes in pod.json (default: pod.ar_truth)");
  cmd->add_option("--reference-sp3", a->refSp3, "Reference orbits (SP3) to compare the products with (Helmert + R/A/C)");
  cmd->add_option("--reference-clk", a->refClk, "Reference clocks (RINEX clock; default: the reference SP3 clocks)");
  cmd->add_option("--previous", a->previous, "The previous day's run (its folder, products/arc/ or SP3 files): report the orbit overlap of the two arcs (R/A/C, 3D RMS per satellite, median per system) in pod.json and here");
  cmd->add_option("--out", a->out, "Output folder (products in OUT/products, pod.json in OUT)");
  cmd->add_option("--json", a->json, "Also write the result JSON here ('-': stdout; default OUT/pod.json)");
  cmd->callback([&ctx, a] {
    pod::PodOptions opt = pod::PodOptions::fromConfig(ctx.config());
    if (a->interval > 0) opt.station.interval_s = a->interval;
    if (a->arc > 0) opt.arc_h = a->arc;
    if (a->longArc >= 0) opt.longArc_h = a->longArc;
    if (a->mask >= 0) opt.station.elevationMask_deg = a->mask;
    if (!a->systems.empty()) opt.station.systems = a->systems;
    if (!a->ambiguities.empty()) opt.ambiguity.mode = a->ambiguities;
    if (!a->ambiguityTruth.empty()) opt.ambiguity.truth = a->ambiguityTruth;
    const Config podCfg = ctx.config().section("pod");
    auto dataPath = [&ctx](const std::string& p) -> std::filesystem::path {
      if (p.empty() || p == "none") return {};
      const std::filesystem::path f(p);
      return f.is_absolute() ? f : ctx.dataDir() / f;
    };
    pod::PodInputs in;
    in.day = a->day;
    in.observations = observationFiles(a->obs);
    for (const auto& f : a->apriori) in.apriori.push_back(f);
    for (const auto& f : a->navigation) in.navigation.push_back(f);
    for (const auto& f : a->aprioriFallback) in.aprioriFallback.push_back(f);
    if (!a->atx.empty())
      for (const auto& f : a->atx) in.antennas.push_back(f);
    else
      for (const auto& f : podCfg.getStrings("antennas")) in.antennas.push_back(dataPath(f));
    in.sinex = a->stations.empty() ? dataPath(podCfg.getString("stations"))
                                   : (a->stations == "none" ? std::filesystem::path{} : std::filesystem::path(a->stations));
    in.blq = a->blq.empty() ? dataPath(podCfg.getString("ocean_loading")) : std::filesystem::path(a->blq);
    in.satellites = splitList(a->sats);
    in.out = a->out;
    in.configFile = ctx.configFile();
    const auto& scales = ctx.timeScales();
    in.previousEop = previousEop(a->previous, scales);
    int year = 0, doy = 0;
    if (std::sscanf(a->day.c_str(), "%d-%d", &year, &doy) != 2) throw Error("--day: expected YYYY-DDD");
    const time::Epoch t0 = scales.fromYearDoy(year, doy, 0.0, time::TimeScale::GPST);
    // The environment spans the a priori day before, the arc and a margin.
    const auto env = ctx.environment(t0 - 2.0 * 86400.0, t0 + 2.0 * 86400.0);
    const pod::PodResult r = pod::runPod(in, opt, ctx.config(), ctx.dataDir(), *env,
                                         [](const std::string& line) { std::cerr << (line + "\n"); });
    const Validation val = validate(r, *a, ctx);
    nlohmann::json j = podJson(r, scales);
    j["validation"] = validationJson(val);
    // The mean beta angle of each satellite over the day (the campaign report's abscissa).
    const auto beta = report::meanBetaAngles(r.orbits, *env);
    for (auto& e : j["satellites"])
      if (const auto it = beta.find(e["prn"].get<std::string>()); it != beta.end()) e["beta_deg"] = it->second;
    std::optional<PodOverlap> overlap;
    if (!a->previous.empty()) {
      const auto catalogue = attitude::SatelliteCatalogue::fromFile(attitude::SatelliteCatalogue::defaultPath(), scales);
      overlap = podOverlap(r.arcOrbits, a->previous, report::OrbitComparisonOptions::fromConfig(ctx.config()), catalogue, scales);
      j["overlap"] = overlapJson(*overlap, scales);
    }
    const std::string jsonPath = a->json.empty() ? (std::filesystem::path(a->out) / "pod.json").string() : a->json;
    if (jsonPath != "-" && jsonPath != (std::filesystem::path(a->out) / "pod.json").string())
      writeFileAtomically(std::filesystem::path(a->out) / "pod.json", j.dump(2) + "\n");
    emitReport(jsonPath, [&] { return j; }, [&] {
      printSummary(r);
      printValidation(val);
      if (overlap) printOverlap(*overlap, scales);
    });
  });
}

}  // namespace michi::app
