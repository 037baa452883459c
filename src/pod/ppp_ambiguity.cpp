#include "pod/ppp_ambiguity.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "core/error.hpp"
#include "estim/lambda.hpp"
#include "obs/gnss_signals.hpp"

namespace michi::pod::detail {

namespace {

// GPS and QZSS share L1/L2.
constexpr double kLambdaNl = obs::kNarrowLaneWavelengthL1L2;
constexpr double kKappa = obs::kWideLaneKappaL1L2;
using obs::cycleFraction;


struct Arc {
  int arc = 0;
  char system = 'G';
  double mw = 0.0, mwSigma = 0.0, y = 0.0;
  long nw = 0;
  bool wideLane = false;
};

// The candidate arcs: used in the solution, every OSB applied, long enough, MW mean known.
std::vector<Arc> candidateArcs(const PppArOptions& ar, const PreparedStation& st, std::size_t& used) {
  std::map<int, char> system;
  for (const auto& c : st.cand)
    if (c.modelled && c.phaseUsed) system.emplace(c.arc, st.sats[c.sat].system);
  used = system.size();
  std::vector<Arc> out;
  for (const auto& [a, sys] : system) {
    const auto it = st.arcs.find(a);
    if (!st.integerArcs.count(a) || it == st.arcs.end() || !st.state.ambiguity_m.count(a)) continue;
    const obs::ArcSummary& s = it->second;
    if (s.last - s.start < ar.minArc_s || s.mwCount < 2) continue;
    Arc x;
    x.arc = a;
    x.system = sys;
    x.mw = s.mwMean_cycles;
    x.mwSigma = s.mwMeanSigma_cycles;
    out.push_back(x);
  }
  return out;
}

// Weighted circular mean of the fractions of v (cycles), in [-0.5, 0.5).
double circularMean(const std::vector<std::pair<double, double>>& v) {
  double s = 0.0, c = 0.0;
  for (const auto& [x, w] : v) {
    s += w * std::sin(2.0 * M_PI * x);
    c += w * std::cos(2.0 * M_PI * x);
  }
  return std::atan2(s, c) / (2.0 * M_PI);
}

// 1.4826 x the median of the absolute fractions: their standard deviation, robust.
double robustScatter(std::vector<double> frac) {
  const auto mid = frac.begin() + static_cast<std::ptrdiff_t>(frac.size() / 2);
  std::nth_element(frac.begin(), mid, frac.end());
  return 1.4826 * *mid;
}

// Wide-lane per system: the receiver bias (twice: the second time without the arcs more than
// 0.3 cycle off), then rounding.
void fixWideLanes(const PppArOptions& ar, std::vector<Arc>& arcs, PppAmbiguityReport& rep) {
  std::map<char, std::vector<std::size_t>> bySystem;
  for (std::size_t i = 0; i < arcs.size(); ++i) bySystem[arcs[i].system].push_back(i);
  for (const auto& [sys, idx] : bySystem) {
    double b = 0.0;
    for (int round = 0; round < 2; ++round) {
      std::vector<std::pair<double, double>> v;
      for (std::size_t i : idx)
        if (round == 0 || std::abs(cycleFraction(arcs[i].mw - b)) <= 0.3)
          v.emplace_back(arcs[i].mw, 1.0 / std::max(arcs[i].mwSigma * arcs[i].mwSigma, 1e-4));
      if (!v.empty()) b = circularMean(v);
    }
    rep.receiverWideLane_cycles[std::string(1, sys)] = b;
    for (std::size_t i : idx) {
      Arc& a = arcs[i];
      const double v = a.mw - b;
      a.nw = std::lround(v);
      a.wideLane = std::abs(cycleFraction(v)) <= ar.wlMaxFraction && a.mwSigma <= ar.wlMaxSigma_cycles;
      spdlog::debug("ppp ar: arc {} ({}) wide-lane {:.3f} - receiver {:.3f}, sigma {:.3f}: {}", a.arc, sys, a.mw, b,
                    a.mwSigma, a.wideLane ? "fixed" : "float");
      rep.wideLaneFixed += a.wideLane;
    }
  }
}

// Narrow-lane of one system's wide-lane fixed arcs (members: indices into arcs).
void fixSystem(const PppArOptions& ar, const std::vector<std::size_t>& members, const std::vector<Arc>& arcs,
               const AmbiguityCovariance& cov, PppAmbiguityFixing& out) {
  std::map<int, Eigen::Index> row;
  for (std::size_t i = 0; i < cov.arcs.size(); ++i) row[cov.arcs[i]] = static_cast<Eigen::Index>(i);
  std::vector<std::size_t> m;
  for (std::size_t k : members)
    if (row.count(arcs[k].arc)) m.push_back(k);
  if (m.size() < 2) return;
  const auto var = [&](std::size_t k) { return cov.covariance(row[arcs[k].arc], row[arcs[k].arc]); };
  const std::size_t ref = *std::min_element(m.begin(), m.end(), [&](auto a, auto b) { return var(a) < var(b); });
  std::vector<std::size_t> others;
  for (std::size_t k : m)
    if (k != ref) others.push_back(k);
  const auto n = static_cast<Eigen::Index>(others.size());
  const Eigen::Index jr = row[arcs[ref].arc];
  Eigen::VectorXd d(n);
  Eigen::MatrixXd q(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Arc& a = arcs[others[static_cast<std::size_t>(i)]];
    d(i) = a.y - arcs[ref].y;
    const Eigen::Index ji = row[a.arc];
    for (Eigen::Index j = 0; j < n; ++j) {
      const Eigen::Index jj = row[arcs[others[static_cast<std::size_t>(j)]].arc];
      q(i, j) = (cov.covariance(ji, jj) - cov.covariance(ji, jr) - cov.covariance(jr, jj) + cov.covariance(jr, jr)) /
                (kLambdaNl * kLambdaNl);
    }
  }
  for (Eigen::Index i = 0; i < n; ++i)
    spdlog::debug("ppp ar: {} arc {} - ref arc {}: N_w {} - {}, narrow-lane {:.3f} sigma {:.3f} cycles",
                  arcs[ref].system, arcs[others[static_cast<std::size_t>(i)]].arc, arcs[ref].arc,
                  arcs[others[static_cast<std::size_t>(i)]].nw, arcs[ref].nw, d(i), std::sqrt(q(i, i)));
  // Floats that scatter about integers by more than ar_nl_max_scatter_cycles (robust: 1.4826 MAD of the
  // fractions) are not fixed at all, as in the network (pod/ambiguity_resolution.cpp): the
  // products' satellite model (antenna offsets, attitude) or clocks differ from michi's, and a
  // search would return integers that pass the ratio test and are wrong. Only floats known to
  // better than half that limit can show it: early in a static run (sigma 0.3 cycle) any
  // products scatter so, and the search's success rate is what keeps them float.
  std::vector<double> frac, fracAll;
  for (Eigen::Index i = 0; i < n; ++i) {
    fracAll.push_back(std::abs(cycleFraction(d(i))));
    if (std::sqrt(q(i, i)) <= 0.5 * ar.nlMaxScatter_cycles) frac.push_back(fracAll.back());
  }
  const bool guard = frac.size() >= 3;
  const double scatter = robustScatter(guard ? frac : fracAll);
  out.report.narrowLaneScatter_cycles[std::string(1, arcs[ref].system)] = scatter;
  if (guard && scatter > ar.nlMaxScatter_cycles) {
    out.report.warnings.push_back(fmt::format(
        "{}: narrow-lane floats scatter by {:.2f} cycles about integers (> {:.2f}): not fixed (satellite antenna "
        "model, attitude or clocks of the products differ from michi's?)",
        arcs[ref].system, scatter, ar.nlMaxScatter_cycles));
    return;
  }
  estim::PartialFix f;
  try {
    f = estim::partialFix(d, q, ar.ratio, ar.successRate);
  } catch (const Error& e) {
    spdlog::warn("ppp: narrow-lane search of system {} failed: {}", arcs[ref].system, e.what());
    return;
  }
  if (f.fixedIndices.empty()) return;
  PppAmbiguityReport& rep = out.report;
  rep.narrowLaneFixed += f.fixedIndices.size() + 1;  // + the reference
  rep.ratio = rep.ratio == 0.0 ? f.ratio : std::min(rep.ratio, f.ratio);
  rep.successRate = rep.successRate == 0.0 ? f.successRate : std::min(rep.successRate, f.successRate);
  for (std::size_t i = 0; i < f.fixedIndices.size(); ++i) {
    const Arc& a = arcs[others[static_cast<std::size_t>(f.fixedIndices[i])]];
    const long sd = std::lround(f.fixedValues(static_cast<Eigen::Index>(i)));
    out.fixed.conditions.push_back(
        {a.arc, arcs[ref].arc, kLambdaNl * static_cast<double>(sd) + kKappa * static_cast<double>(a.nw - arcs[ref].nw)});
  }
}

}  // namespace

PppAmbiguityFixing resolvePppAmbiguities(const PppArOptions& ar, const SolveContext& ctx,
                                         const PreparedStation& st) {
  PppAmbiguityFixing out;
  PppAmbiguityReport& rep = out.report;
  rep.attempted = true;
  rep.floatSatellites = st.floatSatellites;
  out.fixed.sigma_m = ar.constraintSigma_m;
  std::vector<Arc> arcs = candidateArcs(ar, st, rep.ambiguities);
  rep.integerArcs = arcs.size();
  fixWideLanes(ar, arcs, rep);
  std::map<char, std::vector<std::size_t>> bySystem;
  for (std::size_t i = 0; i < arcs.size(); ++i) {
    Arc& a = arcs[i];
    if (!a.wideLane) continue;
    a.y = (st.state.ambiguity_m.at(a.arc) - kKappa * static_cast<double>(a.nw)) / kLambdaNl;
    bySystem[a.system].push_back(i);
  }
  if (!bySystem.empty()) {
    const AmbiguityCovariance cov = ambiguityCovariance(ctx, st.sats, st.cand);
    for (const auto& [sys, members] : bySystem) fixSystem(ar, members, arcs, cov, out);
  }
  rep.fixedFraction = rep.ambiguities ? static_cast<double>(rep.narrowLaneFixed) / static_cast<double>(rep.ambiguities) : 0.0;
  return out;
}

}  // namespace michi::pod::detail
