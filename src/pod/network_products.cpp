#include "pod/network_products.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "frames/earth_rotation.hpp"
#include "frames/geodetic.hpp"
#include "obs/gnss_signals.hpp"

namespace michi::pod::detail {

namespace {
constexpr double kC = obs::kSpeedOfLight;
}  // namespace

// The IGS long product name: CCCVPPPTTT_YYYYDDDHHMM_01D_SMP_CNT.FMT (IGS guidelines).
std::string productName(const PodOptions& o, int year, int doy, const std::string& smp,
                        const std::string& content, const std::string& fmt) {
  return fmt::format("{}0{}{}_{:04d}{:03d}0000_01D_{}_{}.{}", o.centre, o.project, o.solution,
                     year, doy, smp, content, fmt);
}

// The orbit product: ITRF positions and velocities of the used satellites at the network epochs
// of the day, with the estimated clocks (SP3-d; 999999.999999 where not estimated).
io::Sp3Data orbitProduct(const PodOptions& opt, const NetworkOrbits& orbits,
                         const force::EnvironmentProvider& env, const PodResult& res,
                         const time::Epoch& from, const time::Epoch& to) {
  io::Sp3Data out;
  auto& h = out.header;
  h.version = 'd';
  h.hasVelocities = true;
  h.firstEpoch = std::max(from, orbits.arcStart());
  h.interval_s = orbits.grid().interval_s;
  h.dataUsed = "u+U";
  h.coordinateSystem = "IGS20";
  h.orbitType = "FIT";
  h.agency = opt.centre;
  h.comments = {fmt::format("michi pod: network POD of {} stations, undifferenced IF code+phase",
                            res.stations.size())};
  std::vector<const NetworkSatellite*> used;
  for (const auto& s : res.satellites)
    if (s.used) used.push_back(&orbits.satellites().at(s.prn));
  for (const auto* s : used) h.satellites.push_back({s->prn, 0});
  h.fileType = 'M';  // a char: GCC 12 warns (-Wrestrict, a false positive) on the literal here
  for (std::size_t k = 0; k < orbits.grid().count; ++k) {
    const time::Epoch t = orbits.grid().at(k);
    if (t < from || !(t < to)) continue;
    io::Sp3Epoch ep;
    ep.time = t;
    const frames::EarthRotation rot(t, env.at(t).eop);
    for (const auto* s : used) {
      const orbit::State st = s->trajectory.at(t, false);
      frames::PositionVelocity pv = rot.toItrs(st.position, st.velocity);
      if (res.eop.estimated) {  // the ITRS of the estimated EOP (pod/network_eop.hpp)
        pv.velocity = res.eop.correctItrs(pv.position + pv.velocity, t) - res.eop.correctItrs(pv.position, t);
        pv.position = res.eop.correctItrs(pv.position, t);
      }
      io::Sp3Record rec;
      rec.sat = s->prn;
      rec.position_m = std::array<double, 3>{pv.position.x(), pv.position.y(), pv.position.z()};
      rec.velocity_mps = std::array<double, 3>{pv.velocity.x(), pv.velocity.y(), pv.velocity.z()};
      if (s->clockEstimated[k]) rec.clock_s = s->clock_m[k] / kC;
      ep.records.push_back(rec);
    }
    out.epochs.push_back(std::move(ep));
  }
  h.numberOfEpochs = static_cast<int>(out.epochs.size());
  return out;
}

// The clock product (RINEX clock 3.04): AS records of the satellites and AR records of the
// stations at the network epochs where they were estimated.
io::RinexClockData clockProduct(const PodOptions& opt, const NetworkOrbits& orbits,
                                const std::vector<NetworkStation>& stations,
                                const time::Epoch& from, const time::Epoch& to) {
  auto inDay = [&](const time::Epoch& t) { return !(t < from) && t < to; };
  io::RinexClockData c;
  auto& h = c.header;
  h.version = 3.04;
  h.system = 'M';
  h.program = "michi pod";
  h.runBy = opt.centre;
  h.analysisCentre = opt.centre;
  h.analysisCentreName = "michi network POD";
  h.dataTypes = {"AR", "AS"};
  h.trf = "IGS20";
  h.comments = {"satellite clocks: zero mean of the a priori per connected network part"};
  for (const auto& [prn, s] : orbits.satellites()) {
    if (!s.skip.empty()) continue;
    for (std::size_t k = 0; k < orbits.grid().count; ++k)
      if (s.clockEstimated[k] && inDay(orbits.grid().at(k))) c.satellites[prn].push_back({orbits.grid().at(k), s.clock_m[k] / kC, std::nullopt, std::nullopt, 0});
  }
  for (const auto& s : stations) {
    const auto& p = *s.prepared;
    io::RinexClockStation rs;
    rs.name = s.name();
    rs.position_m = std::array<double, 3>{p.state.position.x(), p.state.position.y(), p.state.position.z()};
    h.stations.push_back(rs);
    auto& v = c.stations[s.name()];
    for (std::size_t e = 0; e < p.epochs.size(); ++e)
      if (p.state.clockSet[e] && inDay(p.epochs[e].t)) v.push_back({p.epochs[e].t, p.state.clock_m[e] / kC, std::nullopt, std::nullopt, 0});
  }
  return c;
}

// The station coordinates with their covariance (SINEX 2.02): estimate, a priori (SINEX or
// RINEX header, with the sigma of its constraint), the joint covariance of the last solution.
io::SinexSolutionOut sinexProduct(const PodOptions& opt, const std::vector<NetworkStation>& stations,
                                  const Eigen::MatrixXd& cov, const PodResult& res,
                                  const time::Epoch& created) {
  io::SinexSolutionOut s;
  s.agency = opt.centre;
  s.created = created;
  s.dataStart = res.start;
  s.dataEnd = res.end;
  s.referenceEpoch = res.start + 0.5 * (res.end - res.start);
  s.reference = {{"DESCRIPTION", "michi network POD"}, {"SOFTWARE", "michi pod"}};
  s.comments = {fmt::format("Datum: {} on the stations with SINEX a priori coordinates", opt.datum),
                "Undifferenced ionosphere-free code and phase, float ambiguities"};
  s.statistics = {{"NUMBER OF OBSERVATIONS", static_cast<double>(res.observations), true},
                  {"NUMBER OF UNKNOWNS", static_cast<double>(res.parameters + res.epochParameters), true},
                  {"VARIANCE FACTOR", res.sigma0 * res.sigma0, false}};
  std::vector<int> rows;
  for (const auto& ns : stations) {
    if (ns.covarianceRow < 0) continue;
    const auto& p = *ns.prepared;
    io::SinexStationOut o;
    o.code = ns.name();
    o.description = p.header.markerName.substr(0, 22);
    const frames::Geodetic g = frames::ecefToGeodetic(p.state.position);
    o.lon_deg = g.lon_rad * 180.0 / M_PI;
    if (o.lon_deg < 0) o.lon_deg += 360.0;
    o.lat_deg = g.lat_rad * 180.0 / M_PI;
    o.height_m = g.h_m;
    o.receiverType = p.header.receiverType.substr(0, 20);
    o.antennaType = p.header.antennaType.substr(0, 20);
    const Eigen::Vector3d& hen = p.header.antennaDeltaHEN_m;
    o.eccentricity_m = Eigen::Vector3d(hen(0), hen(2), hen(1));  // UNE
    o.position_m = p.state.position;
    o.apriori_m = p.apriori;
    const double sig = (opt.datum == "fiducial" && ns.fiducial) ? opt.datumSigma_m : opt.looseSigma_m;
    o.aprioriSigma_m = Eigen::Vector3d::Constant(sig);
    o.constraint = (opt.datum == "fiducial" && ns.fiducial) ? '1' : '2';
    s.stations.push_back(o);
    rows.push_back(ns.covarianceRow);
  }
  if (static_cast<Eigen::Index>(3 * rows.size()) == cov.rows()) {
    s.covariance.resize(cov.rows(), cov.cols());
    for (std::size_t i = 0; i < rows.size(); ++i)
      for (std::size_t j = 0; j < rows.size(); ++j)
        s.covariance.block<3, 3>(3 * static_cast<Eigen::Index>(i), 3 * static_cast<Eigen::Index>(j)) =
            cov.block<3, 3>(rows[i], rows[j]);
  }
  return s;
}

}  // namespace michi::pod::detail
