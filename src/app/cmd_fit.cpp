// michi fit SP3... : fit the dynamic model to precise orbits, per satellite and day (issue 3).
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <iostream>
#include <map>
#include <sstream>

#include "app/commands.hpp"
#include "app/table.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "pod/fit_campaign.hpp"
#include "pod/overlaps.hpp"

namespace michi::app {

namespace {

struct FitArgs {
  std::vector<std::string> files;
  std::string sats = "all";
  std::string srp;
  std::string arc;  // empty: fit.arc_h
  std::string empAcc;
  std::string json;
  std::string sp3Out;
  std::string betaReport;
  std::string day;        // fit only the arc of this day (YYYY-DDD); the other files are neighbours
  std::string sp3ArcOut;  // the fitted orbits over the whole arc (30 h: 21:00 of d-1 to 03:00 of d+1)
  bool overlaps = false;
  bool constRadial = false;
  bool estimateEop = false;
  std::vector<std::string> estimate;   // --estimate: replaces dynamics.estimate
  std::vector<std::string> constrain;  // --constrain: before fit.parameter_sigmas (first wins)
};

std::vector<std::string> splitComma(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

double hours(const std::string& text, const char* option) {
  std::string t = text;
  if (!t.empty() && t.back() == 'h') t.pop_back();
  try {
    std::size_t n = 0;
    const double h = std::stod(t, &n);
    if (n == t.size() && h >= 0) return h;
  } catch (const std::exception&) {
  }
  throw Error(fmt::format("{} '{}': expected hours such as 24h", option, text));
}

nlohmann::json resultJson(const pod::ArcFit& arc, const pod::OrbitFitResult& r) {
  nlohmann::json j;
  j["sat"] = r.sat;
  j["day"] = arc.dayLabel;
  j["block"] = r.block;
  if (!r.fitted) {
    j["skipped"] = r.skipReason;
    j["flags"] = r.flags;
    return j;
  }
  j["flags"] = r.flags;
  j["rms_3d_m"] = r.rms3d_m;
  j["rms_radial_m"] = r.rmsRadial_m;
  j["rms_along_m"] = r.rmsAlong_m;
  j["rms_cross_m"] = r.rmsCross_m;
  j["beta_deg"] = r.betaMean_deg;
  j["beta_min_deg"] = r.betaMin_deg;
  j["beta_max_deg"] = r.betaMax_deg;
  j["mode"] = r.mode;
  j["eclipse_s"] = r.eclipse_s;
  j["iterations"] = r.iterations;
  j["observations"] = r.used;
  j["rejected"] = r.rejected;
  j["satellite"] = r.satellite;
  j["mass_kg"] = r.mass_kg;
  j["models"] = r.models;
  nlohmann::json params = nlohmann::json::object();
  for (const auto& p : r.parameters) {
    params[p.name] = {{"value", p.value}, {"sigma", p.sigma}};
    if (p.name.rfind("x0.", 0) != 0) params[p.name]["apriori"] = p.apriori;
    if (p.constraintSigma > 0.0) params[p.name]["constraint_sigma"] = p.constraintSigma;
  }
  j["params"] = params;
  nlohmann::json radial = nlohmann::json::object();
  for (const auto& [model, a] : r.meanRadial_mps2) radial[model] = a;
  j["mean_radial_mps2"] = radial;
  return j;
}

// The beta-angle report (seed paper Fig. 12): per satellite and day the Sun elevation above the
// orbit plane, the attitude mode flown, the fit RMS and the estimated ECOM parameters with their
// sigmas in nm/s^2 (michi's ECOM convention: positive towards the Sun, x nu (AU/d)^2).
nlohmann::json betaReportJson(const std::vector<pod::ArcFit>& arcs, const std::string& srp,
                              double arc_h) {
  nlohmann::json j;
  j["srp"] = srp;
  j["arc_h"] = arc_h;
  j["ecom_units"] = "nm/s^2";
  j["ecom_convention"] =
      "a = nu (AU/d)^2 [D e_D + Y e_Y + B e_B], positive towards the Sun; terminator frame "
      "(seed paper eq. 13) in orbit-normal mode";
  j["entries"] = nlohmann::json::array();
  for (const auto& arc : arcs)
    for (const auto& r : arc.satellites) {
      nlohmann::json e;
      e["sat"] = r.sat;
      e["day"] = arc.dayLabel;
      e["block"] = r.block;
      e["satellite"] = r.satellite;
      e["srp"] = srp;
      if (!r.fitted) {
        e["skipped"] = r.skipReason;
        j["entries"].push_back(e);
        continue;
      }
      e["mass_kg"] = r.mass_kg;
      e["beta_deg"] = r.betaMean_deg;
      e["beta_min_deg"] = r.betaMin_deg;
      e["beta_max_deg"] = r.betaMax_deg;
      e["mode"] = r.mode;
      e["eclipse_s"] = r.eclipse_s;
      e["rms_3d_m"] = r.rms3d_m;
      e["rms_radial_m"] = r.rmsRadial_m;
      e["rms_along_m"] = r.rmsAlong_m;
      e["rms_cross_m"] = r.rmsCross_m;
      e["observations"] = r.used;
      e["flags"] = r.flags;
      nlohmann::json apriori = nlohmann::json::array();
      for (const auto& m : r.models)
        if (m.rfind("PCGT", 0) == 0 || m.rfind("QZSS-TRP", 0) == 0 || m.rfind("SRP(", 0) == 0)
          apriori.push_back(m);
      e["apriori"] = apriori;
      nlohmann::json ecom = nlohmann::json::object();
      nlohmann::json optics = nlohmann::json::object();  // estimated PCGT optics (dimensionless)
      for (const auto& p : r.parameters) {
        const auto dot = p.name.find('.');
        if (dot == std::string::npos) continue;
        const std::string family = p.name.substr(0, dot);
        if (family == "PCGT") {
          optics[p.name.substr(dot + 1)] = {
              {"value", p.value}, {"sigma", p.sigma}, {"apriori", p.apriori}};
          continue;
        }
        if (family != "ECOM" && family != "ECOM2") continue;
        e["ecom_model"] = family;
        ecom[p.name.substr(dot + 1)] = {{"value", p.value * 1e9}, {"sigma", p.sigma * 1e9}};
      }
      e["ecom"] = ecom;
      if (!optics.empty()) e["optics"] = optics;
      j["entries"].push_back(e);
    }
  return j;
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : "; ") + x;
  return s.empty() ? "unexplained" : s;
}

void printTable(const std::vector<pod::ArcFit>& arcs) {
  Table t({"day", "sat", "block", "obs", "3D cm", "R cm", "A cm", "C cm", "beta", "mode",
           "ecl min", "it", "note"});
  auto cm = [](double m) { return fmt::format("{:.2f}", 100.0 * m); };
  for (const auto& arc : arcs)
    for (const auto& r : arc.satellites) {
      if (!r.fitted) {
        t.add({arc.dayLabel, r.sat, r.block, "", "", "", "", "", "", "", "", "", "skipped: " + r.skipReason});
        continue;
      }
      t.add({arc.dayLabel, r.sat, r.block, std::to_string(r.used), cm(r.rms3d_m), cm(r.rmsRadial_m),
             cm(r.rmsAlong_m), cm(r.rmsCross_m), fmt::format("{:.1f}", r.betaMean_deg), r.mode,
             fmt::format("{:.0f}", r.eclipse_s / 60.0), std::to_string(r.iterations),
             r.rms3d_m > 0.10 ? joined(r.flags) : ""});
    }
  t.print(std::cout);
  std::vector<double> gps;
  for (const auto& arc : arcs)
    for (const auto& r : arc.satellites)
      if (r.fitted && r.sat[0] == 'G') gps.push_back(r.rms3d_m);
  if (!gps.empty()) {
    std::sort(gps.begin(), gps.end());
    std::cout << fmt::format("\nGPS: {} fits, median 3D RMS {:.2f} cm, max {:.2f} cm\n", gps.size(),
                             100.0 * gps[gps.size() / 2], 100.0 * gps.back());
  }
}

void printOverlaps(const std::vector<pod::Overlap>& overlaps) {
  std::cout << "\nOrbit overlaps (30 h arcs, day d vs d+1 over 21:00-03:00):\n";
  Table t({"days", "sat", "n", "3D cm", "R cm", "A cm", "C cm"});
  auto cm = [](double m) { return fmt::format("{:.2f}", 100.0 * m); };
  std::map<std::string, std::vector<double>> perSat;
  for (const auto& o : overlaps) {
    t.add({o.days, o.sat, std::to_string(o.samples), cm(o.rms3d_m), cm(o.rmsRadial_m),
           cm(o.rmsAlong_m), cm(o.rmsCross_m)});
    perSat[o.sat].push_back(o.rms3d_m);
  }
  t.print(std::cout);
  std::vector<double> all;
  for (const auto& o : overlaps)
    if (o.sat[0] == 'G') all.push_back(o.rms3d_m);
  if (!all.empty()) {
    std::sort(all.begin(), all.end());
    std::cout << fmt::format("\nGPS overlaps: {}, median 3D RMS {:.2f} cm\n", all.size(),
                             100.0 * all[all.size() / 2]);
  }
}

}  // namespace

void addFitCommand(CLI::App& app, Context& ctx) {
  auto* cmd = app.add_subcommand(
      "fit", "Fit the dynamic orbit model to precise orbits (SP3), per satellite and day");
  auto a = std::make_shared<FitArgs>();
  cmd->add_option("SP3", a->files, "SP3 files of consecutive days (.gz read directly)")->required();
  cmd->add_option("--sats", a->sats, "Satellites, e.g. G01,J02, or all (GPS+QZSS)")->capture_default_str();
  cmd->add_option("--srp", a->srp, "Radiation-pressure model (default: dynamics.srp), e.g. ecom2, ecom5, boxwing+ecom5");
  cmd->add_option("--arc", a->arc, "Arc length: 24h or 30h (3+24+3 h); default fit.arc_h");
  cmd->add_option("--emp-acc", a->empAcc, "Empirical R/A/C accelerations, interval e.g. 12h");
  cmd->add_flag("--const-radial", a->constRadial,
                "Estimate one constant radial acceleration per satellite and arc (CONST.R.0; "
                "dynamics.constant_radial)");
  cmd->add_flag("--estimate-eop", a->estimateEop,
                "Estimate the pole, its rates and LOD of the SP3's own frame with the orbits, common to "
                "the satellites of an arc (fit.estimate_eop)");
  cmd->add_option("--json", a->json, "Write every figure as JSON to this file");
  cmd->add_flag("--overlaps", a->overlaps, "Orbit overlaps of consecutive 30 h arcs (day d vs d+1, 21:00-03:00)");
  cmd->add_option("--beta-report", a->betaReport,
                  "Write the beta-angle report (beta, mode, RMS, ECOM parameters in nm/s^2) as JSON; "
                  "plot with scripts/plot-beta-report.py");
  cmd->add_option("--sp3-out", a->sp3Out, "Write the fitted orbits as SP3 (one day: this file; several: DAY inserted)");
  cmd->add_option("--day", a->day,
                  "Fit only the arc of this day (YYYY-DDD); the other files are its neighbours "
                  "(a campaign's per-day job: files of d-1, d, d+1)");
  cmd->add_option("--sp3-arc-out", a->sp3ArcOut,
                  "Write the fitted orbits over the whole arc (30 h: 3 h either side of the day) as "
                  "SP3 at the interval of the day's file, for overlaps (several days: DAY inserted)");
  cmd->add_option("--estimate", a->estimate,
                  "Force-model parameters to estimate besides the defaults, glob patterns of their "
                  "names, e.g. 'PCGT.*.rho,PCGT.*.delta' (replaces dynamics.estimate)")
      ->delimiter(',');
  cmd->add_option("--constrain", a->constrain,
                  "A priori constraints PATTERN=SIGMA (SI units), e.g. 'PCGT.*=0.1,ECOM.*=3e-10' "
                  "(before fit.parameter_sigmas; first match wins)")
      ->delimiter(',');
  cmd->callback([&ctx, a] {
    Config config = ctx.config();
    const auto& scales = ctx.timeScales();
    pod::FitRequest req;
    for (const auto& f : a->files) req.files.push_back(io::readSp3(f, scales, io::Sp3Mode::Lenient));
    for (const auto& f : req.files)
      for (const auto& p : f.problems)
        spdlog::warn("{}: line {}: {}{}", f.header.agency, p.line, p.sat.empty() ? "" : p.sat + ": ", p.message);
    if (a->sats != "all") req.sats = splitComma(a->sats);
    req.onlyDay = a->day;
    req.srp = a->srp;
    req.arc_h = a->arc.empty() ? config.section("fit").getDouble("arc_h") : hours(a->arc, "--arc");
    if (req.arc_h != 24.0 && req.arc_h != 30.0) throw Error("--arc: expected 24h or 30h");
    req.fit = pod::OrbitFitOptions::fromConfig(config);
    req.estimateEop = a->estimateEop || config.section("fit").getBool("estimate_eop");
    if (!a->constrain.empty()) {
      auto c = pod::parseParameterSigmas(a->constrain);
      c.insert(c.end(), req.fit.parameterSigmas.begin(), req.fit.parameterSigmas.end());
      req.fit.parameterSigmas = std::move(c);
    }
    auto dynOptions = pod::DynamicsOptions::fromConfig(config, ctx.dataDir());
    if (!a->estimate.empty()) dynOptions.estimate = a->estimate;
    if (a->constRadial) dynOptions.constantRadial = true;
    if (!a->empAcc.empty()) dynOptions.empiricalInterval_s = hours(a->empAcc, "--emp-acc") * 3600.0;
    const auto [first, last] = pod::epochSpan(req.files);
    const auto env = ctx.environment(first - 86400.0, last + 86400.0);
    const pod::DynamicsFactory dynamics(dynOptions, ctx.dataDir(), *env);
    const auto arcs = pod::fitDays(req, dynamics, *env,
                                   [](std::size_t done, std::size_t total, const std::string& what) {
                                     spdlog::info("[{}/{}] fitted {}", done, total, what);
                                   });
    printTable(arcs);
    for (const auto& arc : arcs)
      if (arc.eop.estimated)
        std::cout << fmt::format("{}: EOP of the SP3 frame (corrections to the a priori at {}, {} passes, {} satellites): "
                                 "xp {:+.3f} mas, yp {:+.3f} mas, rates {:+.3f} / {:+.3f} mas/day, LOD {:+.4f} ms/day\n",
                                 arc.dayLabel, scales.iso(arc.eop.reference, time::TimeScale::GPST, 0), arc.eopPasses,
                                 arc.eopSatellites, arc.eop.xp_mas, arc.eop.yp_mas, arc.eop.xpRate_masPerDay, arc.eop.ypRate_masPerDay,
                                 arc.eop.lod_msPerDay);
    std::vector<pod::Overlap> overlaps;
    if (a->overlaps) {
      if (req.arc_h <= 24.0) throw Error("--overlaps needs arcs longer than a day: --arc 30h");
      overlaps = pod::orbitOverlaps(arcs, 300.0, env.get());
      printOverlaps(overlaps);
    }
    if (!a->json.empty()) {
      nlohmann::json j;
      j["overlaps"] = nlohmann::json::array();
      for (const auto& o : overlaps)
        j["overlaps"].push_back({{"sat", o.sat}, {"days", o.days}, {"samples", o.samples},
                                 {"rms_3d_m", o.rms3d_m}, {"rms_radial_m", o.rmsRadial_m},
                                 {"rms_along_m", o.rmsAlong_m}, {"rms_cross_m", o.rmsCross_m}});
      j["satellites"] = nlohmann::json::array();
      for (const auto& arc : arcs)
        for (const auto& r : arc.satellites) j["satellites"].push_back(resultJson(arc, r));
      j["eop"] = nlohmann::json::array();
      for (const auto& arc : arcs)
        if (arc.eop.estimated)
          j["eop"].push_back({{"day", arc.dayLabel}, {"reference", scales.iso(arc.eop.reference, time::TimeScale::GPST, 0)},
                              {"passes", arc.eopPasses}, {"satellites", arc.eopSatellites}, {"xp_mas", arc.eop.xp_mas}, {"yp_mas", arc.eop.yp_mas},
                              {"xp_rate_mas_per_day", arc.eop.xpRate_masPerDay},
                              {"yp_rate_mas_per_day", arc.eop.ypRate_masPerDay}, {"lod_ms_per_day", arc.eop.lod_msPerDay}});
      j["arc_h"] = req.arc_h;
      j["srp"] = req.srp.empty() ? dynOptions.srp : req.srp;
      writeFileAtomically(a->json, j.dump(2) + "\n");
    }
    if (!a->betaReport.empty()) {
      writeFileAtomically(a->betaReport,
                          betaReportJson(arcs, req.srp.empty() ? dynOptions.srp : req.srp, req.arc_h)
                                  .dump(2) +
                              "\n");
      spdlog::info("wrote {}", a->betaReport);
    }
    auto dayPath = [&arcs](std::string path, const pod::ArcFit& arc) {
      if (arcs.size() > 1) {
        const auto dot = path.rfind('.');
        path.insert(dot == std::string::npos ? path.size() : dot, "_" + arc.dayLabel);
      }
      return path;
    };
    if (!a->sp3Out.empty()) {
      for (const auto& arc : arcs) {
        const std::string path = dayPath(a->sp3Out, arc);
        io::writeSp3(path, pod::fittedSp3(arc, *arc.centre, *env), scales);
        spdlog::info("wrote {}", path);
      }
    }
    if (!a->sp3ArcOut.empty()) {
      for (const auto& arc : arcs) {
        // The epochs of the whole arc at the day file's interval: fittedSp3 samples the fitted
        // trajectory at the epochs of the file it is given.
        io::Sp3Data span;
        span.header = arc.centre->header;
        const auto& ep = arc.centre->epochs;
        const double step = span.header.interval_s > 0   ? span.header.interval_s
                            : ep.size() > 1 ? ep[1].time - ep[0].time
                                            : 900.0;
        for (time::Epoch t = arc.start; !(arc.end < t); t += step) {
          io::Sp3Epoch e;
          e.time = t;
          span.epochs.push_back(e);
        }
        if (!span.epochs.empty()) span.header.firstEpoch = span.epochs.front().time;
        const std::string path = dayPath(a->sp3ArcOut, arc);
        io::writeSp3(path, pod::fittedSp3(arc, span, *env), scales);
        spdlog::info("wrote {}", path);
      }
    }
  });
}

}  // namespace michi::app
