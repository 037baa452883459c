#include "pod/overlaps.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "frames/orbit_frame.hpp"

namespace michi::pod {

namespace {

const OrbitFitResult* find(const ArcFit& arc, const std::string& sat) {
  for (const auto& r : arc.satellites)
    if (r.sat == sat && r.fitted) return &r;
  return nullptr;
}

// A GCRS position of an arc in the frame of its estimated EOP, expressed with the a priori
// rotation tr = itrsToGcrs (r - tr shift(tr' r)): what its SP3 would give, rotated back with the
// a priori EOP.
Eigen::Vector3d inArcFrame(const ArcFit& arc, const Eigen::Vector3d& r, const time::Epoch& t,
                           const std::optional<Eigen::Matrix3d>& tr) {
  if (!tr || !arc.eop.estimated) return r;
  return r - *tr * arc.eop.terrestrialShift(tr->transpose() * r, t);
}

Overlap compare(const ArcFit& arcA, const OrbitFitResult& a, const ArcFit& arcB, const OrbitFitResult& b,
                const time::Epoch& from, const time::Epoch& to, double step_s,
                const force::EnvironmentProvider* env) {
  Overlap o;
  o.sat = a.sat;
  Eigen::Vector3d ss = Eigen::Vector3d::Zero();
  for (time::Epoch t = from; !(to < t); t += step_s) {
    const orbit::State sa = a.trajectory.at(t, false);
    const orbit::State sb = b.trajectory.at(t, false);
    // The frame of the later arc: differences are small, either frame gives the same figures.
    const frames::OrbitFrame frame(sb.position, sb.velocity);
    std::optional<Eigen::Matrix3d> tr;
    if (env && (arcA.eop.estimated || arcB.eop.estimated)) tr = env->at(t).itrsToGcrs;
    ss += frame.toRac(inArcFrame(arcA, sa.position, t, tr) - inArcFrame(arcB, sb.position, t, tr)).cwiseAbs2();
    ++o.samples;
  }
  if (o.samples == 0) return o;
  const double n = static_cast<double>(o.samples);
  o.rmsRadial_m = std::sqrt(ss(0) / n);
  o.rmsAlong_m = std::sqrt(ss(1) / n);
  o.rmsCross_m = std::sqrt(ss(2) / n);
  o.rms3d_m = std::sqrt(ss.sum() / n);
  return o;
}

}  // namespace

std::vector<Overlap> orbitOverlaps(const std::vector<ArcFit>& arcs, double step_s,
                                   const force::EnvironmentProvider* environment) {
  std::vector<Overlap> out;
  for (std::size_t d = 0; d + 1 < arcs.size(); ++d) {
    const ArcFit& first = arcs[d];
    const ArcFit& second = arcs[d + 1];
    const time::Epoch from = std::max(first.start, second.start);
    const time::Epoch to = std::min(first.end, second.end);
    if (!(from < to)) continue;  // not consecutive, or 24 h arcs that only touch
    for (const auto& a : first.satellites) {
      if (!a.fitted) continue;
      const OrbitFitResult* b = find(second, a.sat);
      if (!b) continue;
      const time::Epoch lo = std::max({from, a.trajectory.start(), b->trajectory.start()});
      const time::Epoch hi = std::min({to, a.trajectory.end(), b->trajectory.end()});
      Overlap o = compare(first, a, second, *b, lo, hi, step_s, environment);
      o.days = first.dayLabel + "/" + second.dayLabel;
      if (o.samples > 0) out.push_back(o);
    }
  }
  return out;
}

}  // namespace michi::pod
