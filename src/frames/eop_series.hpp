#pragma once
// A daily (or any spacing) series of Earth orientation parameters, interpolated to any epoch,
// plus the IERS 2010 sub-daily variations (frames/subdaily_eop).
//
// Interpolation: Lagrange with N points (earth_orientation.interpolation_points, even, 2..8),
// N/2 on each side of the epoch. UT1 is interpolated as UT1-TAI, which is continuous: UT1-UTC
// steps by 1 s at each leap second. UT1-UTC is then given back with the TAI-UTC in force at the
// epoch. Rows before 1972-01-01 are dropped (UTC with rate offsets is not supported).
//
// Missing values: LOD and dX, dY are interpolated over the rows that have them (finals
// predictions lack them at the end). Where those rows do not surround the epoch with N/2 points
// on each side, LOD (or dX, dY) is zero and a warning is logged once per series.
// x_p, y_p and UT1 outside the span (fewer than N/2 rows on a side) throw OutOfSpanError.
#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "frames/eop_values.hpp"
#include "frames/subdaily_eop.hpp"
#include "io/eop_row.hpp"
#include "time/epoch.hpp"
#include "time/leap_seconds.hpp"
#include "time/time_scales.hpp"

namespace michi::frames {

struct EopSeriesOptions {
  int interpolationPoints = 4;
  SubdailyEopOptions subdaily{};      // both on by default, as config/default.yaml
  std::filesystem::path iersTablesDir;  // needed when a sub-daily model is on

  // From the config sections "earth_orientation" (points, sub-daily switches) and
  // "data.iers2010_tables" (relative to dataDir unless absolute).
  static EopSeriesOptions fromConfig(const Config& root, const std::filesystem::path& dataDir);
};

class EopSeries {
 public:
  // Throws Error for invalid options or fewer rows than interpolation points (after dropping
  // those before 1972), InputError when a table of the sub-daily model is malformed.
  EopSeries(io::EopData data, std::shared_ptr<const time::LeapSeconds> leapSeconds,
            EopSeriesOptions options = {});

  // Interpolated values plus the sub-daily variations switched on in the options.
  EopValues at(const time::Epoch& e) const;
  // Interpolated values only (what the daily series says).
  EopValues interpolated(const time::Epoch& e) const;
  // The sub-daily variations alone at e, their tidal arguments formed with the UT1 given as
  // ut1MinusTai_s (at() passes interpolated(e).ut1MinusTai_s): at(e) = interpolated(e) + this.
  // Zero when both models are off. Smooth in e (periods >= 11.9 h): what the tables of
  // force::EnvironmentProvider interpolate.
  SubdailyEopCorrection subdaily(const time::Epoch& e, double ut1MinusTai_s) const;
  bool hasSubdaily() const { return subdaily_ != nullptr; }

  // The first and last epochs at which at() answers (N/2 rows on each side).
  time::Epoch firstEpoch() const;
  time::Epoch lastEpoch() const;
  const std::string& source() const { return source_; }
  std::size_t size() const { return main_.t.size(); }  // rows used (from 1972 on)

 private:
  // One interpolated quantity group: abscissae (TAI seconds since J2000) and ordinates.
  struct Track {
    std::vector<double> t;
    std::vector<std::array<double, 3>> v;
  };
  // Interpolates track at t; nullopt when fewer than N/2 nodes on a side.
  std::optional<std::array<double, 3>> interpolate(const Track& track, double t) const;
  [[noreturn]] void outOfSpan(const time::Epoch& e) const;

  std::string source_;
  time::TimeScales scales_;
  EopSeriesOptions options_;
  Track main_;                 // x_p, y_p, UT1-TAI of all rows
  Track lod_;                  // LOD, -, -
  Track nutation_;             // dX, dY, -
  std::shared_ptr<const SubdailyEopModel> subdaily_;  // null when both models are off
};

// The series of the config: data.eop (any format io::readEop knows) and the options above, paths
// relative to dataDir unless absolute.
EopSeries loadEopSeries(const Config& root, const std::filesystem::path& dataDir,
                        std::shared_ptr<const time::LeapSeconds> leapSeconds);

}  // namespace michi::frames
