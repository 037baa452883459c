// The day page of michi report: pod.json of one michi pod run.
#include <fmt/format.h>

#include <array>
#include <cmath>
#include <map>
#include <limits>

#include "frames/geodetic.hpp"
#include "report/quality_report.hpp"
#include "report/svg_chart.hpp"

namespace michi::report {

namespace {

using nlohmann::json;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const json& arrayAt(const json& j, const std::string& key) {
  static const json empty = json::array();
  if (!j.is_object()) return empty;
  const auto it = j.find(key);
  return it != j.end() && it->is_array() ? *it : empty;
}

const json& objectAt(const json& j, const std::string& key) {
  static const json empty = json::object();
  if (!j.is_object()) return empty;
  const auto it = j.find(key);
  return it != j.end() && it->is_object() ? *it : empty;
}

std::string counts(const json& c) {
  std::string s;
  if (c.is_object())
    for (const auto& [k, v] : c.items()) s += fmt::format("{}{} {}", s.empty() ? "" : "; ", k, v.is_number() ? fmt::format("{:g}", v.get<double>()) : v.dump());
  return s;
}

// The estimated pole, rates and LOD with their sigmas, and the join with the previous day.
std::string eopText(const json& e) {
  if (!e.value("estimated", false)) return "not estimated";
  const json& c = objectAt(e, "corrections");
  const json& s = objectAt(e, "sigmas");
  const auto pm = [&](const char* k, int digits) {
    return fixed(number(c, k), digits) + " +- " + fixed(number(s, k), digits);
  };
  std::string t = fmt::format("xp {} mas, yp {} mas, rates {} / {} mas/day, LOD {} ms/day at {}", pm("xp_mas", 3),
                              pm("yp_mas", 3), pm("xp_rate_mas_per_day", 3), pm("yp_rate_mas_per_day", 3),
                              pm("lod_ms_per_day", 4), text(e, "reference"));
  const json& j = objectAt(e, "join");
  if (!j.empty())
    t += fmt::format("; joined to the previous day at {} (sigma {} mas): xp {} / {}, yp {} / {} mas (previous / this day)",
                     text(j, "at"), fixed(number(j, "sigma_mas"), 3), fixed(number(j, "previous_xp_mas"), 3),
                     fixed(number(j, "xp_mas"), 3), fixed(number(j, "previous_yp_mas"), 3), fixed(number(j, "yp_mas"), 3));
  return t;
}

void summary(HtmlPage& page, const json& d) {
  page.heading("Summary");
  const auto cm = [](std::optional<double> v) { return v ? fixed(*v * 100, 2) + " cm" : ""; };
  const json& amb = objectAt(d, "ambiguities");
  std::vector<std::vector<std::string>> rows{
      {"day", text(d, "day")},
      {"span (GPST)", text(d, "start") + " .. " + text(d, "end")},
      {"arc (h)", fixed(number(d, "arc_h"), 1)},
      {"long arc before it (h)", number(d, "long_arc_h").value_or(0) > 0
                                     ? fmt::format("{:.1f} (a priori positions as observations, sigma {})", *number(d, "long_arc_h"),
                                                   cm(number(d, "long_arc_sigma_m")))
                                     : "none"},
      {"observations", text(d, "observations")},
      {"parameters (+ pre-eliminated epoch parameters)", text(d, "parameters") + " (+ " + text(d, "epoch_parameters") + ")"},
      {"sigma0", fixed(number(d, "sigma0"), 3)},
      {"phase RMS", cm(number(d, "phase_rms_m"))},
      {"code RMS (m)", fixed(number(d, "code_rms_m"), 3)},
      {"iterations", std::to_string(arrayAt(d, "iterations").size())},
      {"peak RSS (MB)", fixed(number(d, "peak_rss_mb"), 0)},
      {"ambiguities", text(amb, "mode") + (number(amb, "wide_lane_fixed_fraction")
                                                ? fmt::format(" (wide-lane fixed {:.1f} %, narrow-lane {:.1f} %)",
                                                              100 * *number(amb, "wide_lane_fixed_fraction"),
                                                              100 * number(amb, "narrow_lane_fixed_fraction").value_or(0))
                                                : "")},
      {"EOP corrections", eopText(objectAt(d, "eop"))},
      {"warnings", std::to_string(arrayAt(d, "warnings").size())}};
  page.table({"item", "value"}, rows, "The day at a glance (pod.json)");
  std::vector<std::vector<std::string>> steps;
  double total = 0;
  for (const auto& s : arrayAt(d, "steps")) {
    total += number(s, "seconds").value_or(0);
    steps.push_back({text(s, "name"), fixed(number(s, "seconds"), 1), text(s, "cached"), counts(s.value("counts", json::object()))});
  }
  steps.push_back({"sum of steps", fixed(total, 1), "", ""});
  page.table({"step", "wall time (s)", "cached", "counts"}, steps, "Steps");
  std::vector<std::vector<std::string>> its;
  for (const auto& i : arrayAt(d, "iterations"))
    its.push_back({text(i, "number"), fixed(number(i, "sigma0"), 3), fixed(number(i, "max_orbit_correction_m"), 3),
                   fixed(number(i, "max_station_correction_m"), 3), text(i, "rejected"), text(i, "observations")});
  page.table({"iteration", "sigma0", "max orbit correction (m)", "max station correction (m)", "rejected", "observations"}, its,
             "Iterations");
}

void stations(HtmlPage& page, const json& d) {
  page.heading("Stations");
  const json& st = arrayAt(d, "stations");
  if (st.empty()) return page.missing("stations", "pod.json has no 'stations'");
  std::vector<MapPoint> pts;
  std::vector<std::vector<std::string>> rows;
  std::size_t used = 0;
  for (const auto& s : st) {
    const bool u = s.value("used", false);
    used += u;
    const auto& x = arrayAt(s, "position_ecef_m");
    if (x.size() == 3 && x[0].is_number()) {
      const frames::Geodetic g = frames::ecefToGeodetic(Eigen::Vector3d(x[0].get<double>(), x[1].get<double>(), x[2].get<double>()));
      MapPoint p{g.lon_rad * 180 / M_PI, g.lat_rad * 180 / M_PI, text(s, "station"), std::nullopt};
      if (u && number(s, "phase_rms_m")) p.value = *number(s, "phase_rms_m") * 1000;
      pts.push_back(p);
    }
    const json& dd = objectAt(s, "difference_to_apriori_m");
    const auto mm = [](std::optional<double> v) { return v ? fixed(*v * 1000, 1) : ""; };
    rows.push_back({text(s, "station"), u ? "yes" : "no", text(s, "fiducial"), text(s, "apriori_source"), mm(number(s, "phase_rms_m")),
                    fixed(number(s, "code_rms_m"), 3), text(s, "kept_phase"), mm(number(dd, "east")), mm(number(dd, "north")),
                    mm(number(dd, "up")), u ? fmt::format("{} warning(s)", arrayAt(s, "warnings").size()) : text(s, "reason")});
  }
  page.paragraph(fmt::format("{} of {} stations used.", used, st.size()));
  if (!pts.empty())
    page.figure(svgMap("Stations coloured by phase residual RMS", "phase RMS (mm)", pts),
                "Station map (plain longitude/latitude grid, no coastlines). Filled circles: used, colour = phase RMS; "
                "crosses: left out (reason in the table).");
  page.table({"station", "used", "fiducial", "a priori", "phase RMS (mm)", "code RMS (m)", "phase obs.", "dE (mm)", "dN (mm)", "dU (mm)",
              "reason / notes"},
             rows, "Stations: used and left out (dE/dN/dU: estimate - a priori)");
}

void satellites(HtmlPage& page, const json& d) {
  page.heading("Satellites");
  std::vector<std::vector<std::string>> rows;
  for (const auto& s : arrayAt(d, "satellites"))
    rows.push_back({text(s, "prn"), text(s, "block"), s.value("used", false) ? "yes" : "no", text(s, "observations"),
                    number(s, "phase_rms_m") ? fixed(*number(s, "phase_rms_m") * 1000, 1) : "",
                    number(s, "apriori_fit_rms_m") ? fixed(*number(s, "apriori_fit_rms_m") * 100, 1) : "",
                    number(s, "long_arc_rms_m") ? fixed(*number(s, "long_arc_rms_m") * 100, 1) : "",
                    fixed(number(s, "beta_deg"), 1), text(s, "reason")});
  if (rows.empty()) return page.missing("satellites", "pod.json has no 'satellites'");
  page.table({"satellite", "block", "used", "observations", "phase RMS (mm)", "a priori fit RMS (cm)",
              "long-arc positions RMS (cm)", "beta (deg)", "reason"},
             rows);
}

// Bars R/A/C (+ 3D) per satellite of a list of {sat, rms_rac_m[3], rms_3d_m}, and its table.
void racSection(HtmlPage& page, const json& sats, const std::string& title, const std::string& caption) {
  std::vector<std::string> cats;
  std::vector<std::vector<double>> v(4);
  std::vector<std::vector<std::string>> rows;
  for (const auto& s : sats) {
    const auto& rac = arrayAt(s, "rms_rac_m");
    const auto at = [&](std::size_t k) { return rac.size() == 3 && rac[k].is_number() ? rac[k].get<double>() * 100 : kNaN; };
    cats.push_back(text(s, "sat"));
    const double d3 = number(s, "rms_3d_m").value_or(kNaN) * 100;
    v[0].push_back(at(0)), v[1].push_back(at(1)), v[2].push_back(at(2)), v[3].push_back(d3);
    rows.push_back({cats.back(), fixed(at(0), 2), fixed(at(1), 2), fixed(at(2), 2), fixed(d3, 2), text(s, "flag")});
  }
  ChartAxes a;
  a.title = title;
  a.xLabel = "satellite";
  a.yLabel = "RMS (cm)";
  a.categories = cats;
  page.figure(svgBars(a, {"radial", "along-track", "cross-track", "3D"}, v), caption);
  page.table({"satellite", "radial (cm)", "along (cm)", "cross (cm)", "3D (cm)", "flag"}, rows, title);
}

void perSystem(HtmlPage& page, const json& o, const std::string& caption) {
  std::vector<std::vector<std::string>> rows;
  for (const auto& [k, p] : objectAt(o, "per_system").items()) {
    const auto& rac = arrayAt(p, "rms_rac_m");
    const auto at = [&](std::size_t i) { return rac.size() == 3 ? fixed(rac[i].get<double>() * 100, 2) : ""; };
    rows.push_back({k, text(p, "satellites"), fixed(number(p, "median_rms_3d_m").value_or(kNaN) * 100, 2), at(0), at(1), at(2)});
  }
  page.table({"system", "satellites", "median 3D RMS (cm)", "radial (cm)", "along (cm)", "cross (cm)"}, rows, caption);
}

void orbits(HtmlPage& page, const json& d) {
  page.heading("Orbits against the reference product");
  const json& o = objectAt(objectAt(d, "validation"), "orbits");
  if (o.empty()) return page.missing("orbit comparison", "pod.json has no validation.orbits (run michi pod with --reference-sp3)");
  perSystem(page, o, "Per system (after the Helmert transformation)");
  racSection(page, arrayAt(o, "satellites"), "Orbit differences to the reference per satellite",
             "RMS of the differences to the reference SP3 in radial, along-track, cross-track and 3D, after a 7-parameter Helmert transformation.");
  const json& h = objectAt(o, "helmert");
  if (!h.empty()) {
    const auto v3 = [&](const std::string& k, double f) {
      const auto& a = arrayAt(h, k);
      return a.size() == 3 ? fmt::format("{:.2f} {:.2f} {:.2f}", a[0].get<double>() * f, a[1].get<double>() * f, a[2].get<double>() * f) : "";
    };
    page.table({"Helmert", "value"},
               {{"translation (mm)", v3("translation_m", 1000)}, {"rotation (mas)", v3("rotation_mas", 1)},
                {"scale (ppb)", fixed(number(h, "scale_ppb"), 3)},
                {"RMS before / after (cm)", fixed(number(h, "rms_before_m").value_or(kNaN) * 100, 2) + " / " +
                                                 fixed(number(h, "rms_after_m").value_or(kNaN) * 100, 2)}});
  }
}

void overlap(HtmlPage& page, const json& d) {
  page.heading("Overlap with the day before");
  const json& o = objectAt(d, "overlap");
  if (o.empty()) return page.missing("overlap with the day before", "pod.json has no 'overlap' (run michi pod with --previous)");
  const json& w = objectAt(o, "window");
  page.paragraph(fmt::format("Common window {} .. {} ({} epochs).", text(w, "start"), text(w, "end"), text(w, "epochs")));
  perSystem(page, o, "Overlap per system");
  racSection(page, arrayAt(o, "satellites"), "Orbit overlap with the previous day's arc per satellite",
             "RMS of this arc minus the previous day's arc over the common window.");
}

void clocks(HtmlPage& page, const json& d) {
  page.heading("Clocks");
  const json& v = objectAt(d, "validation");
  const json& cf = objectAt(v, "clock_fit");
  const json& sats = arrayAt(cf, "satellites");
  std::vector<std::string> cats;
  std::vector<std::vector<double>> vals(1);
  std::vector<std::vector<std::string>> rows;
  for (const auto& s : sats) {
    cats.push_back(text(s, "sat"));
    vals[0].push_back(number(s, "rms_ns").value_or(kNaN));
    rows.push_back({cats.back(), fixed(number(s, "rms_ns"), 3), text(s, "segments")});
  }
  if (sats.empty()) {
    page.missing("clock linear-fit RMS per satellite",
                 cf.empty() ? "pod.json has no validation.clock_fit" : "pod.json has only the per-system medians (written by an older michi)");
  } else {
    ChartAxes a;
    a.title = "Clock linear-fit RMS per satellite";
    a.xLabel = "satellite";
    a.yLabel = "RMS (ns)";
    a.categories = cats;
    page.figure(svgBars(a, {"linear-fit RMS"}, vals), "RMS of the estimated satellite clocks about a linear fit per day (michi clocks method).");
    page.table({"satellite", "linear-fit RMS (ns)", "segments"}, rows, "Clock linear fits");
  }
  std::vector<std::vector<std::string>> sys;
  for (const auto& [k, p] : objectAt(cf, "per_system").items())
    sys.push_back({k, text(p, "satellites"), fixed(number(p, "median_rms_ns"), 3)});
  if (!sys.empty()) page.table({"system", "satellites", "median linear-fit RMS (ns)"}, sys);
  const json& c = objectAt(v, "clocks");
  if (c.empty()) return page.missing("clocks against the reference", "pod.json has no validation.clocks (run michi pod with --reference-sp3 / --reference-clk)");
  std::vector<std::vector<std::string>> cr;
  for (const auto& s : arrayAt(c, "satellites"))
    cr.push_back({text(s, "sat"), fixed(number(s, "rms_ns"), 3), text(s, "epochs"), text(s, "flag")});
  page.table({"satellite", "RMS vs reference (ns)", "epochs", "flag"}, cr,
             fmt::format("Clocks against the reference (one offset per epoch and satellite removed); median {} ns",
                         fixed(number(c, "median_rms_ns"), 3)));
}

void elevation(HtmlPage& page, const json& d) {
  page.heading("Residuals against elevation");
  std::map<double, std::array<double, 4>> bands;  // low -> high, sum phase^2, sum code^2, n
  for (const auto& s : arrayAt(d, "stations"))
    for (const auto& b : arrayAt(s, "elevation_bands")) {
      const double n = number(b, "phase_observations").value_or(0);
      auto& a = bands[number(b, "low_deg").value_or(0)];
      a[0] = number(b, "high_deg").value_or(0);
      a[1] += n * std::pow(number(b, "phase_rms_m").value_or(0), 2);
      a[2] += n * std::pow(number(b, "code_rms_m").value_or(0), 2);
      a[3] += n;
    }
  if (bands.empty())
    return page.missing("residuals against elevation", "pod.json has no stations[].elevation_bands (written by an older michi)");
  ChartSeries ph{"phase RMS (mm)", {}, {}, true};
  std::vector<std::vector<std::string>> rows;
  for (const auto& [lo, a] : bands) {
    if (a[3] <= 0) continue;
    ph.x.push_back((lo + a[0]) / 2);
    ph.y.push_back(std::sqrt(a[1] / a[3]) * 1000);
    rows.push_back({fmt::format("{:.0f}-{:.0f}", lo, a[0]), fixed(ph.y.back(), 2), fixed(std::sqrt(a[2] / a[3]), 3), fmt::format("{:.0f}", a[3])});
  }
  ChartAxes ax;
  ax.title = "Phase residual RMS against elevation (all stations)";
  ax.xLabel = "elevation (deg, band centre)";
  ax.yLabel = "phase RMS (mm)";
  ax.yMin = 0.0;
  page.figure(svgChart(ax, {ph}), "Ionosphere-free phase residual RMS per elevation band, pooled over the used stations.");
  page.table({"elevation band (deg)", "phase RMS (mm)", "code RMS (m)", "phase observations"}, rows);
}

void warnings(HtmlPage& page, const json& d) {
  page.heading("Warnings");
  std::vector<std::string> w;
  for (const auto& x : arrayAt(d, "warnings"))
    if (x.is_string() && w.size() < 300) w.push_back(x.get<std::string>());
  if (w.empty()) return page.paragraph("No warnings.");
  page.list(w);
}

}  // namespace

void guarded(HtmlPage& page, const std::string& part, const std::function<void()>& body) {
  try {
    body();
  } catch (const nlohmann::json::exception& e) {
    page.missing(part, std::string("malformed input: ") + e.what());
  } catch (const std::exception& e) {
    page.missing(part, e.what());
  }
}

HtmlPage dayReport(const std::filesystem::path& podDir, const std::vector<std::filesystem::path>& slr) {
  const std::filesystem::path file = std::filesystem::is_directory(podDir) ? podDir / "pod.json" : podDir;
  HtmlPage page("michi POD day report");
  const auto d = loadJson(file, "the POD day (pod.json)", page);
  if (d) {
    page.paragraph(fmt::format("Day {} from {}.", text(*d, "day"), file.string()));
    guarded(page, "summary", [&] { summary(page, *d); });
    guarded(page, "stations", [&] { stations(page, *d); });
    guarded(page, "satellites", [&] { satellites(page, *d); });
    guarded(page, "orbit comparison", [&] { orbits(page, *d); });
    guarded(page, "overlap with the day before", [&] { overlap(page, *d); });
    guarded(page, "clocks", [&] { clocks(page, *d); });
    guarded(page, "residuals against elevation", [&] { elevation(page, *d); });
  }
  std::vector<std::pair<std::string, nlohmann::json>> reports;
  for (const auto& f : slr)
    if (auto j = loadJson(f, fmt::format("SLR residuals ({})", f.filename().string()), page)) reports.emplace_back(f.filename().string(), *j);
  if (!reports.empty()) guarded(page, "SLR residuals", [&] { slrSection(page, reports); });
  else if (slr.empty()) {
    page.heading("SLR residuals");
    page.paragraph("No SLR normal points given for this day (michi report --slr FILE: michi slr --json output).");
  }
  if (d) guarded(page, "warnings", [&] { warnings(page, *d); });
  return page;
}

}  // namespace michi::report
