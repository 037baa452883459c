#include "app/pod_overlap.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <iostream>

#include "app/table.hpp"
#include "core/error.hpp"
#include "io/inspect.hpp"

namespace michi::app {

namespace {

std::vector<std::filesystem::path> sp3In(const std::filesystem::path& dir) {
  static const io::FormatInspector sp3 = io::sp3Inspector();
  std::vector<std::filesystem::path> v;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.is_regular_file() && sp3.detect(e.path(), io::fileHead(e.path(), 256))) v.push_back(e.path());
  std::sort(v.begin(), v.end());
  return v;
}

}  // namespace

std::vector<std::filesystem::path> previousArcFiles(const std::vector<std::string>& args) {
  std::vector<std::filesystem::path> out;
  for (const auto& a : args) {
    const std::filesystem::path p(a);
    if (std::filesystem::is_directory(p)) {
      std::vector<std::filesystem::path> v;
      for (const auto& d : {p / "products" / "arc", p / "products", p})
        if (std::filesystem::is_directory(d) && !(v = sp3In(d)).empty()) break;
      if (v.empty()) throw Error(fmt::format("--previous {}: no SP3 file in the folder (nor in products/arc/, products/)", a));
      out.insert(out.end(), v.begin(), v.end());
    } else if (std::filesystem::exists(p)) {
      out.push_back(p);
    } else {
      throw Error(fmt::format("--previous {}: no such file or folder", a));
    }
  }
  return out;
}

PodOverlap podOverlap(const io::Sp3Data& arc, const std::vector<std::string>& previous,
                      const report::OrbitComparisonOptions& options,
                      const attitude::SatelliteCatalogue& catalogue, const time::TimeScales& scales) {
  PodOverlap o;
  o.files = previousArcFiles(previous);
  const std::vector<io::Sp3Data> prev = report::readOrbitProduct(o.files, scales);
  report::OrbitComparisonOptions oc = options;
  oc.helmert = false;
  oc.step_s = 0.0;  // the common epochs: the overlap of the two arcs
  try {
    o.comparison = report::compareOrbits({arc}, prev, catalogue, oc);
  } catch (const Error& e) {
    o.note = fmt::format("no overlap with {}: {}", o.files.front().filename().string(), e.what());
  }
  return o;
}

nlohmann::json overlapJson(const PodOverlap& o, const time::TimeScales& scales) {
  nlohmann::json j;
  for (const auto& f : o.files) j["previous"].push_back(f.string());
  if (!o.comparison) {
    j["note"] = o.note;
    return j;
  }
  const auto& c = *o.comparison;
  j["window"] = {{"start", scales.iso(c.start, time::TimeScale::GPST, 0)},
                 {"end", scales.iso(c.end, time::TimeScale::GPST, 0)},
                 {"hours", (c.end - c.start) / 3600.0}, {"epochs", c.epochs}};
  for (const auto& [k, g] : c.perSystem)
    j["per_system"][k] = {{"satellites", g.satellites}, {"median_rms_3d_m", g.medianRms3d_m},
                          {"rms_rac_m", {g.pooled.rms_m.x(), g.pooled.rms_m.y(), g.pooled.rms_m.z()}}};
  j["satellites"] = nlohmann::json::array();
  for (const auto& s : c.satellites)
    j["satellites"].push_back({{"sat", s.sat}, {"block", s.block}, {"epochs", s.stats.n}, {"rms_3d_m", s.stats.rms3d_m},
                               {"rms_rac_m", {s.stats.rms_m.x(), s.stats.rms_m.y(), s.stats.rms_m.z()}},
                               {"excluded", s.excluded}, {"flag", s.flag}});
  return j;
}

void printOverlap(const PodOverlap& o, const time::TimeScales& scales) {
  if (!o.comparison) {
    std::cout << "orbit overlap: " << o.note << "\n";
    return;
  }
  const auto& c = *o.comparison;
  std::cout << fmt::format("orbit overlap with the previous arc ({} .. {}, {} epochs):\n",
                           scales.iso(c.start, time::TimeScale::GPST, 0), scales.iso(c.end, time::TimeScale::GPST, 0), c.epochs);
  Table t({"sat", "block", "epochs", "R cm", "A cm", "C cm", "3D cm", "flag"});
  for (const auto& s : c.satellites)
    t.add({s.sat, s.block, std::to_string(s.stats.n), fmt::format("{:.2f}", 100 * s.stats.rms_m.x()),
           fmt::format("{:.2f}", 100 * s.stats.rms_m.y()), fmt::format("{:.2f}", 100 * s.stats.rms_m.z()),
           fmt::format("{:.2f}", 100 * s.stats.rms3d_m), s.flag});
  t.print(std::cout);
  for (const auto& [k, g] : c.perSystem)
    std::cout << fmt::format("overlap {}: {} satellites, median 3D RMS {:.2f} cm, RMS R/A/C {:.2f} / {:.2f} / {:.2f} cm\n", k,
                             g.satellites, 100 * g.medianRms3d_m, 100 * g.pooled.rms_m.x(), 100 * g.pooled.rms_m.y(),
                             100 * g.pooled.rms_m.z());
}

}  // namespace michi::app
