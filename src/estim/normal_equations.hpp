#pragma once
// Normal equations of a weighted least-squares problem, N x = n with N = A^T P A, n = A^T P l,
// accumulated observation by observation (or block by block), then solved by Cholesky. Dense:
// for the small problems (an orbit fit: 6 + ~10 parameters per satellite, a PPP epoch); the
// network POD's sparse system uses CHOLMOD behind the same accumulate/solve shape.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace michi::estim {

struct Solution {
  Eigen::VectorXd dx;          // the correction to the parameters
  Eigen::MatrixXd covariance;  // sigma0^2 N^-1 (a posteriori)
  Eigen::MatrixXd normalInverse;  // N^-1 itself (a priori unit weight)
  Eigen::VectorXd sigma;       // sqrt(diag(covariance))
  double sigma0 = 0.0;         // a posteriori unit weight std: sqrt(vPv / (obs - params))
  double vPv = 0.0;            // weighted sum of squared residuals after the correction
  std::size_t observations = 0;
  std::size_t parameters = 0;
};

class NormalEquations {
 public:
  explicit NormalEquations(std::vector<std::string> parameterNames);

  // One observation row: a (length = parameters), observed-minus-computed l, weight p.
  void add(const Eigen::Ref<const Eigen::RowVectorXd>& a, double l, double p = 1.0);
  // A block of rows sharing one weight matrix P (e.g. x,y,z of a position, uncorrelated: P diag).
  void add(const Eigen::Ref<const Eigen::MatrixXd>& a, const Eigen::Ref<const Eigen::VectorXd>& l,
           const Eigen::Ref<const Eigen::MatrixXd>& p);
  // A pseudo-observation x_i = value with weight p (a priori constraint).
  void constrain(Eigen::Index i, double value, double p);

  // Cholesky solution. Throws michi::Error naming the parameter when N is singular (e.g. a
  // parameter without observations).
  Solution solve() const;

  const Eigen::MatrixXd& matrix() const { return n_; }
  const Eigen::VectorXd& rightHandSide() const { return b_; }
  const std::vector<std::string>& names() const { return names_; }
  std::size_t observations() const { return observations_; }
  Eigen::Index size() const { return static_cast<Eigen::Index>(names_.size()); }

 private:
  std::vector<std::string> names_;
  Eigen::MatrixXd n_;
  Eigen::VectorXd b_;
  double lPl_ = 0.0;
  std::size_t observations_ = 0;
};

}  // namespace michi::estim
