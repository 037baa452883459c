#pragma once
// A priori positions of the stations that the SINEX lacks (pod.stations_not_in_sinex):
//  - "spp" (default): the static single point position of the station's own code over the arc
//    (paper Table 5: the non-fiducial stations are constrained loosely to their SPP position),
//    computed with the navigation files given to the POD (--navigation), else with the POD's
//    a priori orbits and clocks (the fitted a priori source: navigation files, or SP3 whose
//    clocks a line carries past their last sample); where that fails (no epoch solved), the
//    RINEX header, warned;
//  - "header": the RINEX APPROX POSITION XYZ;
//  - "leave_out": the station is reported and left out (a network that takes only stations
//    with validated coordinates and metadata).
// Either way the station is not fiducial: its coordinates are loose (pod.loose_sigma_m).
#include <Eigen/Core>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "io/rinex_obs.hpp"
#include "pod/ppp_model.hpp"
#include "pod/ppp_station.hpp"
#include "pod/spp.hpp"
#include "time/time_scales.hpp"

namespace michi::pod::detail {

class StationApriori {
 public:
  // navigation: RINEX navigation files (none: the a priori orbits). from, to: the arc.
  StationApriori(std::string mode, SppOptions spp, const std::vector<std::filesystem::path>& navigation,
                 const SatelliteSource& apriori, const time::TimeScales& scales, time::Epoch from,
                 time::Epoch to);

  // For readStation (StationTables::notInSinex): the position of a station the SINEX lacks, or
  // nullopt for its header (warned through rep); throws Error to leave the station out.
  std::optional<Eigen::Vector3d> operator()(const std::filesystem::path& file, const io::RinexObsData& data,
                                            const Reporter& rep) const;

  // "navigation files" or "a priori orbits and clocks".
  const std::string& source() const { return source_; }

 private:
  std::string mode_;
  SppOptions spp_;
  SppInputs inputs_;
  std::string source_;
  const time::TimeScales& scales_;
};

}  // namespace michi::pod::detail
