#pragma once
// What every command shares: the global options and the data they load, loaded once and only
// when a command asks for it (michi time does not read an ephemeris).
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "core/config.hpp"
#include "ephem/jpl_ephemeris.hpp"
#include "frames/earth_rotation.hpp"
#include "force/environment.hpp"
#include "frames/eop_series.hpp"
#include "time/time_scales.hpp"

namespace michi::app {

struct GlobalOptions {
  std::string dataDir;     // --data (else $MICHI_DATA, else ../shared/data)
  std::string configFile;  // --config (else the embedded default)
  bool verbose = false;
  bool quiet = false;
};

class Context {
 public:
  explicit Context(const GlobalOptions& options) : options_(options) {}

  const Config& config();
  const std::filesystem::path& dataDir();
  const std::string& configFile() const { return options_.configFile; }  // "" = the default
  // A data file named by a configuration key such as "data.eop" (relative to the data folder).
  std::filesystem::path dataFile(const std::string& sectionDotKey);
  const time::TimeScales& timeScales();
  std::shared_ptr<const time::LeapSeconds> leapSeconds();
  const ephem::JplEphemeris& ephemeris();  // data.ephemeris
  const frames::EopSeries& eop();           // data.eop + earth_orientation
  frames::CipSeries cipSeries();            // earth_orientation.cip_xy
  // Everything the force models need per epoch, over [start, end] (with a margin).
  std::unique_ptr<force::EnvironmentProvider> environment(const time::Epoch& start,
                                                          const time::Epoch& end);

 private:
  const GlobalOptions& options_;
  std::optional<Config> config_;
  std::optional<std::filesystem::path> dataDir_;
  std::shared_ptr<const time::LeapSeconds> leap_;
  std::shared_ptr<const time::TimeScales> scales_;
  std::shared_ptr<const ephem::JplEphemeris> ephemeris_;
  std::shared_ptr<const frames::EopSeries> eop_;
};

}  // namespace michi::app
