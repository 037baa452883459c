// michi spp: single point positioning of one station from code and broadcast ephemerides (or
// precise SP3 orbits and clocks).
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <iostream>

#include "app/commands.hpp"
#include "app/epoch_arg.hpp"
#include "app/table.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "pod/spp.hpp"

namespace michi::app {

namespace {

struct SppArgs {
  std::string obs, json, epochs, systems, from, to, ionosphere;
  std::vector<std::string> nav, sp3, clk;
  double interval = -1, mask = -1;
};

nlohmann::json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
nlohmann::json enu(const Eigen::Vector3d& v) {
  return {{"east", v.x()}, {"north", v.y()}, {"up", v.z()}};
}

nlohmann::json resultJson(const pod::SppResult& r, const time::TimeScales& scales) {
  nlohmann::json j;
  j["station"] = r.station;
  j["first"] = scales.iso(r.first, time::TimeScale::GPST, 0);
  j["last"] = scales.iso(r.last, time::TimeScale::GPST, 0);
  j["ionosphere"] = r.ionosphere;
  j["position_ecef_m"] = vec(r.position_m);
  j["antenna_position_ecef_m"] = vec(r.antennaPosition_m);
  j["position_geodetic"] = {{"lat_deg", r.geodetic.lat_rad * 180.0 / M_PI},
                            {"lon_deg", r.geodetic.lon_rad * 180.0 / M_PI},
                            {"h_m", r.geodetic.h_m}};
  j["apriori_ecef_m"] = vec(r.apriori_m);
  j["difference_to_apriori_m"] = enu(r.differenceEnu_m);
  j["scatter_enu_m"] = enu(r.scatterEnu_m);
  j["sigma_mean_enu_m"] = enu(r.sigmaMeanEnu_m);
  j["static_epochs"] = r.staticEpochs;
  j["static_outliers"] = r.staticOutliers;
  j["epochs_total"] = r.epochsTotal;
  j["epochs_solved"] = r.epochsSolved;
  j["epochs_rejected"] = r.epochsRejected;
  j["skipped"] = r.skipped;
  j["satellites_without_ephemeris"] = r.satellitesWithoutEphemeris;
  j["exclusions"] = r.exclusions;
  j["if_observations"] = r.ifObservations;
  j["single_frequency_observations"] = r.singleFrequencyObservations;
  j["mean_pdop"] = r.meanPdop;
  j["mean_satellites"] = r.meanSatellites;
  j["residual_rms_m"] = r.residualRms_m;
  j["isb_mean_m"] = r.isbMean_m;
  j["isb_epochs"] = r.isbEpochs;
  j["per_satellite"] = nlohmann::json::object();
  for (const auto& [k, v] : r.perSatellite)
    j["per_satellite"][k] = {{"used", v.used}, {"excluded", v.excluded}, {"rms_m", v.rms_m}};
  j["warnings"] = r.warnings;
  j["seconds"] = r.seconds;
  return j;
}

std::string f3(double x) { return fmt::format("{:.3f}", x); }

void printSummary(const pod::SppResult& r) {
  std::cout << fmt::format("SPP {}, {} epochs: {} solved, ionosphere {}\n", r.station, r.epochsTotal,
                           r.epochsSolved, r.ionosphere);
  Table pos({"", "X m", "Y m", "Z m", "lat deg", "lon deg", "h m"});
  pos.add({"static (marker)", f3(r.position_m.x()), f3(r.position_m.y()), f3(r.position_m.z()),
           fmt::format("{:.8f}", r.geodetic.lat_rad * 180 / M_PI),
           fmt::format("{:.8f}", r.geodetic.lon_rad * 180 / M_PI), f3(r.geodetic.h_m)});
  pos.add({"a priori (header)", f3(r.apriori_m.x()), f3(r.apriori_m.y()), f3(r.apriori_m.z()), "", "", ""});
  pos.print(std::cout);
  std::cout << fmt::format("minus a priori: E {} N {} U {} m\n", f3(r.differenceEnu_m.x()),
                           f3(r.differenceEnu_m.y()), f3(r.differenceEnu_m.z()));
  std::cout << fmt::format("epoch scatter (std): E {} N {} U {} m over {} epochs ({} left out of the mean)\n",
                           f3(r.scatterEnu_m.x()), f3(r.scatterEnu_m.y()), f3(r.scatterEnu_m.z()),
                           r.staticEpochs, r.staticOutliers);
  std::cout << fmt::format("mean PDOP {:.2f}, mean satellites {:.1f}, residual RMS {} m, screening exclusions {}\n",
                           r.meanPdop, r.meanSatellites, f3(r.residualRms_m), r.exclusions);
  if (r.isbEpochs)
    std::cout << fmt::format("GPS-QZSS clock offset: mean {} m over {} epochs\n", f3(r.isbMean_m), r.isbEpochs);
  for (const auto& [k, v] : r.epochsRejected) std::cout << fmt::format("epochs rejected, {}: {}\n", k, v);
  for (const auto& [k, v] : r.skipped) std::cout << fmt::format("observations skipped, {}: {}\n", k, v);
  if (!r.satellitesWithoutEphemeris.empty()) {
    std::string s;
    for (const auto& x : r.satellitesWithoutEphemeris) s.append(" ").append(x);
    std::cout << "satellites without ephemeris:" << s << "\n";
  }
  Table sat({"satellite", "used", "excluded", "RMS m"});
  for (const auto& [k, v] : r.perSatellite)
    sat.add({k, std::to_string(v.used), std::to_string(v.excluded), f3(v.rms_m)});
  sat.print(std::cout);
}

}  // namespace

void addSppCommand(CLI::App& app, Context& ctx) {
  auto* cmd = app.add_subcommand("spp", "Single point positioning from code and broadcast (or precise) ephemerides");
  auto a = std::make_shared<SppArgs>();
  cmd->add_option("--obs", a->obs, "RINEX observation file (RINEX 2/3/4, CRX, .gz)")->required();
  auto* nav = cmd->add_option("--nav", a->nav, "RINEX navigation files (GPS/QZSS LNAV)");
  auto* sp3 = cmd->add_option("--sp3", a->sp3, "Precise orbits (SP3) instead of --nav: IF code only");
  cmd->add_option("--clk", a->clk, "RINEX clock files for --sp3 (default: the SP3 clocks)")->needs(sp3);
  nav->excludes(sp3);
  cmd->add_option("--systems", a->systems, "Systems, e.g. G or GJ (default: spp.systems)");
  cmd->add_option("--interval", a->interval, "Processing interval in s, 0 = all (default: spp.interval_s)");
  cmd->add_option("--elevation-mask", a->mask, "Elevation mask in degrees (default: spp.elevation_mask_deg)");
  cmd->add_option("--ionosphere", a->ionosphere, "auto, if or klobuchar (default: spp.ionosphere)");
  cmd->add_option("--from", a->from, "First epoch processed (GPST)");
  cmd->add_option("--to", a->to, "End of the processing (exclusive, GPST)");
  cmd->add_option("--json", a->json, "Write the result as JSON to this file ('-': stdout)");
  cmd->add_option("--epochs", a->epochs, "Write the per-epoch solutions (text) to this file");
  cmd->callback([&ctx, a] {
    pod::SppOptions opt = pod::SppOptions::fromConfig(ctx.config());
    if (a->interval >= 0) opt.interval_s = a->interval;
    if (a->mask >= 0) opt.elevationMask_deg = a->mask;
    if (!a->systems.empty()) opt.systems = a->systems;
    if (!a->ionosphere.empty()) opt.ionosphere = a->ionosphere;
    if (opt.ionosphere != "auto" && opt.ionosphere != "if" && opt.ionosphere != "klobuchar")
      throw Error("--ionosphere: expected auto, if or klobuchar");
    const auto& scales = ctx.timeScales();
    if (!a->from.empty()) opt.from = EpochArg{a->from, "gpst"}.epoch(scales);
    if (!a->to.empty()) opt.to = EpochArg{a->to, "gpst"}.epoch(scales);
    pod::SppInputs in;
    in.observations = a->obs;
    for (const auto& f : a->nav) in.navigation.push_back(f);
    if (a->nav.empty() && a->sp3.empty()) throw Error("spp: give --nav or --sp3");
    std::optional<obs::PreciseEphemeris> precise;
    std::optional<pod::detail::PreciseSatelliteSource> source;
    if (!a->sp3.empty()) {
      const std::vector<std::filesystem::path> sp3Files(a->sp3.begin(), a->sp3.end());
      const std::vector<std::filesystem::path> clkFiles(a->clk.begin(), a->clk.end());
      precise.emplace(sp3Files, clkFiles, scales);
      in.precise = &source.emplace(*precise);
    }
    const pod::SppResult r =
        pod::runSpp(in, opt, scales, [](const std::string& stage) { spdlog::info("spp: {}", stage); });
    emitReport(
        a->json, [&] { return resultJson(r, scales); }, [&] { printSummary(r); }, a->epochs,
        [&](const std::string& path) { pod::writeSppEpochs(path, r, scales); });
  });
}

}  // namespace michi::app
