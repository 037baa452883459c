#pragma once
// Integer least squares for carrier-phase ambiguities: the LAMBDA method (Teunissen 1995),
// in the modified form of Chang, Yang & Zhou (2005, "MLAMBDA", J. Geodesy 79:552-565):
//   1. Q = L^T D L (L unit lower triangular, D diagonal: the conditional variances);
//   2. decorrelation: integer Gauss transformations and permutations (Z unimodular,
//      z = Z^T a, Q_z = Z^T Q Z) until |L_ij| <= 1/2 and D_j + L_{j+1,j}^2 D_{j+1} >= D_{j+1};
//   3. search: Schnorr-Euchner enumeration of the ellipsoid (z - zhat)^T Q_z^-1 (z - zhat) with
//      a shrinking bound, keeping the best `candidates` vectors;
//   4. back to a = Z^-T z.
// Validation: the ratio test (second best / best squared norm, Euler & Schaffrin 1991) and the
// bootstrapped success rate P = prod_i (2 Phi(1 / (2 sqrt(D_i))) - 1) of the decorrelated
// ambiguities (Teunissen 1998), a lower bound of the integer least-squares success rate.
#include <Eigen/Core>

#include <vector>

namespace michi::estim {

struct IntegerSolution {
  std::vector<Eigen::VectorXd> candidates;  // integer vectors (as doubles), best first
  std::vector<double> squaredNorms;         // (a - ahat)^T Q^-1 (a - ahat), ascending
  double ratio = 0.0;                       // squaredNorms[1] / squaredNorms[0] (inf if 0)
  double successRate = 0.0;                 // bootstrapped, of the decorrelated problem
};

// The decorrelated problem: Z (n x n, integer, unimodular), L, D of Q_z = L^T D L.
struct Decorrelation {
  Eigen::MatrixXd Z, L;
  Eigen::VectorXd D;
};

// Q = L^T D L (Q symmetric positive definite; throws Error otherwise).
void ltdl(const Eigen::MatrixXd& Q, Eigen::MatrixXd& L, Eigen::VectorXd& D);

// Steps 1-2.
Decorrelation decorrelate(const Eigen::MatrixXd& Q);

// prod_i (2 Phi(1 / (2 sqrt(D_i))) - 1).
double bootstrappedSuccessRate(const Eigen::VectorXd& D);

// Steps 1-4: the `candidates` best integer vectors of ahat with covariance Q (n >= 1).
IntegerSolution lambdaSearch(const Eigen::VectorXd& ahat, const Eigen::MatrixXd& Q,
                             int candidates = 2);

// Partial ambiguity resolution: the largest subset of ahat that passes both tests. The
// ambiguities are dropped one at a time, the one with the largest variance first, until the
// bootstrapped success rate of the rest is >= minSuccessRate and its ratio >= minRatio.
struct PartialFix {
  std::vector<int> fixedIndices;   // into ahat, ascending
  Eigen::VectorXd fixedValues;     // integers, in the order of fixedIndices
  double ratio = 0.0, successRate = 0.0;
};
PartialFix partialFix(const Eigen::VectorXd& ahat, const Eigen::MatrixXd& Q, double minRatio,
                      double minSuccessRate);

}  // namespace michi::estim
