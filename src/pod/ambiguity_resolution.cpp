#include "pod/ambiguity_resolution.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include "core/error.hpp"
#include "core/parallel.hpp"
#include "estim/lambda.hpp"
#include "obs/gnss_signals.hpp"
#include "pod/ppp_solve.hpp"

namespace michi::pod::detail {

namespace {

// GPS and QZSS share L1/L2.
constexpr double kLambdaNl = obs::kNarrowLaneWavelengthL1L2;
constexpr double kKappa = obs::kWideLaneKappaL1L2;
using obs::cycleFraction;

// One phase arc longer than the minimum.
struct Arc {
  std::size_t station = 0, group = 0, sat = 0;  // group: station + system
  int arc = 0;
  std::string prn, start;  // start: ISO GPST where the arc's wind-up starts (the truth's)
  double mw = 0.0, mwSigma = 0.0, y = 0.0;
  double duration_s = 0.0, ySigma = 0.0, yFraction = 0.0;  // formal sigma, bias-corrected fraction (cycles)
  time::Epoch first;                                       // the arc's first epoch in the window
  double scatter = 0.0;  // the empirical narrow-lane float scatter at the arc's time (cycles)
  long nw = 0;
  bool wideLane = false, narrowLane = false;
  long sd = 0;  // the fixed between-satellite narrow-lane integer (0 for the reference)
};

struct Network {
  std::vector<Arc> arcs;
  std::vector<std::string> prns;
  std::size_t groups = 0;
};

Network collectArcs(const PodOptions& opt, const std::vector<NetworkStation>& stations,
                    const time::TimeScales& scales) {
  Network net;
  std::map<std::string, std::size_t> satOf;
  std::map<std::pair<std::size_t, char>, std::size_t> groupOf;
  for (std::size_t s = 0; s < stations.size(); ++s) {
    const PreparedStation& p = *stations[s].prepared;
    // The arcs in the solution, and the first epoch of each whose wind-up the model advanced:
    // the arc's wind-up starts there from the principal value, so the simulation truth valid at
    // that epoch is the one to compare with (checkTruth), not the one at the arc's start in the
    // file (the wind-up turns of the hours before the window).
    std::set<int> used;
    std::map<int, time::Epoch> windupStart;
    for (const auto& c : p.cand) {
      if (c.windupAdvanced) windupStart.emplace(c.arc, p.epochs[c.epoch].t);  // in epoch order
      if (c.modelled && c.phaseUsed) used.insert(c.arc);
    }
    for (int a : used) {
      const auto it = p.arcs.find(a);
      if (it == p.arcs.end() || !p.state.ambiguity_m.count(a)) continue;
      const obs::ArcSummary& sum = it->second;
      // The length in the processing window: the preprocessing's arcs may reach beyond it
      // (their wide-lane mean is the better for it, their float narrow-lane is not).
      const time::Epoch first = opt.station.from ? std::max(sum.start, *opt.station.from) : sum.start;
      const time::Epoch last = opt.station.to ? std::min(sum.last, *opt.station.to) : sum.last;
      const double inWindow_s = last - first;
      if (inWindow_s < opt.ambiguity.minArc_s || sum.mwCount < 2) continue;
      Arc arc;
      arc.station = s;
      arc.arc = a;
      arc.prn = sum.sat;
      arc.start = scales.iso(windupStart.at(a), time::TimeScale::GPST, 1);
      arc.sat = satOf.emplace(sum.sat, satOf.size()).first->second;
      arc.group = groupOf.emplace(std::make_pair(s, sum.sat[0]), groupOf.size()).first->second;
      arc.mw = sum.mwMean_cycles;
      arc.mwSigma = sum.mwMeanSigma_cycles;
      arc.duration_s = inWindow_s;
      arc.first = first;
      net.arcs.push_back(arc);
    }
  }
  net.prns.resize(satOf.size());
  for (const auto& [prn, i] : satOf) net.prns[i] = prn;
  net.groups = groupOf.size();
  return net;
}

// Wide-lane: biases from the MW means, then rounding.
void fixWideLanes(const AmbiguityOptions& ar, Network& net, PodAmbiguityReport& rep) {
  std::vector<std::tuple<std::size_t, std::size_t, double, double>> x;
  for (const auto& a : net.arcs) x.emplace_back(a.group, a.sat, a.mw, 1.0 / std::max(a.mwSigma * a.mwSigma, 1e-4));
  const FractionalBiases b = fractionalBiases(x, net.groups, net.prns.size());
  for (auto& a : net.arcs) {
    const double v = a.mw - b.receiver[a.group] + b.satellite[a.sat];
    a.nw = std::lround(v);
    a.wideLane = std::abs(cycleFraction(v)) <= ar.wlMaxFraction && a.mwSigma <= ar.wlMaxSigma_cycles;
    rep.wideLaneFixed += a.wideLane;
  }
  for (std::size_t s = 0; s < net.prns.size(); ++s) rep.wideLaneBias_cycles[net.prns[s]] = b.satellite[s];
}

// LAMBDA on one station-system group's between-satellite narrow-lane differences.
// The constraint of one fixed difference: u_a - u_ref = sd  <=>
// B_a - B_ref = lambda (sd - n_sa + n_sref) + kappa (N_wa - N_wref).
AmbiguityConstraint differenceConstraint(const Arc& a, const Arc& r, const std::vector<double>& satBias) {
  AmbiguityConstraint c;
  c.terms = {{a.station, a.arc, 1.0}, {r.station, r.arc, -1.0}};
  c.value_m = kLambdaNl * (static_cast<double>(a.sd) - satBias[a.sat] + satBias[r.sat]) +
              kKappa * static_cast<double>(a.nw - r.nw);
  return c;
}

// LAMBDA on one station-system group's between-satellite narrow-lane differences. Arcs fixed
// in the round before (fixedBefore: their floats now at the integers of their conditions) keep
// their integers, with the reference among them; only the others are searched, so that a
// later round adds to the fixes of the one before instead of searching them again.
void fixGroup(const AmbiguityOptions& ar, const std::vector<std::size_t>& members, Network& net,
              const std::vector<double>& satBias, const AmbiguityCovariance& cov,
              const std::set<std::pair<std::size_t, int>>& fixedBefore, std::vector<AmbiguityConstraint>& out) {
  std::map<int, Eigen::Index> row;
  for (std::size_t i = 0; i < cov.arcs.size(); ++i) row[cov.arcs[i]] = static_cast<Eigen::Index>(i);
  std::vector<std::size_t> m;
  for (std::size_t k : members)
    if (row.count(net.arcs[k].arc)) m.push_back(k);
  if (m.size() < 2) return;
  const auto var = [&](std::size_t k) { return cov.covariance(row[net.arcs[k].arc], row[net.arcs[k].arc]); };
  for (std::size_t k : m) net.arcs[k].ySigma = std::sqrt(var(k)) / kLambdaNl;
  const auto before = [&](std::size_t k) { return fixedBefore.count({net.arcs[k].station, net.arcs[k].arc}) > 0; };
  const std::size_t ref = *std::min_element(m.begin(), m.end(), [&](auto a, auto b) {
    return before(a) != before(b) ? before(a) : var(a) < var(b);
  });
  const Arc& r = net.arcs[ref];
  const double ur = r.y + satBias[r.sat];
  std::vector<std::size_t> others;
  bool kept = false;
  for (std::size_t k : m) {
    if (k == ref) continue;
    Arc& a = net.arcs[k];
    const double dk = a.y + satBias[a.sat] - ur;
    if (before(ref) && before(k) && std::abs(cycleFraction(dk)) < 0.2) {
      a.narrowLane = kept = true;
      a.sd = std::lround(dk);
      out.push_back(differenceConstraint(a, r, satBias));
    } else {
      others.push_back(k);
    }
  }
  if (kept) {
    net.arcs[ref].narrowLane = true;
    net.arcs[ref].sd = 0;
  }
  if (others.empty()) return;
  const auto n = static_cast<Eigen::Index>(others.size());
  const Eigen::Index jr = row[r.arc];
  Eigen::VectorXd d(n);
  Eigen::MatrixXd q(n, n);
  const double l2 = kLambdaNl * kLambdaNl;
  for (Eigen::Index i = 0; i < n; ++i) {
    const Arc& a = net.arcs[others[static_cast<std::size_t>(i)]];
    d(i) = a.y + satBias[a.sat] - ur;
    const Eigen::Index ji = row[a.arc];
    for (Eigen::Index j = 0; j < n; ++j) {
      const Eigen::Index jj = row[net.arcs[others[static_cast<std::size_t>(j)]].arc];
      q(i, j) = (cov.covariance(ji, jj) - cov.covariance(ji, jr) - cov.covariance(jr, jj) + cov.covariance(jr, jr)) / l2;
    }
  }
  // Calibration: the formal covariance scaled so that its median sigma of a difference is the
  // network's empirical one at the arcs' time (sqrt(s_a^2 + s_ref^2), s the scatter of the
  // corrected floats of that part of the arc, narrowLaneScatterByTime), never below the formal;
  // the relative precision and the correlations of the arcs are kept.
  std::vector<double> sig(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) sig[static_cast<std::size_t>(i)] = std::sqrt(q(i, i));
  std::nth_element(sig.begin(), sig.begin() + n / 2, sig.end());
  const double sigMedian = std::max(sig[static_cast<std::size_t>(n / 2)], 1e-6);
  Eigen::VectorXd scale(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double s = net.arcs[others[static_cast<std::size_t>(i)]].scatter;
    scale(i) = std::max(1.0, std::sqrt(s * s + r.scatter * r.scatter) / sigMedian);
  }
  q = scale.asDiagonal() * q * scale.asDiagonal();
  const estim::PartialFix f = estim::partialFix(d, q, ar.ratio, ar.successRate);
  if (f.fixedIndices.empty()) return;
  net.arcs[ref].narrowLane = true;
  net.arcs[ref].sd = 0;
  for (std::size_t i = 0; i < f.fixedIndices.size(); ++i) {
    Arc& a = net.arcs[others[static_cast<std::size_t>(f.fixedIndices[i])]];
    a.narrowLane = true;
    a.sd = std::lround(f.fixedValues(static_cast<Eigen::Index>(i)));
    out.push_back(differenceConstraint(a, r, satBias));
  }
}

// 1.4826 x the median of |v|: the robust sigma of fractions about integers.
double robustScatter(std::vector<double> v) {
  if (v.empty()) return 0.0;
  for (double& x : v) x = std::abs(x);
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return 1.4826 * v[v.size() / 2];
}

// The float narrow-lanes are not equally good: their error is mostly the orbits' (the station
// covariance holds the satellites fixed), and the orbits are worst at the ends of a 30 h arc
// and for some satellites. The 67-station day 2019-103 from 30 s files: 0.18 cycle for the arcs
// of the first hour, 0.07-0.10 around the middle, 0.26-0.33 in the last two hours; J03 and J07
// 0.23-0.24 against 0.08-0.19 for GPS satellites. One network-wide figure (0.13) makes the
// middle look too poor to fix and the ends and the poor satellites too good (7 of the 8 wrong
// fixes of the first round were QZSS). So an arc's scatter is s_t(bin) x s_sat / s (bins of 2 h
// by the arc's midpoint; s_t, s_sat the robust scatter of the arcs of the bin and of the
// satellite, each the network-wide s where it has fewer than 20 arcs).
void narrowLaneScatterByTime(Network& net, const std::set<std::pair<std::size_t, int>>& fixedBefore,
                             double overall) {
  constexpr double kBin_s = 7200.0;
  constexpr std::size_t kMinArcs = 20;
  if (net.arcs.empty() || overall <= 0.0) return;
  time::Epoch t0 = net.arcs.front().first;
  for (const auto& a : net.arcs) t0 = std::min(t0, a.first);
  const auto bin = [&](const Arc& a) { return static_cast<long>(std::floor(((a.first - t0) + 0.5 * a.duration_s) / kBin_s)); };
  std::map<long, std::vector<double>> byBin;
  std::map<std::size_t, std::vector<double>> bySat;
  for (const auto& a : net.arcs)
    if (a.wideLane && !fixedBefore.count({a.station, a.arc})) {
      byBin[bin(a)].push_back(a.yFraction);
      bySat[a.sat].push_back(a.yFraction);
    }
  const auto scatterOf = [&](const auto& groups) {
    std::map<typename std::decay_t<decltype(groups)>::key_type, double> out;
    for (const auto& [k, v] : groups) out[k] = v.size() >= kMinArcs ? robustScatter(v) : overall;
    return out;
  };
  const auto sTime = scatterOf(byBin);
  const auto sSat = scatterOf(bySat);
  for (auto& a : net.arcs) {
    const auto t = sTime.find(bin(a));
    const auto q = sSat.find(a.sat);
    a.scatter = (t == sTime.end() ? overall : t->second) * (q == sSat.end() ? 1.0 : q->second / overall);
  }
}

// The robust scatter of the arcs whose midpoint is in the middle 24 h of the arcs' span (all
// of them for a span of 24 h or less).
double coreScatter(const Network& net, const std::set<std::pair<std::size_t, int>>& fixedBefore, double overall) {
  if (net.arcs.empty()) return overall;
  time::Epoch t0 = net.arcs.front().first, t1 = t0;
  for (const auto& a : net.arcs) {
    t0 = std::min(t0, a.first);
    t1 = std::max(t1, a.first + a.duration_s);
  }
  const double margin = std::max(0.0, 0.5 * ((t1 - t0) - 86400.0));
  std::vector<double> v;
  for (const auto& a : net.arcs) {
    const double mid = (a.first - t0) + 0.5 * a.duration_s;
    if (a.wideLane && !fixedBefore.count({a.station, a.arc}) && mid >= margin && mid <= (t1 - t0) - margin)
      v.push_back(a.yFraction);
  }
  return v.size() >= 20 ? robustScatter(v) : overall;
}

// Narrow-lane: biases, then per station and system LAMBDA with partial fixing (2 threads).
std::vector<AmbiguityConstraint> fixNarrowLanes(const PodOptions& opt, const std::vector<NetworkStation>& stations,
                                                Network& net, PodAmbiguityReport& rep,
                                                const std::set<std::pair<std::size_t, int>>& fixedBefore) {
  std::vector<std::tuple<std::size_t, std::size_t, double, double>> x;
  for (auto& a : net.arcs) {
    if (!a.wideLane) continue;
    a.y = (stations[a.station].prepared->state.ambiguity_m.at(a.arc) - kKappa * static_cast<double>(a.nw)) / kLambdaNl;
    x.emplace_back(a.group, a.sat, a.y, 1.0);
  }
  const FractionalBiases b = fractionalBiases(x, net.groups, net.prns.size());
  for (std::size_t s = 0; s < net.prns.size(); ++s) rep.narrowLaneBias_cycles[net.prns[s]] = b.satellite[s];
  // The scatter of the bias-corrected floats about integers (robust: 1.4826 MAD) is the float
  // ambiguities' real error, which the station's covariance (satellites held fixed) does not
  // have: orbit and satellite clock errors. It calibrates that covariance (fixGroup).
  std::vector<double> f;
  std::size_t k = 0;
  for (auto& a : net.arcs) {
    if (!a.wideLane) continue;
    const auto& [g, s, v, w] = x[k++];
    a.yFraction = cycleFraction(v - b.receiver[g] + b.satellite[s]);
    if (!fixedBefore.count({a.station, a.arc})) f.push_back(a.yFraction);
  }
  const double scatter = robustScatter(f);
  rep.narrowLaneScatter_cycles = scatter;
  rep.narrowLaneCoreScatter_cycles = coreScatter(net, fixedBefore, scatter);
  if (opt.ambiguity.scatterCalibration == "time_satellite")
    narrowLaneScatterByTime(net, fixedBefore, scatter);
  else
    for (auto& a : net.arcs) a.scatter = scatter;
  // Floats that scatter by more than pod.ar_nl_max_scatter_cycles (0.2, robust) are not fixed at
  // all: a uniform-looking fraction (0.29) means the float solution cannot tell the integers
  // (measured on a 10-station network, 0.24: 9 of 45 fixes wrong).
  if (scatter > opt.ambiguity.nlMaxScatter_cycles) return {};
  std::vector<std::vector<std::size_t>> byStation(stations.size());
  for (std::size_t k = 0; k < net.arcs.size(); ++k)
    if (net.arcs[k].wideLane) byStation[net.arcs[k].station].push_back(k);
  // Per station, then joined in station order: the same constraints on any thread count.
  std::vector<std::vector<AmbiguityConstraint>> perStation(stations.size());
  parallelFor(stations.size(), opt.threads, [&](std::size_t s) {
    if (byStation[s].size() < 2) return;
    const PreparedStation& p = *stations[s].prepared;
    const SolveContext ctx{opt.station, stations[s].name(), p.epochs, *p.bins, p.zhd};
    const AmbiguityCovariance cov = ambiguityCovariance(ctx, p.sats, p.cand);
    std::map<std::size_t, std::vector<std::size_t>> groups;
    for (std::size_t k : byStation[s]) groups[net.arcs[k].group].push_back(k);
    for (const auto& [g, members] : groups)
      fixGroup(opt.ambiguity, members, net, b.satellite, cov, fixedBefore, perStation[s]);
  });
  std::vector<AmbiguityConstraint> out;
  for (auto& v : perStation) out.insert(out.end(), std::make_move_iterator(v.begin()), std::make_move_iterator(v.end()));
  return out;
}

// Fixed minus true integers e = k_sat + m_group for right fixes (the datum of undifferenced
// fixing); k and m by alternating modes, started once from the groups and once from the
// satellites (either start can stall where the other finds the decomposition: 243 of 7502
// wide-lanes of the 133-station day counted wrong from the groups, 0 from the satellites); the
// count of the others, the smaller of the two.
long wrongBeyondDatum(const std::vector<std::tuple<std::size_t, std::size_t, long>>& e, std::size_t groups,
                      std::size_t sats) {
  const auto mode = [](const std::map<long, int>& h) {
    return std::max_element(h.begin(), h.end(), [](auto& a, auto& b) { return a.second < b.second; })->first;
  };
  const auto count = [&](bool satellitesFirst) {
    std::vector<long> k(sats, 0), m(groups, 0);
    const auto groupModes = [&] {
      std::vector<std::map<long, int>> hg(groups);
      for (const auto& [g, s, v] : e) ++hg[g][v - k[s]];
      for (std::size_t g = 0; g < groups; ++g)
        if (!hg[g].empty()) m[g] = mode(hg[g]);
    };
    const auto satelliteModes = [&] {
      std::vector<std::map<long, int>> hs(sats);
      for (const auto& [g, s, v] : e) ++hs[s][v - m[g]];
      for (std::size_t s = 0; s < sats; ++s)
        if (!hs[s].empty()) k[s] = mode(hs[s]);
    };
    for (int round = 0; round < 6; ++round) {
      if (satellitesFirst) satelliteModes();
      groupModes();
      if (!satellitesFirst) satelliteModes();
    }
    long wrong = 0;
    for (const auto& [g, s, v] : e) wrong += v != k[s] + m[g];
    return wrong;
  };
  return std::min(count(false), count(true));
}

// The wrong fixes against michi simulate's truth/ambiguities.json.
void checkTruth(const std::string& file, const std::vector<NetworkStation>& stations, const Network& net,
                PodAmbiguityReport& rep) {
  std::ifstream in(file);
  if (!in) throw Error(fmt::format("{}: cannot open the ambiguity truth (pod.ar_truth)", file));
  nlohmann::json truth;
  try {
    in >> truth;
  } catch (const std::exception& e) {
    throw Error(fmt::format("{}: not JSON ({})", file, e.what()));
  }
  std::map<std::string, const nlohmann::json*> byStation;
  for (const auto& [name, list] : truth.items()) byStation[name.substr(0, 4)] = &list;
  std::vector<std::tuple<std::size_t, std::size_t, long>> wl, nl;
  long found = 0;
  for (const auto& a : net.arcs) {
    const auto it = byStation.find(stations[a.station].name());
    if (it == byStation.end()) continue;
    const nlohmann::json* best = nullptr;
    for (const auto& t : *it->second)
      if (t.at("sat") == a.prn && t.at("from").get<std::string>() <= a.start) best = &t;
    if (!best) continue;
    ++found;
    const auto n1 = std::lround(best->at("n1").get<double>()), n2 = std::lround(best->at("n2").get<double>());
    if (a.wideLane) wl.emplace_back(a.group, a.sat, a.nw - (n1 - n2));
    if (a.narrowLane) nl.emplace_back(a.group, a.sat, a.sd - n1);
  }
  rep.truthArcs = found;
  rep.wideLaneWrong = wrongBeyondDatum(wl, net.groups, net.prns.size());
  rep.narrowLaneWrong = wrongBeyondDatum(nl, net.groups, net.prns.size());
}

}  // namespace

FractionalBiases fractionalBiases(const std::vector<std::tuple<std::size_t, std::size_t, double, double>>& x,
                                  std::size_t receivers, std::size_t satellites) {
  FractionalBiases b{std::vector<double>(receivers, 0.0), std::vector<double>(satellites, 0.0)};
  std::vector<bool> active(x.size(), true);
  const auto circularMean = [](const std::vector<Eigen::Vector2d>& acc, std::vector<double>& v) {
    for (std::size_t i = 0; i < v.size(); ++i)
      if (acc[i].norm() > 0.0) v[i] = std::atan2(acc[i](0), acc[i](1)) / (2.0 * M_PI);
  };
  for (int round = 0; round < 8; ++round) {
    std::vector<Eigen::Vector2d> as(satellites, Eigen::Vector2d::Zero()), ar(receivers, Eigen::Vector2d::Zero());
    for (std::size_t k = 0; k < x.size(); ++k) {
      if (!active[k]) continue;
      const auto& [r, s, v, w] = x[k];
      const double phi = 2.0 * M_PI * (b.receiver[r] - v);  // sat = rec - x (mod 1)
      as[s] += w * Eigen::Vector2d(std::sin(phi), std::cos(phi));
    }
    circularMean(as, b.satellite);
    for (std::size_t k = 0; k < x.size(); ++k) {
      if (!active[k]) continue;
      const auto& [r, s, v, w] = x[k];
      const double phi = 2.0 * M_PI * (v + b.satellite[s]);  // rec = x + sat (mod 1)
      ar[r] += w * Eigen::Vector2d(std::sin(phi), std::cos(phi));
    }
    circularMean(ar, b.receiver);
    if (round >= 2)
      for (std::size_t k = 0; k < x.size(); ++k) {
        const auto& [r, s, v, w] = x[k];
        active[k] = std::abs(cycleFraction(v - b.receiver[r] + b.satellite[s])) <= 0.3;
      }
  }
  return b;
}

AmbiguityFixing resolveAmbiguities(const PodOptions& opt, const std::vector<NetworkStation>& stations,
                                   const time::TimeScales& scales, const AmbiguityFixing* previous) {
  const auto t0 = std::chrono::steady_clock::now();
  AmbiguityFixing out;
  PodAmbiguityReport& rep = out.report;
  rep.mode = opt.ambiguity.mode;
  Network net = collectArcs(opt, stations, scales);
  rep.arcs = net.arcs.size();
  fixWideLanes(opt.ambiguity, net, rep);
  out.constraints = fixNarrowLanes(opt, stations, net, rep, previous ? previous->narrowLaneArcs : decltype(out.narrowLaneArcs){});
  rep.constraints = out.constraints.size();
  std::set<std::size_t> groups;
  for (const auto& a : net.arcs)
    if (a.narrowLane) {
      ++rep.narrowLaneFixed;
      groups.insert(a.group);
      out.narrowLaneArcs.insert({a.station, a.arc});
    }
  rep.stationsFixed = groups.size();
  if (!opt.ambiguity.truth.empty()) checkTruth(opt.ambiguity.truth, stations, net, rep);
  if (const char* dump = std::getenv("MICHI_AR_DUMP")) {  // diagnostics: one line per arc
    std::ofstream o(dump, std::ios::app);  // one block per round
    o << fmt::format("# round, {} fixed before\n", previous ? previous->narrowLaneArcs.size() : 0);
    for (const auto& a : net.arcs)
      o << fmt::format("{} {} {} {:.4f} {:.4f} {} {} {:.4f} {} {} {:.0f} {:.4f} {} {:.4f} {:.4f}\n", stations[a.station].name(), a.prn,
                       a.start, a.mw, a.mwSigma, a.nw, a.wideLane, a.y, a.narrowLane, a.sd, a.duration_s, a.ySigma,
                       previous && previous->narrowLaneArcs.count({a.station, a.arc}) ? 1 : 0, a.yFraction, a.scatter);
  }
  rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace michi::pod::detail
