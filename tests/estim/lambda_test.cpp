#include "estim/lambda.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "core/error.hpp"

namespace michi::estim {

namespace {

// A random symmetric positive definite, strongly correlated covariance (as float ambiguities
// of a short GNSS arc: a few large common modes on top of small noise).
Eigen::MatrixXd correlatedCovariance(int n, std::mt19937& rng, double common, double noise) {
  std::normal_distribution<double> g(0.0, 1.0);
  Eigen::MatrixXd A(n, 3);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < 3; ++j) A(i, j) = g(rng);
  Eigen::MatrixXd Q = common * A * A.transpose();
  Q.diagonal().array() += noise;
  return Q;
}

// The second method: every integer vector within +-r of the rounded float, the two smallest
// (a - ahat)^T Q^-1 (a - ahat).
std::pair<Eigen::VectorXd, std::pair<double, double>> bruteForce(const Eigen::VectorXd& ahat,
                                                                 const Eigen::MatrixXd& Q, int r) {
  const Eigen::Index n = ahat.size();
  const Eigen::MatrixXd W = Q.inverse();
  Eigen::VectorXd best, a(n);
  double f1 = std::numeric_limits<double>::infinity(), f2 = f1;
  std::vector<int> off(static_cast<std::size_t>(n), -r);
  while (true) {
    for (Eigen::Index i = 0; i < n; ++i) a(i) = std::round(ahat(i)) + off[static_cast<std::size_t>(i)];
    const double f = (a - ahat).dot(W * (a - ahat));
    if (f < f1) { f2 = f1; f1 = f; best = a; }
    else if (f < f2) { f2 = f; }
    Eigen::Index k = 0;
    while (k < n && ++off[static_cast<std::size_t>(k)] > r) off[static_cast<std::size_t>(k++)] = -r;
    if (k == n) break;
  }
  return {best, {f1, f2}};
}

}  // namespace

TEST(Lambda, LtdlReproducesTheCovariance) {
  std::mt19937 rng(3);
  const Eigen::MatrixXd Q = correlatedCovariance(6, rng, 2.0, 0.01);
  Eigen::MatrixXd L;
  Eigen::VectorXd D;
  ltdl(Q, L, D);
  EXPECT_LT((L.transpose() * D.asDiagonal() * L - Q).norm(), 1e-10 * Q.norm());
  for (int i = 0; i < 6; ++i) EXPECT_DOUBLE_EQ(L(i, i), 1.0);
  EXPECT_TRUE((L.triangularView<Eigen::StrictlyUpper>().toDenseMatrix().array() == 0.0).all());
}

TEST(Lambda, DecorrelationIsUnimodularAndReducesTheVariances) {
  std::mt19937 rng(5);
  const Eigen::MatrixXd Q = correlatedCovariance(8, rng, 5.0, 0.001);
  const Decorrelation d = decorrelate(Q);
  // Z integer with |det Z| = 1 (so z = Z^T a maps integers onto integers, both ways).
  EXPECT_TRUE(((d.Z.array() - d.Z.array().round()).abs() < 1e-12).all());
  EXPECT_NEAR(std::abs(d.Z.determinant()), 1.0, 1e-9);
  const Eigen::MatrixXd Qz = d.Z.transpose() * Q * d.Z;
  EXPECT_LT((d.L.transpose() * d.D.asDiagonal() * d.L - Qz).norm(), 1e-8 * Qz.norm());
  // Reduced: |L_ij| <= 1/2 below the diagonal; the volume (det = prod D) kept; the
  // decorrelated variances far below the original ones (5 cycles^2 common modes, 0.001 noise).
  for (int i = 1; i < 8; ++i)
    for (int j = 0; j < i; ++j) EXPECT_LE(std::abs(d.L(i, j)), 0.5 + 1e-12);
  EXPECT_NEAR(d.D.prod() / Q.determinant(), 1.0, 1e-6);
  EXPECT_LT(Qz.diagonal().sum(), 0.1 * Q.diagonal().sum());
}

// The 3-D example of de Jonge & Tiberius (1996, LGR-Series 12, Delft), also the demo of the
// Delft LAMBDA toolbox: the integer least-squares solution is (5, 3, 4), not the rounded float
// (5, 3, 3); confirmed here by enumeration.
TEST(Lambda, PublishedThreeDimensionalExample) {
  Eigen::MatrixXd Q(3, 3);
  Q << 6.290, 5.978, 0.544, 5.978, 6.292, 2.340, 0.544, 2.340, 6.288;
  const Eigen::Vector3d ahat(5.45, 3.10, 2.97);
  const IntegerSolution s = lambdaSearch(ahat, Q, 2);
  ASSERT_EQ(s.candidates.size(), 2u);
  EXPECT_EQ(s.candidates[0], Eigen::Vector3d(5, 3, 4));
  const auto [best, norms] = bruteForce(ahat, Q, 4);
  EXPECT_EQ(best, s.candidates[0]);
  EXPECT_NEAR(s.squaredNorms[0], norms.first, 1e-9);
  EXPECT_NEAR(s.squaredNorms[1], norms.second, 1e-9);
  EXPECT_NEAR(s.ratio, norms.second / norms.first, 1e-9);
}

TEST(Lambda, AgreesWithEnumerationOnRandomProblems) {
  std::mt19937 rng(11);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 2 + trial % 4;
    const Eigen::MatrixXd Q = correlatedCovariance(n, rng, 0.3, 0.02);
    Eigen::VectorXd ahat(n);
    for (int i = 0; i < n; ++i) ahat(i) = 10.0 * g(rng);
    const IntegerSolution s = lambdaSearch(ahat, Q, 2);
    const auto [best, norms] = bruteForce(ahat, Q, 3);
    EXPECT_EQ(s.candidates[0], best) << "trial " << trial;
    EXPECT_NEAR(s.squaredNorms[0], norms.first, 1e-8 * (1 + norms.first)) << "trial " << trial;
    EXPECT_NEAR(s.squaredNorms[1], norms.second, 1e-8 * (1 + norms.second)) << "trial " << trial;
  }
}

TEST(Lambda, BootstrappedSuccessRateMatchesSimulation) {
  // Independent check of P = prod(2 Phi(1/(2 sigma_i|I)) - 1): sample floats around a known
  // integer vector with covariance Q, bootstrap in the decorrelated space (sequential
  // conditional rounding), count the correct ones.
  std::mt19937 rng(17);
  const Eigen::MatrixXd Q = correlatedCovariance(4, rng, 0.05, 0.01);
  const Decorrelation d = decorrelate(Q);
  const double p = bootstrappedSuccessRate(d.D);
  const Eigen::MatrixXd Qz = d.Z.transpose() * Q * d.Z;
  const Eigen::MatrixXd C = Qz.llt().matrixL();
  std::normal_distribution<double> g(0.0, 1.0);
  int ok = 0;
  const int trials = 20000;
  for (int t = 0; t < trials; ++t) {
    Eigen::Vector4d e;
    for (int i = 0; i < 4; ++i) e(i) = g(rng);
    const Eigen::Vector4d zhat = C * e;  // truth z = 0
    // Bootstrapping from the last ambiguity (the order of Q_z = L^T D L).
    // Conditional estimate zb_k = zhat_k + sum_{i>k} L_ik (z_i - zb_i).
    Eigen::Vector4d z = Eigen::Vector4d::Zero(), zb = Eigen::Vector4d::Zero();
    bool good = true;
    for (int k = 3; k >= 0; --k) {
      zb(k) = zhat(k);
      for (int i = k + 1; i < 4; ++i) zb(k) += d.L(i, k) * (z(i) - zb(i));
      z(k) = std::round(zb(k));
      good = good && z(k) == 0.0;
    }
    ok += good;
  }
  const double sim = static_cast<double>(ok) / trials;
  EXPECT_NEAR(sim, p, 4.0 * std::sqrt(p * (1 - p) / trials) + 0.002) << "P " << p;
  EXPECT_GT(p, 0.5);
  EXPECT_LT(p, 0.999);
}

TEST(Lambda, PartialFixingDropsTheImpreciseAmbiguity) {
  // Four precise ambiguities near integers and one with a 0.5-cycle sigma: the full set fails the
  // success rate, the four pass; the fixed values are the integers the floats were made from.
  Eigen::MatrixXd Q = Eigen::MatrixXd::Identity(5, 5) * 0.002;
  Q(2, 2) = 0.25;
  Q(0, 1) = Q(1, 0) = 0.001;
  const Eigen::VectorXd ahat = (Eigen::VectorXd(5) << 3.02, -7.01, 4.4, 11.98, 0.03).finished();
  const PartialFix f = partialFix(ahat, Q, 3.0, 0.999);
  EXPECT_EQ(f.fixedIndices, (std::vector<int>{0, 1, 3, 4}));
  EXPECT_EQ(f.fixedValues, (Eigen::VectorXd(4) << 3, -7, 12, 0).finished());
  EXPECT_GE(f.ratio, 3.0);
  EXPECT_GE(f.successRate, 0.999);
  // With every sigma 0.45 cycle nothing passes.
  EXPECT_TRUE(partialFix(ahat, 100.0 * Q, 3.0, 0.999).fixedIndices.empty());
}

TEST(Lambda, RejectsABadCovariance) {
  Eigen::MatrixXd Q(2, 2);
  Q << 1.0, 2.0, 2.0, 1.0;
  EXPECT_THROW(lambdaSearch(Eigen::Vector2d(0.1, 0.2), Q), Error);
  EXPECT_THROW(lambdaSearch(Eigen::Vector3d(0.1, 0.2, 0.3), Eigen::MatrixXd::Identity(2, 2)), Error);
}

}  // namespace michi::estim
