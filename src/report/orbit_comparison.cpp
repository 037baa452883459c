#include "report/orbit_comparison.hpp"

#include <fmt/format.h>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <optional>
#include <set>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/paths.hpp"
#include "frames/earth_rotation.hpp"
#include "frames/orbit_frame.hpp"
#include "obs/precise_ephemeris.hpp"

namespace michi::report {

namespace {

constexpr double kSameEpoch_s = 1e-3;  // epochs of A and B closer than this are the same
// Rotation and scale columns of the Helmert design are divided by this (m) so that the normal
// matrix has entries of order 1 (positions are ~2.7e7 m, translations ~1).
constexpr double kHelmertScale_m = 1e7;
constexpr int kMaxFlagIterations = 6;

struct Sample {
  time::Epoch t;
  Eigen::Vector3d r;
};
using Samples = std::map<std::string, std::vector<Sample>>;

// One satellite epoch: A's position, the RAC rotation of A, and r_A - r_B as read.
struct Point {
  time::Epoch t;
  Eigen::Vector3d rA;
  Eigen::Matrix3d toRac;
  Eigen::Vector3d d;
};
using Points = std::map<std::string, std::vector<Point>>;

bool wanted(const std::string& sat, const std::string& systems) {
  return !sat.empty() && systems.find(sat[0]) != std::string::npos;
}

// The samples of a product per satellite, files merged as PreciseEphemeris merges them (sorted
// by first epoch; an epoch not after the last one read, e.g. the midnight of the next day's
// file, is skipped); absent and manoeuvre samples are dropped.
Samples productSamples(const std::vector<io::Sp3Data>& files, const std::string& systems,
                       std::size_t& manoeuvres) {
  std::vector<const io::Sp3Data*> sorted;
  for (const auto& f : files)
    if (!f.epochs.empty()) sorted.push_back(&f);
  std::sort(sorted.begin(), sorted.end(), [](const io::Sp3Data* x, const io::Sp3Data* y) {
    return x->epochs.front().time < y->epochs.front().time;
  });
  Samples out;
  std::optional<time::Epoch> last;
  for (const io::Sp3Data* f : sorted)
    for (const auto& e : f->epochs) {
      if (last && e.time - *last < kSameEpoch_s) continue;
      last = e.time;
      for (const auto& rec : e.records) {
        if (!rec.position_m || !wanted(rec.sat, systems)) continue;
        if (rec.maneuver) {
          ++manoeuvres;
          continue;
        }
        const auto& p = *rec.position_m;
        out[rec.sat].push_back({e.time, Eigen::Vector3d(p[0], p[1], p[2])});
      }
    }
  return out;
}

// The rotation ITRS -> RAC of orbit A at r with the Earth-fixed velocity v; nullopt when the
// plane is undefined (a GEO with the Earth-fixed velocity).
std::optional<Eigen::Matrix3d> racRotation(const Eigen::Vector3d& r, const Eigen::Vector3d& v,
                                           bool inertial) {
  // v_GCRS rotated to ITRS = v_ITRS + omega x r (the frame rotates with omega about z; polar
  // motion and LOD change this by < 1e-9 rad, model-reference 6).
  const Eigen::Vector3d omega(0.0, 0.0, frames::kEarthRotationRate_radps);
  const Eigen::Vector3d vf = inertial ? Eigen::Vector3d(v + omega.cross(r)) : v;
  try {
    return frames::OrbitFrame(r, vf).rotation();
  } catch (const Error&) {
    return std::nullopt;
  }
}

struct Gathered {
  Points points;
  std::map<std::string, std::size_t> refused;
  time::Epoch start, end;
};

// At the epochs where both products have a sample of the satellite.
Gathered atCommonEpochs(const Samples& a, const Samples& b, const obs::PreciseEphemeris& ephA,
                        const OrbitComparisonOptions& opt) {
  Gathered g;
  std::optional<time::Epoch> lo, hi;
  for (const auto& [sat, sa] : a) {
    const auto it = b.find(sat);
    if (it == b.end()) continue;
    const auto& sb = it->second;
    std::size_t j = 0;
    for (const Sample& s : sa) {
      while (j < sb.size() && sb[j].t - s.t < -kSameEpoch_s) ++j;
      if (j == sb.size()) break;
      if (std::abs(sb[j].t - s.t) > kSameEpoch_s) continue;
      Eigen::Vector3d r, v;
      std::optional<Eigen::Matrix3d> rot;
      if (ephA.position(sat, s.t, r, &v)) rot = racRotation(s.r, v, opt.inertialVelocity);
      if (!rot) {
        ++g.refused[sat];
        continue;
      }
      g.points[sat].push_back({s.t, s.r, *rot, s.r - sb[j].r});
      if (!lo || s.t < *lo) lo = s.t;
      if (!hi || *hi < s.t) hi = s.t;
    }
  }
  if (lo) g.start = *lo, g.end = *hi;
  return g;
}

// Every step_s over the common window, both products interpolated.
Gathered atStep(const Samples& a, const Samples& b, const obs::PreciseEphemeris& ephA,
                const obs::PreciseEphemeris& ephB, const OrbitComparisonOptions& opt) {
  Gathered g;
  std::optional<time::Epoch> lo, hi;
  for (const Samples* s : {&a, &b}) {
    std::optional<time::Epoch> first, last;
    for (const auto& kv : *s) {
      const auto& v = kv.second;
      if (!first || v.front().t < *first) first = v.front().t;
      if (!last || *last < v.back().t) last = v.back().t;
    }
    if (!first) return g;
    lo = lo ? std::max(*lo, *first) : *first;
    hi = hi ? std::min(*hi, *last) : *last;
  }
  g.start = *lo, g.end = *hi;
  for (const auto& kv : a) {
    const std::string& sat = kv.first;
    if (!b.contains(sat)) continue;
    for (time::Epoch t = *lo; t - *hi < kSameEpoch_s; t += opt.step_s) {
      Eigen::Vector3d ra, va, rb;
      std::optional<Eigen::Matrix3d> rot;
      if (ephA.position(sat, t, ra, &va) && ephB.position(sat, t, rb))
        rot = racRotation(ra, va, opt.inertialVelocity);
      if (!rot) {
        ++g.refused[sat];
        continue;
      }
      g.points[sat].push_back({t, ra, *rot, ra - rb});
    }
  }
  return g;
}

// Partials of T + D r + R x r with respect to (T1..3, R1..3, D), rotation and scale columns
// divided by kHelmertScale_m.
Eigen::Matrix<double, 3, 7> helmertDesign(const Eigen::Vector3d& r) {
  const Eigen::Vector3d q = r / kHelmertScale_m;
  Eigen::Matrix<double, 3, 7> m;
  m << 1, 0, 0, 0, q.z(), -q.y(), q.x(),
       0, 1, 0, -q.z(), 0, q.x(), q.y(),
       0, 0, 1, q.y(), -q.x(), 0, q.z();
  return m;
}

Eigen::Vector3d helmertModel(const HelmertTransformation& h, const Eigen::Vector3d& r) {
  return h.translation_m + h.scale * r + h.rotation_rad.cross(r);
}

// The satellites left out of the Helmert estimate for their system: those outside `systems`,
// unless no satellite compared is inside (then none).
std::set<std::string> outsideHelmertSystems(const Points& points, const std::string& systems) {
  std::set<std::string> out;
  for (const auto& kv : points)
    if (systems.find(kv.first.at(0)) == std::string::npos) out.insert(kv.first);
  if (out.size() == points.size()) out.clear();
  return out;
}

// Least squares over the points of the satellites kept, equal weights.
HelmertTransformation estimateHelmert(const Points& points, const std::set<std::string>& excluded) {
  Eigen::Matrix<double, 7, 7> n = Eigen::Matrix<double, 7, 7>::Zero();
  Eigen::Matrix<double, 7, 1> b = Eigen::Matrix<double, 7, 1>::Zero();
  HelmertTransformation h;
  double ss = 0.0;
  for (const auto& [sat, v] : points) {
    if (excluded.contains(sat)) continue;
    for (const Point& p : v) {
      const auto a = helmertDesign(p.rA);
      n += a.transpose() * a;
      b += a.transpose() * p.d;
      ss += p.d.squaredNorm();
      ++h.points;
    }
  }
  if (h.points < 3) throw Error("orbit comparison: too few positions for a Helmert transformation");
  const Eigen::LDLT<Eigen::Matrix<double, 7, 7>> ldlt(n);
  const Eigen::Matrix<double, 7, 1> x = ldlt.solve(b);
  h.estimated = true;
  h.translation_m = x.head<3>();
  h.rotation_rad = x.segment<3>(3) / kHelmertScale_m;
  h.scale = x(6) / kHelmertScale_m;
  double vv = 0.0;
  for (const auto& [sat, v] : points)
    if (!excluded.contains(sat))
      for (const Point& p : v) vv += (p.d - helmertModel(h, p.rA)).squaredNorm();
  const double np = static_cast<double>(h.points);
  h.rmsBefore_m = std::sqrt(ss / np);
  h.rmsAfter_m = std::sqrt(vv / np);
  // Formal sigmas: sigma0^2 = v'v / (3n - 7), covariance sigma0^2 N^-1.
  const double s0sq = vv / std::max(1.0, 3.0 * np - 7.0);
  const Eigen::Matrix<double, 7, 7> cov = s0sq * ldlt.solve(Eigen::Matrix<double, 7, 7>::Identity());
  for (int i = 0; i < 3; ++i) {
    h.translationSigma_m(i) = std::sqrt(cov(i, i));
    h.rotationSigma_rad(i) = std::sqrt(cov(3 + i, 3 + i)) / kHelmertScale_m;
  }
  h.scaleSigma = std::sqrt(cov(6, 6)) / kHelmertScale_m;
  return h;
}

// Sums of one set of RAC differences, turned into mean and RMS.
struct RacSums {
  std::size_t n = 0;
  Eigen::Vector3d s = Eigen::Vector3d::Zero(), ss = Eigen::Vector3d::Zero();
  void add(const Eigen::Vector3d& rac) {
    ++n;
    s += rac;
    ss += rac.cwiseAbs2();
  }
  void add(const RacSums& o) {
    n += o.n;
    s += o.s;
    ss += o.ss;
  }
  RacStats stats() const {
    RacStats r;
    r.n = n;
    if (n == 0) return r;
    const double k = static_cast<double>(n);
    r.mean_m = s / k;
    r.rms_m = (ss / k).cwiseSqrt();
    r.rms3d_m = std::sqrt(ss.sum() / k);
    return r;
  }
};

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

// The flag of every satellite from its statistics: few epochs, else the median rule per system
// (medians per system: QZSS IGSO/GEO orbits are an order of magnitude worse than GPS ones and
// would all be flagged against a GPS median).
std::map<std::string, std::string> flags(const std::map<std::string, RacSums>& sums,
                                         const OrbitComparisonOptions& opt) {
  std::map<std::string, std::string> out;
  std::map<char, std::vector<double>> bySystem;
  for (const auto& [sat, s] : sums) {
    if (s.n < opt.minEpochs)
      out[sat] = fmt::format("few epochs ({} < {})", s.n, opt.minEpochs);
    else
      bySystem[sat[0]].push_back(s.stats().rms3d_m);
  }
  if (opt.outlierFactor <= 0.0) return out;
  for (const auto& [sat, s] : sums) {
    if (out.contains(sat)) continue;
    const double med = median(bySystem[sat[0]]);
    const double rms = s.stats().rms3d_m;
    if (med > 0.0 && rms > opt.outlierFactor * med)
      out[sat] = fmt::format("outlier: 3D RMS {:.1f} x the {} median", rms / med, systemName(sat[0]));
  }
  return out;
}

std::map<std::string, RacSums> racSums(const Points& points, const HelmertTransformation& h) {
  std::map<std::string, RacSums> out;
  for (const auto& [sat, v] : points) {
    RacSums& s = out[sat];
    for (const Point& p : v) s.add(p.toRac * (p.d - helmertModel(h, p.rA)));
  }
  return out;
}

void summarise(const std::map<std::string, RacSums>& sums, OrbitComparison& c) {
  std::map<std::string, RacSums> block, system;
  std::map<std::string, std::vector<double>> blockRms, systemRms;
  RacSums all;
  std::vector<double> allRms;
  for (const auto& s : c.satellites) {
    if (s.excluded) continue;
    const RacSums& x = sums.at(s.sat);
    const std::string sys = systemName(s.sat[0]);
    block[s.block].add(x);
    system[sys].add(x);
    all.add(x);
    blockRms[s.block].push_back(s.stats.rms3d_m);
    systemRms[sys].push_back(s.stats.rms3d_m);
    allRms.push_back(s.stats.rms3d_m);
  }
  auto group = [](const RacSums& x, const std::vector<double>& rms) {
    return GroupComparison{rms.size(), x.stats(), median(rms)};
  };
  for (const auto& [k, x] : block) c.perBlock[k] = group(x, blockRms[k]);
  for (const auto& [k, x] : system) c.perSystem[k] = group(x, systemRms[k]);
  c.overall = group(all, allRms);
}

}  // namespace

OrbitComparisonOptions OrbitComparisonOptions::fromConfig(const Config& root) {
  const Config c = root.section("orbit_comparison");
  OrbitComparisonOptions o;
  o.step_s = c.getDouble("step_s");
  if (o.step_s < 0.0) throw Error(c.origin("step_s") + ": step_s must be >= 0 (0: common epochs)");
  o.interpolationOrder = static_cast<int>(c.getInt("interpolation_order"));
  if (o.interpolationOrder < 2 || o.interpolationOrder > 16)
    throw Error(c.origin("interpolation_order") + ": interpolation_order must be 2..16");
  o.helmert = c.getBool("helmert");
  o.helmertSystems = c.getString("helmert_systems");
  o.outlierFactor = c.getDouble("outlier_factor");
  const long minEpochs = c.getInt("min_epochs");
  if (minEpochs < 1) throw Error(c.origin("min_epochs") + ": min_epochs must be >= 1");
  o.minEpochs = static_cast<std::size_t>(minEpochs);
  o.systems = c.getString("systems");
  o.inertialVelocity = c.getChoice("rac_velocity", {"inertial", "earth_fixed"}) == "inertial";
  const std::string cat = root.section("data").getString("satellite_catalogue");
  o.catalogueFile = std::filesystem::path(cat).is_absolute() ? std::filesystem::path(cat)
                                                             : sourceDir() / cat;
  return o;
}

std::string systemName(char letter) {
  switch (letter) {
    case 'G': return "GPS";
    case 'J': return "QZSS";
    case 'E': return "Galileo";
    case 'R': return "GLONASS";
    case 'C': return "BeiDou";
    case 'I': return "NavIC";
    case 'S': return "SBAS";
    default: return std::string(1, letter);
  }
}

std::vector<io::Sp3Data> readOrbitProduct(const std::vector<std::filesystem::path>& files,
                                          const time::TimeScales& scales) {
  std::vector<io::Sp3Data> out;
  for (const auto& f : files) out.push_back(io::readSp3(f, scales));
  return out;
}

OrbitComparison compareOrbits(const std::vector<io::Sp3Data>& a, const std::vector<io::Sp3Data>& b,
                              const attitude::SatelliteCatalogue& catalogue,
                              const OrbitComparisonOptions& opt) {
  if (opt.step_s < 0.0) throw Error("orbit comparison: negative step");
  OrbitComparison c;
  c.step_s = opt.step_s;
  const Samples sa = productSamples(a, opt.systems, c.manoeuvreSamplesA);
  const Samples sb = productSamples(b, opt.systems, c.manoeuvreSamplesB);
  for (const auto& kv : sa)
    if (!sb.contains(kv.first)) c.onlyInA.push_back(kv.first);
  for (const auto& kv : sb)
    if (!sa.contains(kv.first)) c.onlyInB.push_back(kv.first);

  obs::PreciseEphemerisOptions eo;
  eo.orbitOrder = opt.interpolationOrder;
  const obs::PreciseEphemeris ephA(a, {}, eo);
  Gathered g;
  if (opt.step_s > 0.0) {
    const obs::PreciseEphemeris ephB(b, {}, eo);
    g = atStep(sa, sb, ephA, ephB, opt);
  } else {
    g = atCommonEpochs(sa, sb, ephA, opt);
  }
  if (g.points.empty())
    throw Error("orbit comparison: the products have no satellite epoch in common"
                " (systems " + opt.systems + ")");
  c.start = g.start;
  c.end = g.end;

  // Helmert estimate, statistics and flags until the flags settle (an outlier distorts the
  // Helmert estimate, which changes the others' statistics).
  std::map<std::string, std::string> flagged;
  std::map<std::string, RacSums> sums;
  for (int it = 0; it < kMaxFlagIterations; ++it) {
    std::set<std::string> excluded = outsideHelmertSystems(g.points, opt.helmertSystems);
    for (const auto& kv : flagged) excluded.insert(kv.first);
    c.helmert = opt.helmert ? estimateHelmert(g.points, excluded) : HelmertTransformation{};
    sums = racSums(g.points, c.helmert);
    auto next = flags(sums, opt);
    if (next == flagged) break;
    flagged = std::move(next);
    if (it + 1 == kMaxFlagIterations) c.warnings.push_back("outlier flags did not settle");
  }

  const time::Epoch mid = c.start + 0.5 * (c.end - c.start);
  std::set<time::Epoch> epochs;
  for (const auto& [sat, v] : g.points) {
    SatelliteComparison s;
    s.sat = sat;
    s.block = "unknown";
    try {
      const auto info = catalogue.lookup(sat, mid);
      s.svn = info.svn;
      s.block = info.block;
    } catch (const Error&) {
      c.warnings.push_back(sat + ": not in the satellite catalogue at the window's middle");
    }
    s.stats = sums.at(sat).stats();
    if (auto f = flagged.find(sat); f != flagged.end()) s.excluded = true, s.flag = f->second;
    if (auto r = g.refused.find(sat); r != g.refused.end()) s.refused = r->second;
    for (const Point& p : v) {
      const Eigen::Vector3d d = p.d - helmertModel(c.helmert, p.rA);
      c.differences.push_back({sat, p.t, d, p.toRac * d});
      epochs.insert(p.t);
    }
    c.satellites.push_back(std::move(s));
  }
  c.epochs = epochs.size();
  for (const auto& [sat, n] : g.refused)
    if (!g.points.contains(sat))
      c.warnings.push_back(fmt::format("{}: none of its {} common epochs usable", sat, n));
  summarise(sums, c);
  return c;
}

void writeOrbitDifferences(const std::filesystem::path& path, const OrbitComparison& comparison,
                           const time::TimeScales& scales) {
  std::string text = "# michi compare differences A - B: epoch(GPST) sat dR_m dA_m dC_m dX_m dY_m dZ_m\n";
  for (const auto& d : comparison.differences)
    text += fmt::format("{} {} {:10.5f} {:10.5f} {:10.5f} {:10.5f} {:10.5f} {:10.5f}\n",
                        scales.iso(d.t, time::TimeScale::GPST, 3), d.sat, d.rac_m(0), d.rac_m(1),
                        d.rac_m(2), d.xyz_m(0), d.xyz_m(1), d.xyz_m(2));
  writeFileAtomically(path, text);
}

}  // namespace michi::report
