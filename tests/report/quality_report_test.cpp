// michi report's pages (report/quality_report): built from small pod.json / campaign / slr JSON
// files written here; a missing or malformed input must leave a page that renders and names
// the missing part. The browser check of real pages is tests/report/report_browser_test.sh.
#include "report/quality_report.hpp"

#include <gtest/gtest.h>

#include <fmt/format.h>
#include <unistd.h>

#include <fstream>
#include <regex>

#include "report/svg_chart.hpp"

namespace michi::report {

namespace {

namespace fs = std::filesystem;

struct TempDir {
  fs::path path = fs::temp_directory_path() / fmt::format("michi-report-test-{}-{}", ::getpid(),
                                                          ::testing::UnitTest::GetInstance()->current_test_info()->name());
  TempDir() { fs::create_directories(path); }
  ~TempDir() { fs::remove_all(path); }
};

void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

// A pod.json of two stations and two satellites with every part the day page draws.
nlohmann::json podJson() {
  using nlohmann::json;
  json sat = {{"prn", "G01"}, {"block", "GPS-IIF"}, {"used", true}, {"observations", 100}, {"phase_rms_m", 0.008},
              {"apriori_fit_rms_m", 0.03}, {"beta_deg", 12.5}, {"force_parameters", {{"ECOM2.D0", -1e-7}}}};
  json qzs = sat;
  qzs["prn"] = "J01";
  qzs["block"] = "QZS-1";
  json out = {{"prn", "G04"}, {"used", false}, {"reason", "no observation"}};
  json st = {{"station", "WTZR"}, {"used", true}, {"fiducial", true}, {"position_ecef_m", {4075580.4, 931853.9, 4801568.2}},
             {"phase_rms_m", 0.0072}, {"code_rms_m", 0.9}, {"kept_phase", 500},
             {"difference_to_apriori_m", {{"east", 0.001}, {"north", -0.002}, {"up", 0.004}}},
             {"elevation_bands", {{{"low_deg", 10}, {"high_deg", 20}, {"phase_rms_m", 0.012}, {"code_rms_m", 1.5}, {"phase_observations", 100}},
                                  {{"low_deg", 20}, {"high_deg", 30}, {"phase_rms_m", 0.008}, {"code_rms_m", 1.0}, {"phase_observations", 200}}}}};
  json left = {{"station", "BADG"}, {"used", false}, {"reason", "corrupt file <line 1>"}};
  json rac = {{"sat", "G01"}, {"rms_3d_m", 0.05}, {"rms_rac_m", {0.02, 0.04, 0.02}}, {"flag", ""}};
  return {{"day", "2016-044"}, {"start", "2016-02-13T00:00:00"}, {"end", "2016-02-13T23:55:00"}, {"observations", 1000},
          {"parameters", 300}, {"sigma0", 1.1}, {"phase_rms_m", 0.0085}, {"code_rms_m", 1.2},
          {"steps", {{{"name", "inputs"}, {"seconds", 0.4}, {"cached", false}, {"counts", {{"files", 2}}}}}},
          {"iterations", {{{"number", 1}, {"sigma0", 1.1}}}}, {"stations", {st, left}}, {"satellites", {sat, qzs, out}},
          {"validation", {{"orbits", {{"per_system", {{"GPS", {{"satellites", 1}, {"median_rms_3d_m", 0.05}, {"rms_rac_m", {0.02, 0.04, 0.02}}}}}},
                                      {"satellites", {rac}}}},
                          {"clock_fit", {{"per_system", {{"G", {{"satellites", 1}, {"median_rms_ns", 0.4}}}}},
                                         {"satellites", {{{"sat", "G01"}, {"rms_ns", 0.4}, {"segments", 1}}}}}},
                          {"clocks", {{"median_rms_ns", 0.45}, {"satellites", {{{"sat", "G01"}, {"rms_ns", 0.45}}}}}}}},
          {"overlap", {{"window", {{"start", "a"}, {"end", "b"}, {"epochs", 72}}}, {"satellites", {rac}}}},
          {"warnings", {"BADG: left out"}}};
}

// Every inline SVG is closed, and no element loads anything.
void expectSelfContained(const std::string& html) {
  std::size_t open = 0, close = 0;
  for (std::size_t p = 0; (p = html.find("<svg", p)) != std::string::npos; ++p) ++open;
  for (std::size_t p = 0; (p = html.find("</svg>", p)) != std::string::npos; ++p) ++close;
  EXPECT_EQ(open, close);
  EXPECT_FALSE(std::regex_search(html, std::regex(R"((src|href)\s*=\s*["']?(https?:)?//)")));
  EXPECT_EQ(html.find("<script"), std::string::npos);
}

}  // namespace

TEST(QualityReport, DayPageHasEveryPart) {
  TempDir t;
  write(t.path / "pod.json", podJson().dump());
  const HtmlPage page = dayReport(t.path, {});
  const std::string html = page.html();
  EXPECT_TRUE(page.missingParts().empty()) << page.missingParts().front();
  for (const char* part : {"Stations coloured by phase residual RMS", "Orbit differences to the reference per satellite",
                           "Orbit overlap with the previous day", "Clock linear-fit RMS per satellite",
                           "Phase residual RMS against elevation", "corrupt file &lt;line 1&gt;", "WTZR"})
    EXPECT_NE(html.find(part), std::string::npos) << part;
  // The pooled band RMS: sqrt((100 * 12^2 + 0) / 100) = 12.00 mm in the 10-20 band.
  EXPECT_NE(html.find("<td>10-20</td><td>12.00</td>"), std::string::npos);
  EXPECT_NE(html.find("<td>long arc before it (h)</td><td>none</td>"), std::string::npos);
  expectSelfContained(html);
}

// A long-arc run (michi pod --long-arc): the summary names it, the satellites' table gives the
// RMS of each orbit against the a priori positions before the day.
TEST(QualityReport, DayPageShowsTheLongArc) {
  TempDir t;
  nlohmann::json j = podJson();
  j["long_arc_h"] = 24.0;
  j["long_arc_sigma_m"] = 0.02;
  j["satellites"][0]["long_arc_samples"] = 96;
  j["satellites"][0]["long_arc_rms_m"] = 0.0207;
  write(t.path / "pod.json", j.dump());
  const std::string html = dayReport(t.path, {}).html();
  EXPECT_NE(html.find("<td>24.0 (a priori positions as observations, sigma 2.00 cm)</td>"), std::string::npos);
  EXPECT_NE(html.find("long-arc positions RMS (cm)"), std::string::npos);
  EXPECT_NE(html.find("<td>2.1</td>"), std::string::npos);  // 0.0207 m
}

TEST(QualityReport, DayPageShowsTheEopAndTheStationsApriori) {
  TempDir t;
  nlohmann::json j = podJson();
  j["eop"] = {{"estimated", true}, {"reference", "2019-04-09T12:00:00.000"},
              {"corrections", {{"xp_mas", 0.038}, {"yp_mas", 0.062}, {"xp_rate_mas_per_day", 0.019},
                               {"yp_rate_mas_per_day", -0.067}, {"lod_ms_per_day", 0.0047}}},
              {"sigmas", {{"xp_mas", 0.007}, {"yp_mas", 0.007}, {"xp_rate_mas_per_day", 0.017},
                          {"yp_rate_mas_per_day", 0.022}, {"lod_ms_per_day", 0.0013}}},
              {"join", {{"at", "2019-04-09T00:00:00"}, {"sigma_mas", 0.02}, {"previous_xp_mas", 0.044},
                        {"previous_yp_mas", -0.174}, {"xp_mas", 0.029}, {"yp_mas", 0.096}}}};
  j["stations"][0]["apriori_source"] = "spp";
  write(t.path / "pod.json", j.dump());
  const std::string html = dayReport(t.path, {}).html();
  EXPECT_NE(html.find("xp 0.038 +- 0.007 mas, yp 0.062 +- 0.007 mas"), std::string::npos);
  EXPECT_NE(html.find("joined to the previous day at 2019-04-09T00:00:00 (sigma 0.020 mas)"), std::string::npos);
  EXPECT_NE(html.find("<th scope=\"col\">a priori</th>"), std::string::npos);
  EXPECT_NE(html.find("<td>spp</td>"), std::string::npos);
}

TEST(QualityReport, MissingAndMalformedInputsAreNamed) {
  TempDir t;
  // Absent pod.json: the page renders, naming it.
  const HtmlPage none = dayReport(t.path / "nowhere", {});
  ASSERT_EQ(none.missingParts().size(), 1u);
  EXPECT_NE(none.missingParts()[0].find("pod.json"), std::string::npos);
  EXPECT_NE(none.html().find("Missing: the POD day"), std::string::npos);
  // Truncated JSON: file and line named.
  std::string text = podJson().dump(1);
  write(t.path / "bad" / "pod.json", text.substr(0, text.size() / 2));
  const HtmlPage bad = dayReport(t.path / "bad", {t.path / "absent-slr.json"});
  ASSERT_GE(bad.missingParts().size(), 2u);
  EXPECT_NE(bad.missingParts()[0].find("pod.json:"), std::string::npos);
  EXPECT_NE(bad.missingParts()[0].find("expected JSON"), std::string::npos);
  EXPECT_NE(bad.missingParts()[1].find("absent-slr.json"), std::string::npos);
  // Valid JSON of the wrong shape: every part drawn or named, no exception.
  nlohmann::json j = podJson();
  j["stations"] = 5;
  j["validation"]["orbits"]["satellites"] = {{{"sat", "G01"}, {"rms_rac_m", "x"}}};
  j.erase("overlap");
  j["validation"]["clock_fit"].erase("satellites");
  write(t.path / "odd" / "pod.json", j.dump());
  const HtmlPage odd = dayReport(t.path / "odd", {});
  std::string all;
  for (const auto& m : odd.missingParts()) all += m + "\n";
  EXPECT_NE(all.find("stations: pod.json has no 'stations'"), std::string::npos) << all;
  EXPECT_NE(all.find("overlap with the day before"), std::string::npos) << all;
  EXPECT_NE(all.find("clock linear-fit RMS per satellite"), std::string::npos) << all;
  expectSelfContained(odd.html());
}

TEST(QualityReport, CampaignPageAgainstBeta) {
  TempDir t;
  for (int d : {98, 99}) {
    nlohmann::json fit = {{"satellites", {{{"sat", "J01"}, {"rms_3d_m", 0.05}, {"beta_deg", 10.0 + d - 98}, {"block", "QZS-1"},
                                            {"params", {{"ECOM2.D0", {{"value", -9e-8}}}}}},
                                           {{"sat", "G01"}, {"rms_3d_m", 0.02}, {"beta_deg", 40.0}, {"block", "GPS-IIF"}}}}};
    write(t.path / "2019" / fmt::format("{:03d}", d) / "fit.json", fit.dump());
  }
  write(t.path / "summary.json", R"({"days": [{"day": "2019-098", "status": "done"}, {"day": "2019-099", "status": "done"}]})");
  write(t.path / "overlaps" / "2019-098_2019-099.json",
        R"({"satellites": [{"sat": "J01", "rms_3d_m": 0.30, "rms_radial_m": 0.10}, {"sat": "G01", "rms_3d_m": 0.05, "rms_radial_m": 0.01}]})");
  const HtmlPage page = campaignReport({{"run", t.path}}, {}, {});
  const std::string html = page.html();
  EXPECT_NE(html.find("Overlap 3D RMS against the beta angle (QZSS)"), std::string::npos);
  EXPECT_NE(html.find("ECOM D0 against the beta angle"), std::string::npos);
  // ECOM D0 in nm/s^2 and the J01 overlap of day 099 in the tables.
  EXPECT_NE(html.find("<td>-90</td>"), std::string::npos);
  EXPECT_NE(html.find("<td>run</td><td>2019-099</td><td>J01</td><td>11.0</td><td>30</td>"), std::string::npos);
  // No clocks in a fit campaign, no SLR given: named.
  std::string all;
  for (const auto& m : page.missingParts()) all += m + "\n";
  EXPECT_NE(all.find("clock linear-fit RMS"), std::string::npos);
  EXPECT_NE(all.find("SLR bias/STD against beta"), std::string::npos);
  expectSelfContained(html);
}

TEST(QualityReport, SlrPageMarksSimulatedData) {
  TempDir t;
  nlohmann::json r = {{"simulated", true},
                      {"per_target", {{"qzs1", {{"n", 2}, {"mean_m", 0.0004}, {"std_m", 0.005}, {"rms_m", 0.005}}}}},
                      {"per_station", {{"7090 YARL", {{"n", 2}, {"mean_m", 0.0004}, {"std_m", 0.005}, {"rms_m", 0.005}}}}},
                      {"residuals", {{{"target", "qzs1"}, {"beta_deg", 12.0}, {"elevation_deg", 40}, {"fitted_m", 0.004}, {"used", true}},
                                     {{"target", "qzs1"}, {"beta_deg", 13.0}, {"elevation_deg", 50}, {"fitted_m", -0.003}, {"used", true}},
                                     {{"target", "qzs1"}, {"beta_deg", 13.0}, {"elevation_deg", 12}, {"fitted_m", 0.9}, {"used", false},
                                      {"flag", "above max residual"}}}}};
  write(t.path / "slr.json", r.dump());
  const HtmlPage page = slrReport({t.path / "slr.json"});
  const std::string html = page.html();
  EXPECT_NE(html.find("SIMULATED normal points"), std::string::npos);
  EXPECT_NE(html.find("SLR residuals against the beta angle"), std::string::npos);
  EXPECT_NE(html.find("above max residual"), std::string::npos);  // the outlier listed
  EXPECT_NE(html.find("<td>qzs1</td><td>10 .. 15</td><td>2</td><td>0.5</td>"), std::string::npos);
  expectSelfContained(html);
}

TEST(SvgChart, EscapesTextAndTicks) {
  EXPECT_EQ(xmlEscape("a<b & \"c\""), "a&lt;b &amp; &quot;c&quot;");
  const auto t = niceTicks(0.0, 9.3);
  ASSERT_GE(t.size(), 4u);
  EXPECT_DOUBLE_EQ(t[1] - t[0], 2.0);
  ChartAxes a;
  a.title = "R<A>";
  const std::string svg = svgChart(a, {{"s", {1, 2}, {3, std::nan("")}, true}});
  EXPECT_NE(svg.find("R&lt;A&gt;"), std::string::npos);
  EXPECT_EQ(svg.find("nan"), std::string::npos);
}

}  // namespace michi::report
