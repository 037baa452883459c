// michi ppp: precise point positioning of one station on precise orbits and clocks (issue 5).
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <iostream>

#include "app/commands.hpp"
#include "app/epoch_arg.hpp"
#include "app/table.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "frames/geodetic.hpp"
#include "pod/ppp.hpp"

namespace michi::app {

namespace {

struct PppArgs {
  std::string obs;
  std::vector<std::string> sp3, clk, atx, bia;
  std::string blq, sinex, json, residuals, from, to;
  bool isStatic = false, isKinematic = false, ar = false, floatOnly = false;
  double interval = 0, mask = -1;
  std::string systems;
};

nlohmann::json statsJson(const pod::PppStats& s) {
  return {{"phase_rms_m", s.phaseRms_m},
          {"code_rms_m", s.codeRms_m},
          {"code_noise_m", s.codeNoise_m},
          {"observations", s.phaseObservations},
          {"code_observations", s.codeObservations}};
}

nlohmann::json xyz(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

// The ambiguity resolution's keys (beside position_ecef_m, then the fixed position).
void ambiguityJson(const pod::PppResult& r, const time::TimeScales& scales, nlohmann::json& j) {
  const pod::PppAmbiguityReport& a = r.ar;
  j["ambiguities"] = a.attempted ? "fixed" : "float";
  if (!a.attempted) return;
  j["ambiguity_fixed_fraction"] = a.fixedFraction;
  j["time_to_first_fix_s"] = a.timeToFirstFix_s ? nlohmann::json(*a.timeToFirstFix_s) : nlohmann::json(nullptr);
  j["position_float_ecef_m"] = xyz(a.floatPosition_m);
  j["sigma_float_enu_m"] = xyz(a.floatSigmaEnu_m);
  j["difference_float_to_apriori_m"] = {{"east", a.floatDifferenceEnu_m.x()},
                                        {"north", a.floatDifferenceEnu_m.y()},
                                        {"up", a.floatDifferenceEnu_m.z()}};
  j["phase_rms_float_m"] = a.floatPhaseRms_m;
  j["ambiguity_resolution"] = {{"ambiguities", a.ambiguities},
                               {"candidates", a.integerArcs},
                               {"wide_lane_fixed", a.wideLaneFixed},
                               {"narrow_lane_fixed", a.narrowLaneFixed},
                               {"ratio", a.ratio},
                               {"success_rate", a.successRate},
                               {"receiver_wide_lane_cycles", a.receiverWideLane_cycles},
                               {"narrow_lane_scatter_cycles", a.narrowLaneScatter_cycles},
                               {"warnings", a.warnings},
                               {"float_satellites", a.floatSatellites}};
  if (r.kinematic) {
    j["kinematic_float"] = nlohmann::json::array();
    for (const auto& k : a.floatKinematic)
      j["kinematic_float"].push_back({{"epoch", scales.iso(k.epoch, time::TimeScale::GPST, 0)},
                                      {"position_ecef_m", xyz(k.position_m)}});
  }
}

nlohmann::json resultJson(const pod::PppResult& r, const time::TimeScales& scales) {
  nlohmann::json j;
  j["station"] = r.station;
  j["receiver_antenna"] = r.receiverAntenna;
  j["mode"] = r.kinematic ? "kinematic" : "static";
  j["first"] = scales.iso(r.first, time::TimeScale::GPST, 0);
  j["last"] = scales.iso(r.last, time::TimeScale::GPST, 0);
  j["position_ecef_m"] = {r.position_m.x(), r.position_m.y(), r.position_m.z()};
  j["position_geodetic"] = {{"lat_deg", r.geodetic.lat_rad * 180.0 / M_PI},
                            {"lon_deg", r.geodetic.lon_rad * 180.0 / M_PI},
                            {"h_m", r.geodetic.h_m}};
  j["sigma_enu_m"] = {r.sigmaEnu_m.x(), r.sigmaEnu_m.y(), r.sigmaEnu_m.z()};
  j["apriori_ecef_m"] = {r.apriori_m.x(), r.apriori_m.y(), r.apriori_m.z()};
  j["apriori_source"] = r.aprioriSource;
  j["difference_to_apriori_m"] = {{"east", r.differenceEnu_m.x()},
                                  {"north", r.differenceEnu_m.y()},
                                  {"up", r.differenceEnu_m.z()}};
  j["phase_rms_m"] = r.phaseRms_m;
  j["code_rms_m"] = r.codeRms_m;
  j["code_noise_m"] = r.overall.codeNoise_m;
  j["sigma0"] = r.sigma0;
  j["kept_fraction"] = r.keptFraction;
  j["candidates"] = r.candidates;
  j["kept_phase"] = r.keptPhase;
  j["kept_code"] = r.keptCode;
  j["epochs"] = r.epochs;
  j["arcs"] = r.arcs;
  j["parameters"] = r.parameters;
  j["iterations"] = r.iterations;
  j["screening_rounds"] = r.screeningRounds;
  j["isb_m"] = r.isb_m;
  j["gradient_ne_m"] = {r.gradientNE_m(0), r.gradientNE_m(1)};
  j["per_system"] = nlohmann::json::object();
  for (const auto& [k, v] : r.perSystem) j["per_system"][k] = statsJson(v);
  j["per_satellite"] = nlohmann::json::object();
  for (const auto& [k, v] : r.perSatellite) j["per_satellite"][k] = statsJson(v);
  j["per_elevation"] = nlohmann::json::array();
  for (const auto& b : r.perElevation) {
    nlohmann::json e = statsJson(b.stats);
    e["low_deg"] = b.low_deg;
    e["high_deg"] = b.high_deg;
    j["per_elevation"].push_back(e);
  }
  j["ztd_m"] = nlohmann::json::array();
  for (const auto& z : r.ztd)
    j["ztd_m"].push_back({{"epoch", scales.iso(z.start, time::TimeScale::GPST, 0)},
                          {"value", z.value_m},
                          {"wet", z.wet_m},
                          {"sigma", z.sigma_m}});
  j["rejected"] = r.rejected;
  j["preprocessing"] = r.preprocessing;
  for (const auto& [sys, v] : r.noiseGfZenith_m) j["preprocessing_noise"][sys]["gf_residual_zenith_m"] = v;
  for (const auto& [sys, v] : r.noiseMwZenith_cycles) j["preprocessing_noise"][sys]["mw_zenith_cycles"] = v;
  j["warnings"] = r.warnings;
  j["skipped_satellites"] = r.skippedSatellites;
  j["antenna_fallbacks"] = r.antennaFallbacks;
  j["timing_s"] = {{"model", r.modelSeconds}, {"solve", r.solveSeconds}};
  j["observations_modelled"] = r.observationsModelled;
  ambiguityJson(r, scales, j);
  if (r.kinematic) {
    j["kinematic"] = nlohmann::json::array();
    for (const auto& k : r.kinematicPositions)
      j["kinematic"].push_back({{"epoch", scales.iso(k.epoch, time::TimeScale::GPST, 0)},
                                {"position_ecef_m", {k.position_m.x(), k.position_m.y(), k.position_m.z()}}});
  }
  return j;
}

// Fixed vs float: the fixing rates, the time to first fix and the position difference.
void printAmbiguities(const pod::PppResult& r) {
  const pod::PppAmbiguityReport& a = r.ar;
  const Eigen::Vector3d d = frames::ecefToEnu(r.geodetic, r.position_m - a.floatPosition_m);
  Table t({"ambiguities", "candidates", "wide-lane fixed", "narrow-lane fixed", "fixed %", "ratio", "TTFF s",
           "fixed-float E/N/U cm"});
  t.add({std::to_string(a.ambiguities), std::to_string(a.integerArcs), std::to_string(a.wideLaneFixed),
         std::to_string(a.narrowLaneFixed), fmt::format("{:.1f}", 100.0 * a.fixedFraction), fmt::format("{:.1f}", a.ratio),
         a.timeToFirstFix_s ? fmt::format("{:.0f}", *a.timeToFirstFix_s) : std::string("-"),
         fmt::format("{:.2f} {:.2f} {:.2f}", 100 * d.x(), 100 * d.y(), 100 * d.z())});
  t.print(std::cout);
  for (const auto& [sat, why] : a.floatSatellites) std::cout << fmt::format("float {}: {}\n", sat, why);
}

void printSummary(const pod::PppResult& r) {
  auto cm = [](double m) { return fmt::format("{:.2f}", 100.0 * m); };
  std::cout << fmt::format("PPP {} ({}), {} epochs, {} arcs, antenna '{}'\n", r.station,
                           r.kinematic ? "kinematic" : "static", r.epochs, r.arcs, r.receiverAntenna);
  Table pos({"", "X m", "Y m", "Z m", "lat deg", "lon deg", "h m"});
  pos.add({"estimate", fmt::format("{:.4f}", r.position_m.x()), fmt::format("{:.4f}", r.position_m.y()),
           fmt::format("{:.4f}", r.position_m.z()), fmt::format("{:.9f}", r.geodetic.lat_rad * 180 / M_PI),
           fmt::format("{:.9f}", r.geodetic.lon_rad * 180 / M_PI), fmt::format("{:.4f}", r.geodetic.h_m)});
  if (r.ar.attempted) {
    const Eigen::Vector3d& f = r.ar.floatPosition_m;
    const frames::Geodetic g = frames::ecefToGeodetic(f);
    pos.add({"float", fmt::format("{:.4f}", f.x()), fmt::format("{:.4f}", f.y()), fmt::format("{:.4f}", f.z()),
             fmt::format("{:.9f}", g.lat_rad * 180 / M_PI), fmt::format("{:.9f}", g.lon_rad * 180 / M_PI),
             fmt::format("{:.4f}", g.h_m)});
  }
  pos.print(std::cout);
  if (r.ar.attempted) printAmbiguities(r);
  std::cout << fmt::format("minus a priori ({}): E {} N {} U {} cm   (sigma E {} N {} U {} cm)\n",
                           r.aprioriSource, cm(r.differenceEnu_m.x()), cm(r.differenceEnu_m.y()),
                           cm(r.differenceEnu_m.z()), cm(r.sigmaEnu_m.x()), cm(r.sigmaEnu_m.y()),
                           cm(r.sigmaEnu_m.z()));
  // "code noise m": the floor of the code RMS (PppStats::codeNoise_m).
  const std::vector<std::string> head{"phase obs", "phase RMS cm", "code obs", "code RMS m", "code noise m"};
  auto row = [&](const std::string& name, const pod::PppStats& v) {
    return std::vector<std::string>{name, std::to_string(v.phaseObservations), cm(v.phaseRms_m),
                                    std::to_string(v.codeObservations), fmt::format("{:.3f}", v.codeRms_m),
                                    fmt::format("{:.3f}", v.codeNoise_m)};
  };
  std::vector<std::string> sysHead{"system"};
  sysHead.insert(sysHead.end(), head.begin(), head.end());
  Table t(sysHead);
  for (const auto& [k, v] : r.perSystem) t.add(row(k, v));
  t.add(row("all", r.overall));
  t.print(std::cout);
  std::vector<std::string> elHead{"elevation deg"};
  elHead.insert(elHead.end(), head.begin(), head.end());
  Table el(elHead);
  for (const auto& b : r.perElevation)
    el.add(row(fmt::format("{:.0f}-{:.0f}", b.low_deg, b.high_deg), b.stats));
  el.print(std::cout);
  std::cout << fmt::format("kept {:.2f} % of {} phase observations; sigma0 {:.3f}\n",
                           100.0 * r.keptFraction, r.candidates, r.sigma0);
  if (!r.ztd.empty()) {
    double lo = 1e9, hi = -1e9, sum = 0;
    for (const auto& z : r.ztd) {
      lo = std::min(lo, z.value_m);
      hi = std::max(hi, z.value_m);
      sum += z.value_m;
    }
    std::cout << fmt::format("ZTD: {} pieces, mean {:.4f} m, min {:.4f}, max {:.4f}\n", r.ztd.size(),
                             sum / static_cast<double>(r.ztd.size()), lo, hi);
  }
  for (const auto& [k, v] : r.rejected) std::cout << fmt::format("rejected {}: {}\n", k, v);
  if (!r.skippedSatellites.empty()) {
    std::string s;
    for (const auto& x : r.skippedSatellites) s += " " + x;
    std::cout << "satellites without products:" << s << "\n";
  }
}

}  // namespace

void addPppCommand(CLI::App& app, Context& ctx) {
  auto* cmd = app.add_subcommand("ppp", "Precise point positioning of one station (static or kinematic)");
  auto a = std::make_shared<PppArgs>();
  cmd->add_option("--obs", a->obs, "RINEX observation file (RINEX 2/3/4, CRX, .gz)")->required();
  cmd->add_option("--sp3", a->sp3, "Precise orbit files (SP3), consecutive days")->required();
  cmd->add_option("--clk", a->clk, "RINEX clock files (default: the SP3 clocks)");
  cmd->add_option("--atx", a->atx, "Antenna files (ANTEX or NGS), searched in order")->required();
  cmd->add_option("--blq", a->blq, "Ocean loading coefficients (BLQ)");
  cmd->add_option("--sinex", a->sinex, "SINEX file for the a priori position (else the RINEX header)");
  cmd->add_flag("--static", a->isStatic, "One position for the run (default: ppp.mode)");
  cmd->add_flag("--kinematic", a->isKinematic, "A position per epoch");
  cmd->add_option("--interval", a->interval, "Processing interval in s (default: ppp.interval_s)");
  cmd->add_option("--elevation-mask", a->mask, "Elevation mask in degrees (default: ppp.elevation_mask_deg)");
  cmd->add_option("--systems", a->systems, "Systems, e.g. G or GJ (default: ppp.systems)");
  cmd->add_option("--from", a->from, "First epoch processed (GPST)");
  cmd->add_option("--to", a->to, "End of the processing (exclusive, GPST)");
  cmd->add_option("--bia", a->bia, "Bias-SINEX files of satellite OSBs (code and phase), applied to the observations");
  cmd->add_flag("--ar", a->ar, "Integer ambiguity resolution (PPP-AR; needs --bia; default: ppp.ambiguities)");
  cmd->add_flag("--float", a->floatOnly, "Float ambiguities (also with --bia)");
  cmd->add_option("--json", a->json, "Write the result as JSON to this file ('-': stdout)");
  cmd->add_option("--residuals", a->residuals, "Write the residuals (text) to this file");
  cmd->callback([&ctx, a] {
    pod::PppOptions opt = pod::PppOptions::fromConfig(ctx.config());
    if (a->isStatic && a->isKinematic) throw Error("--static and --kinematic exclude each other");
    if (a->isStatic) opt.kinematic = false;
    if (a->isKinematic) opt.kinematic = true;
    if (a->ar && a->floatOnly) throw Error("--ar and --float exclude each other");
    if (a->ar) opt.ar.enabled = true;
    if (a->floatOnly) opt.ar.enabled = false;
    if (a->interval > 0) opt.interval_s = a->interval;
    if (a->mask >= 0) opt.elevationMask_deg = a->mask;
    if (!a->systems.empty()) opt.systems = a->systems;
    const auto& scales = ctx.timeScales();
    if (!a->from.empty()) opt.from = EpochArg{a->from, "gpst"}.epoch(scales);
    if (!a->to.empty()) opt.to = EpochArg{a->to, "gpst"}.epoch(scales);
    pod::PppInputs in;
    in.observations = a->obs;
    for (const auto& f : a->sp3) in.sp3.push_back(f);
    for (const auto& f : a->clk) in.clocks.push_back(f);
    for (const auto& f : a->atx) in.antennas.push_back(f);
    for (const auto& f : a->bia) in.biases.push_back(f);
    in.blq = a->blq;
    in.sinex = a->sinex;
    const pod::PppResult r = pod::runPpp(
        in, opt, scales,
        [&ctx](const time::Epoch& start, const time::Epoch& end) {
          return std::shared_ptr<const force::EnvironmentProvider>(ctx.environment(start, end));
        },
        [](const std::string& stage) { spdlog::info("ppp: {}", stage); });
    emitReport(
        a->json, [&] { return resultJson(r, scales); }, [&] { printSummary(r); }, a->residuals,
        [&](const std::string& path) { pod::writePppResiduals(path, r, scales); });
  });
}

}  // namespace michi::app
