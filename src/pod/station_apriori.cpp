#include "pod/station_apriori.hpp"

#include <fmt/format.h>

#include "core/error.hpp"
#include "frames/geodetic.hpp"

namespace michi::pod::detail {

namespace {
// An SPP static position further than this from a valid header is named in a warning: one of
// the two is wrong by more than the SPP's own error (~1-2 m).
constexpr double kHeaderDisagreement_m = 10.0;
}  // namespace

StationApriori::StationApriori(std::string mode, SppOptions spp,
                               const std::vector<std::filesystem::path>& navigation,
                               const SatelliteSource& apriori, const time::TimeScales& scales,
                               time::Epoch from, time::Epoch to)
    : mode_(std::move(mode)), spp_(std::move(spp)), scales_(scales) {
  spp_.from = from;
  spp_.to = to;
  if (!navigation.empty()) {
    inputs_.navigation = navigation;
    source_ = "navigation files";
  } else {
    inputs_.precise = &apriori;
    spp_.ionosphere = "if";  // the precise clocks refer to the IF code; no Klobuchar without nav
    source_ = "a priori orbits and clocks";
  }
}

std::optional<Eigen::Vector3d> StationApriori::operator()(const std::filesystem::path& file,
                                                          const io::RinexObsData& data,
                                                          const Reporter& rep) const {
  const std::string& station = rep.res.station;
  if (mode_ == "leave_out")
    throw Error(fmt::format("station {} not in the SINEX: left out (pod.stations_not_in_sinex: leave_out)", station));
  if (mode_ != "spp") {
    rep.warn(fmt::format("station {} not in the SINEX: a priori from the RINEX header", station));
    return std::nullopt;
  }
  SppInputs in = inputs_;
  in.observations = file;
  SppResult r;
  try {
    r = runSpp(data, in, spp_, scales_);
  } catch (const std::exception& e) {
    rep.warn(fmt::format("station {} not in the SINEX, its SPP failed ({}): a priori from the RINEX header",
                         station, e.what()));
    return std::nullopt;
  }
  if (r.staticEpochs == 0) {
    rep.warn(fmt::format("station {} not in the SINEX, its SPP solved no epoch with the {}: a priori from the RINEX header",
                         station, source_));
    return std::nullopt;
  }
  const Eigen::Vector3d& h = data.header.approxPosition_m;
  const double dh = h.norm() > 6.0e6 ? (r.position_m - h).norm() : -1.0;
  rep.warn(fmt::format("station {} not in the SINEX: a priori from its SPP with the {} ({} epochs, scatter "
                       "E/N/U {:.2f} / {:.2f} / {:.2f} m{})",
                       station, source_, r.staticEpochs, r.scatterEnu_m.x(), r.scatterEnu_m.y(), r.scatterEnu_m.z(),
                       dh < 0 ? ", no header position" : fmt::format(", {:.2f} m from the header", dh)));
  if (dh > kHeaderDisagreement_m)
    rep.warn(fmt::format("station {}: its SPP position is {:.1f} m from the RINEX header", station, dh));
  return r.position_m;
}

}  // namespace michi::pod::detail
