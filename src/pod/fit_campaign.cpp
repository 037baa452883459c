#include "pod/fit_campaign.hpp"

#include <fmt/format.h>

#include <Eigen/Cholesky>

#include <algorithm>
#include <map>
#include <set>

#include "core/error.hpp"

namespace michi::pod {

namespace {

bool isGpsOrQzss(const std::string& sat) { return !sat.empty() && (sat[0] == 'G' || sat[0] == 'J'); }

std::vector<std::string> satellitesOf(const io::Sp3Data& file, const std::vector<std::string>& want) {
  std::vector<std::string> out;
  for (const auto& s : file.header.satellites) {
    if (!isGpsOrQzss(s.id)) continue;
    if (!want.empty() && std::find(want.begin(), want.end(), s.id) == want.end()) continue;
    out.push_back(s.id);
  }
  return out;
}

// One satellite of the arc; its problems end up in skipReason and flags.
OrbitFitResult fitOne(const std::string& sat, const PreciseOrbits& orbits, const ArcFit& arc,
                      const DynamicsFactory& dynamics, const force::EnvironmentProvider& environment,
                      const FitRequest& request) {
  OrbitFitResult r;
  r.sat = sat;
  const auto it = orbits.samples.find(sat);
  try {
    SatelliteDynamics dyn = dynamics.make(sat, arc.start, arc.end, request.srp);
    r = fitOrbit(sat, it == orbits.samples.end() ? std::vector<OrbitSample>{} : it->second, dyn,
                 environment, arc.start, arc.end, request.fit);
  } catch (const Error& e) {
    r.skipReason = e.what();
  }
  if (auto m = orbits.manoeuvres.find(sat); m != orbits.manoeuvres.end())
    r.flags.push_back(fmt::format("manoeuvre: {} epochs flagged in the SP3 dropped", m->second));
  if (auto m = orbits.missing.find(sat); m != orbits.missing.end() && m->second > 0)
    r.flags.push_back(fmt::format("missing data: {} epochs without a position", m->second));
  return r;
}

constexpr int kMaxEopPasses = 8;

// The SP3 positions in the frame of an EOP correction (pod/network_eop.hpp): a position of the
// SP3 (the corrected ITRS) is r + shift(r) in the a priori ITRS, so its GCRS sample moves by
// M(t) dEOP with M = itrsToGcrs shiftPartials (pole x, y, their rates and LOD; UT1 itself is a
// rotation about an axis fixed in the GCRS, which the orbits take up, and stays a priori).
class EopFrame {
  using Matrix5 = Eigen::Matrix<double, 5, 5>;
  using Vector5 = Eigen::Matrix<double, 5, 1>;

 public:
  EopFrame(const PreciseOrbits& base, const force::EnvironmentProvider& env) {
    for (const auto& [sat, v] : base.samples)
      for (const auto& s : v)
        if (!toGcrs_.count(s.epoch.taiSeconds())) toGcrs_[s.epoch.taiSeconds()] = env.at(s.epoch).itrsToGcrs;
  }
  PreciseOrbits corrected(const PreciseOrbits& base, const EopCorrection& eop) const {
    PreciseOrbits out = base;
    for (auto& [sat, v] : out.samples)
      for (auto& s : v) {
        const Eigen::Matrix3d& t = toGcrs_.at(s.epoch.taiSeconds());
        s.position += t * eop.terrestrialShift(t.transpose() * s.position, s.epoch);
      }
    return out;
  }
  // One Gauss-Newton step of the pole for the whole arc, the orbits' own parameters reduced
  // (Schur complement with each satellite's normal matrix from its fit: N = sum M'WM -
  // (A'WM)' N_s^-1 (A'WM), b = -sum (M'Wv - (A'WM)' N_s^-1 A'Wv), A the satellite's partials
  // of its estimated parameters at the samples); applies it.
  struct Step {
    double largest = 0.0;  // mas, mas/day
    int satellites = 0;    // that took part
  };
  Step update(const PreciseOrbits& fitted, const std::vector<OrbitFitResult>& results, double sigma_m,
              EopCorrection& eop) const {
    const double w = 1.0 / (sigma_m * sigma_m);
    Matrix5 n = Matrix5::Zero();
    Vector5 b = Vector5::Zero();
    // A satellite whose fit failed the model (a manoeuvre, metres off) would carry its misfit
    // into the frame: only fits within 5 x the median RMS (at least 5 cm) take part.
    std::vector<double> rms;
    for (const auto& r : results)
      if (r.fitted) rms.push_back(r.rms3d_m);
    Step step;
    if (rms.empty()) return step;
    std::nth_element(rms.begin(), rms.begin() + static_cast<std::ptrdiff_t>(rms.size() / 2), rms.end());
    const double limit = std::max(0.05, 5.0 * rms[rms.size() / 2]);
    for (const auto& r : results) {
      if (!r.fitted || r.rms3d_m > limit || r.normalInverse.rows() != static_cast<Eigen::Index>(r.designColumns.size())) continue;
      ++step.satellites;
      std::set<double> rejected;
      for (const auto& x : r.residuals)
        if (x.rejected) rejected.insert(x.epoch.taiSeconds());
      const auto np = static_cast<Eigen::Index>(r.designColumns.size());
      Eigen::MatrixXd atm = Eigen::MatrixXd::Zero(np, 5);
      Eigen::VectorXd atv = Eigen::VectorXd::Zero(np);
      for (const auto& s : fitted.samples.at(r.sat)) {
        if (rejected.count(s.epoch.taiSeconds()) || s.epoch < r.trajectory.start() || r.trajectory.end() < s.epoch) continue;
        const Eigen::Matrix3d& t = toGcrs_.at(s.epoch.taiSeconds());
        const Eigen::Matrix<double, 3, 5> m = t * eop.shiftPartials(t.transpose() * s.position, s.epoch);
        const orbit::State st = r.trajectory.at(s.epoch, true);
        const Eigen::MatrixXd a = positionPartials(st, r.designColumns);
        const Eigen::Vector3d v = s.position - st.position;
        n += w * m.transpose() * m;
        b -= w * m.transpose() * v;
        atm += w * a.transpose() * m;
        atv += w * a.transpose() * v;
      }
      n -= atm.transpose() * r.normalInverse * atm;
      b += atm.transpose() * r.normalInverse * atv;
    }
    if (n.trace() <= 0.0) return step;
    const Vector5 d = n.ldlt().solve(b);
    eop.xp_mas += d(0);
    eop.yp_mas += d(1);
    eop.xpRate_masPerDay += d(2);
    eop.ypRate_masPerDay += d(3);
    eop.lod_msPerDay += d(4);
    step.largest = d.head<4>().cwiseAbs().maxCoeff();
    return step;
  }

 private:
  std::map<double, Eigen::Matrix3d> toGcrs_;
};

}  // namespace

std::vector<ArcFit> fitDays(const FitRequest& request, const DynamicsFactory& dynamics,
                            const force::EnvironmentProvider& environment,
                            const FitProgress& progress) {
  std::vector<const io::Sp3Data*> files;
  for (const auto& f : request.files) files.push_back(&f);
  std::sort(files.begin(), files.end(), [](const auto* a, const auto* b) {
    return a->header.firstEpoch < b->header.firstEpoch;
  });
  const double extra_s = (request.arc_h - 24.0) / 2.0 * 3600.0;
  const auto& scales = environment.timeScales();
  std::vector<ArcFit> arcs;
  std::size_t total = 0, done = 0;
  auto labelOf = [&scales](const io::Sp3Data& f) {
    const auto yd = scales.yearDoy(f.header.firstEpoch, time::TimeScale::GPST);
    return fmt::format("{}-{:03d}", yd.year, yd.doy);
  };
  auto wanted = [&](const io::Sp3Data& f) {
    return request.onlyDay.empty() || labelOf(f) == request.onlyDay;
  };
  for (const auto* f : files)
    if (wanted(*f)) total += satellitesOf(*f, request.sats).size();
  if (!request.onlyDay.empty() &&
      std::none_of(files.begin(), files.end(), [&](const auto* f) { return wanted(*f); }))
    throw Error(fmt::format("day {}: no SP3 file of that day among the inputs", request.onlyDay));
  for (std::size_t d = 0; d < files.size(); ++d) {
    if (!wanted(*files[d])) continue;
    ArcFit arc;
    arc.day = static_cast<int>(d);
    const io::Sp3Data& centre = *files[d];
    arc.centre = files[d];
    arc.dayLabel = labelOf(centre);
    arc.start = centre.epochs.front().time - extra_s;
    arc.end = centre.epochs.back().time + extra_s;
    const PreciseOrbits orbits = preciseOrbitsInGcrs(files, environment, arc.start, arc.end);
    const std::vector<std::string> sats = satellitesOf(centre, request.sats);
    const std::size_t done0 = done;
    auto fitAll = [&](const PreciseOrbits& o, const std::string& pass) {
      done = done0;
      std::vector<OrbitFitResult> out;
      for (const std::string& sat : sats) {
        out.push_back(fitOne(sat, o, arc, dynamics, environment, request));
        if (progress) progress(++done, total, arc.dayLabel + " " + sat + pass);
      }
      return out;
    };
    if (!request.estimateEop) {
      arc.satellites = fitAll(orbits, "");
    } else {
      // Block iterations: the orbits with the pole fixed, then the pole from their residuals,
      // until the pole correction changes by less than 1 uas (and 1 uas/day).
      arc.eop.reference = arc.start + (arc.end - arc.start) / 2.0;
      arc.eop.estimated = true;
      const EopFrame frame(orbits, environment);
      for (int pass = 1; pass <= kMaxEopPasses; ++pass) {
        const PreciseOrbits corrected = frame.corrected(orbits, arc.eop);
        arc.satellites = fitAll(corrected, fmt::format(" (EOP pass {})", pass));
        arc.eopPasses = pass;
        const EopFrame::Step step = frame.update(corrected, arc.satellites, request.fit.sigma_m, arc.eop);
        arc.eopSatellites = step.satellites;
        if (step.largest < 1e-3) break;
      }
    }
    arcs.push_back(std::move(arc));
  }
  return arcs;
}

io::Sp3Data fittedSp3(const ArcFit& arc, const io::Sp3Data& centre,
                      const force::EnvironmentProvider& environment) {
  io::Sp3Data out;
  out.header = centre.header;
  out.header.version = 'd';
  out.header.hasVelocities = true;
  out.header.orbitType = "FIT";
  out.header.agency = "MICH";  // 4 characters: SP3-d line 1 columns 57-60
  out.header.dataUsed = "ORBIT";
  out.header.satellites.clear();
  out.header.comments = {"michi fit: dynamic orbit fitted to " + centre.header.agency + " SP3"};
  for (const auto& r : arc.satellites)
    if (r.fitted) out.header.satellites.push_back({r.sat, 0});
  for (const auto& e : centre.epochs) {
    io::Sp3Epoch ep;
    ep.time = e.time;
    // ITRS velocity: v_ITRS = M v_GCRS - omega x r_ITRS (frames/earth_rotation), once per epoch.
    const frames::EarthRotation rot(e.time, environment.at(e.time).eop);
    for (const auto& r : arc.satellites) {
      if (!r.fitted) continue;
      const orbit::State st = r.trajectory.at(e.time, false);
      frames::PositionVelocity pv = rot.toItrs(st.position, st.velocity);
      if (arc.eop.estimated) pv.position = arc.eop.correctItrs(pv.position, e.time);
      io::Sp3Record rec;
      rec.sat = r.sat;
      rec.position_m = std::array<double, 3>{pv.position.x(), pv.position.y(), pv.position.z()};
      rec.velocity_mps = std::array<double, 3>{pv.velocity.x(), pv.velocity.y(), pv.velocity.z()};
      ep.records.push_back(rec);
    }
    out.epochs.push_back(std::move(ep));
  }
  out.header.numberOfEpochs = static_cast<int>(out.epochs.size());
  return out;
}

}  // namespace michi::pod
