#pragma once
// The orbit overlap of a `michi pod` run with the previous day's arc (issue 10: "Reports in
// the same run: overlap with the previous day's product where present (michi compare)"):
// this run's whole-arc orbit (products/arc/ for 30 h arcs, else the day's SP3) against the SP3
// files of the previous run (--previous: its products/arc/ folder, its output folder, or SP3
// files), at their common epochs: for consecutive 30 h arcs the 6 h D-1 21:00 .. D 03:00.
// No Helmert transformation (both arcs are in the same frame); R/A/C of this run's orbit.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "io/sp3.hpp"
#include "report/orbit_comparison.hpp"
#include "time/time_scales.hpp"

namespace michi::app {

// The previous arc's SP3 files: files as given; a folder: OUT/products/arc/ if it exists, else
// products/, else the folder itself, every file that is SP3 by content.
std::vector<std::filesystem::path> previousArcFiles(const std::vector<std::string>& args);

struct PodOverlap {
  std::vector<std::filesystem::path> files;
  std::optional<report::OrbitComparison> comparison;  // nullopt: no common epoch
  std::string note;                                   // why there is none
};

PodOverlap podOverlap(const io::Sp3Data& arc, const std::vector<std::string>& previous,
                      const report::OrbitComparisonOptions& options,
                      const attitude::SatelliteCatalogue& catalogue, const time::TimeScales& scales);

nlohmann::json overlapJson(const PodOverlap& o, const time::TimeScales& scales);
void printOverlap(const PodOverlap& o, const time::TimeScales& scales);

}  // namespace michi::app
