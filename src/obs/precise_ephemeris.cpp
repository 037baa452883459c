#include "obs/precise_ephemeris.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <set>

#include "core/error.hpp"

namespace michi::obs {

namespace {

// Two samples closer than this are the same epoch (SP3 and CLK epochs are whole seconds or
// finer fractions written to 1e-8 s).
constexpr double kSameEpoch_s = 1e-6;

}  // namespace

PreciseEphemeris::PreciseEphemeris(const std::vector<std::filesystem::path>& sp3Files,
                                   const std::vector<std::filesystem::path>& clockFiles,
                                   const time::TimeScales& scales,
                                   PreciseEphemerisOptions options)
    : options_(options) {
  std::vector<io::Sp3Data> sp3;
  // Lenient: a bad record loses that record (the SP3 reader's problem list), not the day.
  for (const auto& p : sp3Files) sp3.push_back(io::readSp3(p, scales, io::Sp3Mode::Lenient));
  std::vector<io::RinexClockData> clk;
  for (const auto& p : clockFiles) clk.push_back(io::readRinexClock(p, scales));
  build(std::move(sp3), std::move(clk));
}

PreciseEphemeris::PreciseEphemeris(std::vector<io::Sp3Data> sp3,
                                   std::vector<io::RinexClockData> clocks,
                                   PreciseEphemerisOptions options)
    : options_(options) {
  build(std::move(sp3), std::move(clocks));
}

void PreciseEphemeris::build(std::vector<io::Sp3Data> sp3, std::vector<io::RinexClockData> clocks) {
  if (options_.orbitOrder < 1) throw Error("precise ephemeris: orbit order must be >= 1");
  std::erase_if(sp3, [](const io::Sp3Data& d) { return d.epochs.empty(); });
  std::sort(sp3.begin(), sp3.end(), [](const io::Sp3Data& a, const io::Sp3Data& b) {
    return a.epochs.front().time < b.epochs.front().time;
  });
  std::set<std::string> listed;
  std::optional<time::Epoch> lastEpoch;
  for (const auto& d : sp3) {
    const double interval = d.header.interval_s;
    if (interval <= 0.0) throw Error("precise ephemeris: SP3 file without an epoch interval");
    if (orbitInterval_ == 0.0) {
      orbitInterval_ = interval;
    } else if (std::abs(interval - orbitInterval_) > 1e-6) {
      throw Error(fmt::format("precise ephemeris: SP3 files of different intervals ({} s and {} s) "
                              "cannot be merged", orbitInterval_, interval));
    }
    for (const auto& s : d.header.satellites) listed.insert(s.id);
    for (const auto& e : d.epochs) {
      // Consecutive daily files both hold the midnight epoch: keep the first file's.
      if (lastEpoch && e.time - *lastEpoch < kSameEpoch_s) {
        ++duplicates_;
        continue;
      }
      lastEpoch = e.time;
      for (const auto& rec : e.records) {
        if (rec.clock_s) sp3Clocks_[rec.sat].push_back({e.time, *rec.clock_s, rec.clockEvent});
        if (!rec.position_m) continue;
        if (rec.maneuver) {  // the orbit is not smooth across a manoeuvre: not interpolated
          ++droppedManoeuvre_;
          continue;
        }
        const auto& p = *rec.position_m;
        orbits_[rec.sat].push_back({e.time, Eigen::Vector3d(p[0], p[1], p[2])});
      }
    }
  }
  sp3ClockInterval_ = orbitInterval_;

  std::erase_if(clocks, [](const io::RinexClockData& d) { return !d.first; });
  std::sort(clocks.begin(), clocks.end(), [](const io::RinexClockData& a,
                                             const io::RinexClockData& b) {
    return *a.first < *b.first;
  });
  for (const auto& d : clocks) {
    if (d.interval_s > 0.0 && (clockInterval_ == 0.0 || d.interval_s < clockInterval_))
      clockInterval_ = d.interval_s;
    for (const auto& s : d.header.satellites) listed.insert(s);
    for (const auto& [sat, samples] : d.satellites) {
      auto& v = clkClocks_[sat];
      for (const auto& s : samples) {
        if (!v.empty() && s.time - v.back().t < kSameEpoch_s) continue;  // midnight twice
        v.push_back({s.time, s.bias_s, false});
      }
    }
  }
  for (auto& [sat, v] : clkClocks_) {
    std::stable_sort(v.begin(), v.end(), [](const ClockPoint& a, const ClockPoint& b) { return a.t < b.t; });
    std::map<long long, std::size_t> spacing;  // ms -> count
    for (std::size_t i = 1; i < v.size(); ++i) ++spacing[std::llround((v[i].t - v[i - 1].t) * 1e3)];
    std::size_t best = 0;
    double interval = clockInterval_;
    for (const auto& [ms, count] : spacing)
      if (count > best) best = count, interval = static_cast<double>(ms) * 1e-3;
    clkIntervals_[sat] = interval;
  }
  listed_.assign(listed.begin(), listed.end());
}

void PreciseEphemeris::positions(const time::Epoch& t, const std::vector<std::string>& sats,
                                 std::vector<std::optional<Eigen::Vector3d>>& r) const {
  r.assign(sats.size(), std::nullopt);
  Eigen::Vector3d x;
  for (std::size_t i = 0; i < sats.size(); ++i)
    if (position(sats[i], t, x)) r[i] = x;
}

bool PreciseEphemeris::position(const std::string& sat, const time::Epoch& t,
                                Eigen::Vector3d& itrs_m, Eigen::Vector3d* velocity) const {
  const auto it = orbits_.find(sat);
  if (it == orbits_.end()) return false;
  const auto& v = it->second;
  const std::size_t n = static_cast<std::size_t>(options_.orbitOrder) + 1;
  if (v.size() < n || orbitInterval_ <= 0.0) return false;
  const double h = orbitInterval_;
  const double gap = 1.5 * h;  // a spacing above this is a missing sample
  // One interval of extrapolation at the ends of the data, none into a gap.
  if (t - v.front().t < -h - kSameEpoch_s || t - v.back().t > h + kSameEpoch_s) return false;
  const auto up = std::upper_bound(v.begin(), v.end(), t,
                                   [](const time::Epoch& x, const OrbitSample& s) { return x < s.t; });
  std::size_t i = static_cast<std::size_t>(up - v.begin());  // first sample after t
  if (i > 0 && i < v.size() && v[i].t - v[i - 1].t > gap &&
      std::min(t - v[i - 1].t, v[i].t - t) > kSameEpoch_s)
    return false;  // t inside a gap
  // The run of regular samples holding t: [a, b], searched at most n samples away from k: a
  // run longer than that on a side changes neither the test below nor the clamped window (the
  // window lies within k - n .. k + n), and a full search costs O(run) per call.
  const std::size_t k = i == 0 ? 0 : i - 1;
  const std::size_t aMin = k > n ? k - n : 0, bMax = std::min(v.size() - 1, k + n);
  std::size_t a = k, b = k;
  while (a > aMin && v[a].t - v[a - 1].t <= gap) --a;
  while (b < bMax && v[b + 1].t - v[b].t <= gap) ++b;
  if (i > 0 && i < v.size() && v[i].t - v[i - 1].t > gap) {
    // t is (within kSameEpoch_s) on the sample after the gap: use that run.
    if (v[i].t - t <= kSameEpoch_s) {
      a = b = i;
      const std::size_t bMaxI = std::min(v.size() - 1, i + n);
      while (b < bMaxI && v[b + 1].t - v[b].t <= gap) ++b;
    }
  }
  if (b - a + 1 < n) return false;
  // Centred window of n samples, shifted to stay inside the run.
  std::size_t start = i >= (n + 1) / 2 ? i - (n + 1) / 2 : 0;
  start = std::clamp(start, a, b + 1 - n);
  // Lagrange basis on x = (t - t_start) / h: the nodes are the actual sample times. With the
  // node polynomial w_j(x) = prod_{m != j} (x - x_m) (prefix and suffix products, and their
  // derivatives by the product rule): L_j = w_j(x) / w_j(x_j), dL_j/dx = w_j'(x) / w_j(x_j),
  // O(n) per basis function and exact at the nodes too (the former triple loop was O(n^3)).
  constexpr std::size_t kMaxPoints = 32;  // on the stack up to 32 points (orbit order 31)
  std::array<double, 5 * kMaxPoints> stack;
  std::vector<double> heap;
  double* x = stack.data();
  if (n > kMaxPoints) heap.resize(5 * n), x = heap.data();
  double *P = x + n, *dP = x + 2 * n, *S = x + 3 * n, *dS = x + 4 * n;
  for (std::size_t j = 0; j < n; ++j) x[j] = (v[start + j].t - v[start].t) / h;
  const double xt = (t - v[start].t) / h;
  P[0] = 1.0, dP[0] = 0.0;
  for (std::size_t j = 0; j + 1 < n; ++j) {
    P[j + 1] = P[j] * (xt - x[j]);
    dP[j + 1] = dP[j] * (xt - x[j]) + P[j];
  }
  S[n - 1] = 1.0, dS[n - 1] = 0.0;  // S[j] = prod_{m > j}
  for (std::size_t j = n - 1; j > 0; --j) {
    S[j - 1] = S[j] * (xt - x[j]);
    dS[j - 1] = dS[j] * (xt - x[j]) + S[j];
  }
  // w_j(x_j): for regular samples (x_j == j exactly, the usual case) a fixed table per n.
  bool regular = true;
  for (std::size_t j = 0; j < n; ++j) regular = regular && x[j] == static_cast<double>(j);
  static const std::vector<std::vector<double>> kRegularDen = [] {
    std::vector<std::vector<double>> t(kMaxPoints + 1);
    for (std::size_t m = 1; m <= kMaxPoints; ++m) {
      t[m].assign(m, 1.0);
      for (std::size_t j = 0; j < m; ++j)
        for (std::size_t q = 0; q < m; ++q)
          if (q != j) t[m][j] *= static_cast<double>(j) - static_cast<double>(q);
    }
    return t;
  }();
  const std::size_t c = start + n / 2;  // reference sample for the differences
  Eigen::Vector3d r = Eigen::Vector3d::Zero(), dr = Eigen::Vector3d::Zero();
  for (std::size_t j = 0; j < n; ++j) {
    double den = 1.0;
    if (regular && n <= kMaxPoints) {
      den = kRegularDen[n][j];
    } else {
      for (std::size_t m = 0; m < n; ++m)
        if (m != j) den *= x[j] - x[m];
    }
    const Eigen::Vector3d d = v[start + j].r - v[c].r;
    r += (P[j] * S[j] / den) * d;
    if (velocity) dr += ((dP[j] * S[j] + P[j] * dS[j]) / den) * d;
  }
  itrs_m = v[c].r + r;  // sum of L_j is 1: differences keep the digits of the 26000 km
  if (velocity) *velocity = dr / h;
  return true;
}

std::optional<double> PreciseEphemeris::interpolateClock(const std::vector<ClockPoint>& v,
                                                         double interval,
                                                         const time::Epoch& t) const {
  if (v.empty()) return std::nullopt;
  const auto lo = std::lower_bound(v.begin(), v.end(), t,
                                   [](const ClockPoint& s, const time::Epoch& x) { return s.t < x; });
  const std::size_t i = static_cast<std::size_t>(lo - v.begin());
  if (i < v.size() && std::abs(v[i].t - t) <= kSameEpoch_s) return v[i].bias_s;
  if (i > 0 && std::abs(t - v[i - 1].t) <= kSameEpoch_s) return v[i - 1].bias_s;
  if (i == 0 || i >= v.size()) return std::nullopt;  // no extrapolation of clocks
  const ClockPoint& p = v[i - 1];
  const ClockPoint& q = v[i];
  const double span = q.t - p.t;
  if (interval > 0.0 && span > options_.maxClockGapIntervals * interval + kSameEpoch_s)
    return std::nullopt;
  if (p.event || q.event) return std::nullopt;  // a clock jump between or at the neighbours
  const double w = (t - p.t) / span;
  return p.bias_s + w * (q.bias_s - p.bias_s);
}

std::optional<double> PreciseEphemeris::clock(const std::string& sat, const time::Epoch& t) const {
  if (auto it = clkClocks_.find(sat); it != clkClocks_.end() && !it->second.empty()) {
    const auto iv = clkIntervals_.find(sat);
    return interpolateClock(it->second, iv != clkIntervals_.end() ? iv->second : clockInterval_, t);
  }
  if (!options_.sp3ClockFallback) return std::nullopt;
  if (auto it = sp3Clocks_.find(sat); it != sp3Clocks_.end())
    return interpolateClock(it->second, sp3ClockInterval_, t);
  return std::nullopt;
}

bool PreciseEphemeris::hasOrbit(const std::string& sat) const {
  const auto it = orbits_.find(sat);
  return it != orbits_.end() &&
         it->second.size() >= static_cast<std::size_t>(options_.orbitOrder) + 1;
}

std::string PreciseEphemeris::clockSource(const std::string& sat) const {
  if (auto it = clkClocks_.find(sat); it != clkClocks_.end() && !it->second.empty()) return "clk";
  if (options_.sp3ClockFallback)
    if (auto it = sp3Clocks_.find(sat); it != sp3Clocks_.end() && !it->second.empty()) return "sp3";
  return "";
}

bool PreciseEphemeris::hasClock(const std::string& sat) const { return !clockSource(sat).empty(); }

std::vector<std::string> PreciseEphemeris::satellites() const {
  std::vector<std::string> out;
  for (const auto& [sat, v] : orbits_)
    if (hasOrbit(sat) && hasClock(sat)) out.push_back(sat);
  return out;
}

std::vector<std::string> PreciseEphemeris::satellitesWithoutOrbit() const {
  std::vector<std::string> out;
  for (const auto& s : listed_)
    if (!hasOrbit(s)) out.push_back(s);
  return out;
}

std::vector<std::string> PreciseEphemeris::satellitesWithoutClock() const {
  std::vector<std::string> out;
  for (const auto& s : listed_)
    if (!hasClock(s)) out.push_back(s);
  return out;
}

}  // namespace michi::obs
