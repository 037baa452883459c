#include "estim/lambda.hpp"

#include <fmt/format.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "core/error.hpp"

namespace michi::estim {

namespace {

// Integer Gauss transformation (i > j): z_j -= mu z_i with mu = round(L_ij), so that
// |L_ij| <= 1/2 afterwards; L <- L Z_ij, Z <- Z Z_ij (Chang et al. 2005, eq. 7).
void gauss(Decorrelation& d, Eigen::Index i, Eigen::Index j) {
  const double mu = std::round(d.L(i, j));
  if (mu == 0.0) return;
  const Eigen::Index n = d.L.rows();
  d.L.block(i, j, n - i, 1) -= mu * d.L.block(i, i, n - i, 1);
  d.Z.col(j) -= mu * d.Z.col(i);
}

// Swaps z_j and z_{j+1} and updates L, D so that Q_z = L^T D L still holds (eq. 11-13);
// del = D_j + L_{j+1,j}^2 D_{j+1}, the new D_{j+1}.
void permute(Decorrelation& d, Eigen::Index j, double del) {
  const Eigen::Index n = d.L.rows();
  const double eta = d.D(j) / del;
  const double lam = d.D(j + 1) * d.L(j + 1, j) / del;
  d.D(j) = eta * d.D(j + 1);
  d.D(j + 1) = del;
  for (Eigen::Index k = 0; k < j; ++k) {
    const double a0 = d.L(j, k), a1 = d.L(j + 1, k);
    d.L(j, k) = -d.L(j + 1, j) * a0 + a1;
    d.L(j + 1, k) = eta * a0 + lam * a1;
  }
  d.L(j + 1, j) = lam;
  for (Eigen::Index k = j + 2; k < n; ++k) std::swap(d.L(k, j), d.L(k, j + 1));
  d.Z.col(j).swap(d.Z.col(j + 1));
}

double normalCdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

// Schnorr-Euchner search of the decorrelated problem (Chang et al. 2005, algorithm SEARCH):
// conditional estimates zb_k = zhat_k + sum_{i>k} L_ik (zhat_i - z_i)... descending from the last
// ambiguity, trying integers in zig-zag order about each conditional estimate.
void search(const Eigen::VectorXd& zhat, const Decorrelation& d, int m,
            std::vector<Eigen::VectorXd>& best, std::vector<double>& norms) {
  const Eigen::Index n = zhat.size();
  constexpr long kMaxLoops = 10'000'000;  // a guard: success-rate-screened problems need few
  Eigen::MatrixXd S = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd dist = Eigen::VectorXd::Zero(n), zb(n), z(n), step(n);
  const auto sgn = [](double v) { return v <= 0.0 ? -1.0 : 1.0; };
  double bound = std::numeric_limits<double>::infinity();
  Eigen::Index k = n - 1;
  zb(k) = zhat(k);
  z(k) = std::round(zb(k));
  double y = zb(k) - z(k);
  step(k) = sgn(y);
  best.clear();
  norms.clear();
  for (long loop = 0; loop < kMaxLoops; ++loop) {
    const double newDist = dist(k) + y * y / d.D(k);
    if (newDist < bound) {
      if (k != 0) {
        --k;
        dist(k) = newDist;
        for (Eigen::Index i = 0; i <= k; ++i) S(k, i) = S(k + 1, i) + (z(k + 1) - zb(k + 1)) * d.L(k + 1, i);
        zb(k) = zhat(k) + S(k, k);
        z(k) = std::round(zb(k));
        y = zb(k) - z(k);
        step(k) = sgn(y);
      } else {
        if (static_cast<int>(best.size()) < m) {
          best.push_back(z);
          norms.push_back(newDist);
        } else {
          const auto worst = std::max_element(norms.begin(), norms.end()) - norms.begin();
          best[static_cast<std::size_t>(worst)] = z;
          norms[static_cast<std::size_t>(worst)] = newDist;
        }
        if (static_cast<int>(best.size()) == m) bound = *std::max_element(norms.begin(), norms.end());
        z(0) += step(0);
        y = zb(0) - z(0);
        step(0) = -step(0) - sgn(step(0));
      }
    } else {
      if (k == n - 1) return;
      ++k;
      z(k) += step(k);
      y = zb(k) - z(k);
      step(k) = -step(k) - sgn(step(k));
    }
  }
  throw Error(fmt::format("LAMBDA search: no end after {} steps ({} ambiguities)", kMaxLoops, n));
}

}  // namespace

void ltdl(const Eigen::MatrixXd& Q, Eigen::MatrixXd& L, Eigen::VectorXd& D) {
  const Eigen::Index n = Q.rows();
  if (Q.cols() != n) throw Error("LAMBDA: covariance matrix not square");
  Eigen::MatrixXd A = Q;
  L = Eigen::MatrixXd::Zero(n, n);
  D.resize(n);
  // From the last row up: D_i the variance of a_i conditioned on a_{i+1..n-1}... (the
  // "reverse" Cholesky of de Jonge & Tiberius 1996).
  for (Eigen::Index i = n - 1; i >= 0; --i) {
    D(i) = A(i, i);
    if (!(D(i) > 0.0)) throw Error(fmt::format("LAMBDA: covariance matrix not positive definite (row {})", i));
    const double a = std::sqrt(D(i));
    for (Eigen::Index j = 0; j <= i; ++j) L(i, j) = A(i, j) / a;
    for (Eigen::Index j = 0; j < i; ++j)
      for (Eigen::Index k = 0; k <= j; ++k) A(j, k) -= L(i, k) * L(i, j);
    const double lii = L(i, i);
    for (Eigen::Index j = 0; j <= i; ++j) L(i, j) /= lii;
  }
}

Decorrelation decorrelate(const Eigen::MatrixXd& Q) {
  Decorrelation d;
  ltdl(Q, d.L, d.D);
  const Eigen::Index n = Q.rows();
  d.Z = Eigen::MatrixXd::Identity(n, n);
  Eigen::Index j = n - 2, k = n - 2;
  while (j >= 0) {
    if (j <= k)
      for (Eigen::Index i = j + 1; i < n; ++i) gauss(d, i, j);
    const double del = d.D(j) + d.L(j + 1, j) * d.L(j + 1, j) * d.D(j + 1);
    if (del + 1.0e-6 < d.D(j + 1)) {
      permute(d, j, del);
      k = j;
      j = n - 2;
    } else {
      --j;
    }
  }
  return d;
}

double bootstrappedSuccessRate(const Eigen::VectorXd& D) {
  double p = 1.0;
  for (Eigen::Index i = 0; i < D.size(); ++i) p *= 2.0 * normalCdf(0.5 / std::sqrt(D(i))) - 1.0;
  return p;
}

IntegerSolution lambdaSearch(const Eigen::VectorXd& ahat, const Eigen::MatrixXd& Q, int candidates) {
  if (ahat.size() == 0 || Q.rows() != ahat.size())
    throw Error(fmt::format("LAMBDA: {} ambiguities with a {}x{} covariance", ahat.size(), Q.rows(), Q.cols()));
  const Decorrelation d = decorrelate(Q);
  // Integers of the float solution are removed first (the search is on the fractions), as the
  // decorrelated floats can be large.
  const Eigen::VectorXd shift = ahat.array().round().matrix();
  const Eigen::VectorXd zhat = d.Z.transpose() * (ahat - shift);
  IntegerSolution out;
  std::vector<Eigen::VectorXd> z;
  search(zhat, d, std::max(1, candidates), z, out.squaredNorms);
  std::vector<std::size_t> order(z.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](auto a, auto b) { return out.squaredNorms[a] < out.squaredNorms[b]; });
  const Eigen::FullPivLU<Eigen::MatrixXd> zt(d.Z.transpose());
  std::vector<double> sorted;
  for (std::size_t i : order) {
    out.candidates.push_back((zt.solve(z[i]).array().round().matrix() + shift).eval());
    sorted.push_back(out.squaredNorms[i]);
  }
  out.squaredNorms = sorted;
  out.ratio = out.squaredNorms.size() < 2 ? 0.0
              : out.squaredNorms[0] > 0.0 ? out.squaredNorms[1] / out.squaredNorms[0]
                                          : std::numeric_limits<double>::infinity();
  out.successRate = bootstrappedSuccessRate(d.D);
  return out;
}

PartialFix partialFix(const Eigen::VectorXd& ahat, const Eigen::MatrixXd& Q, double minRatio,
                      double minSuccessRate) {
  std::vector<int> keep(static_cast<std::size_t>(ahat.size()));
  std::iota(keep.begin(), keep.end(), 0);
  std::stable_sort(keep.begin(), keep.end(), [&](int a, int b) { return Q(a, a) < Q(b, b); });
  PartialFix out;
  while (!keep.empty()) {
    const auto n = static_cast<Eigen::Index>(keep.size());
    Eigen::VectorXd a(n);
    Eigen::MatrixXd q(n, n);
    for (Eigen::Index i = 0; i < n; ++i) {
      a(i) = ahat(keep[static_cast<std::size_t>(i)]);
      for (Eigen::Index j = 0; j < n; ++j) q(i, j) = Q(keep[static_cast<std::size_t>(i)], keep[static_cast<std::size_t>(j)]);
    }
    const double p = bootstrappedSuccessRate(decorrelate(q).D);
    if (p >= minSuccessRate) {
      const IntegerSolution s = lambdaSearch(a, q, 2);
      if (s.ratio >= minRatio) {
        std::vector<std::size_t> order(keep.size());
        std::iota(order.begin(), order.end(), 0);
        std::sort(order.begin(), order.end(), [&](auto x, auto y) { return keep[x] < keep[y]; });
        out.fixedValues.resize(n);
        for (std::size_t i = 0; i < order.size(); ++i) {
          out.fixedIndices.push_back(keep[order[i]]);
          out.fixedValues(static_cast<Eigen::Index>(i)) = s.candidates[0](static_cast<Eigen::Index>(order[i]));
        }
        out.ratio = s.ratio;
        out.successRate = p;
        return out;
      }
    }
    // Drop the least precise: one at a time for small sets, 5 % at a time for large ones.
    const std::size_t drop = std::max<std::size_t>(1, keep.size() / 20);
    keep.resize(keep.size() - std::min(drop, keep.size()));
  }
  return out;
}

}  // namespace michi::estim
