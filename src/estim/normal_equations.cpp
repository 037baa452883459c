#include "estim/normal_equations.hpp"

#include <Eigen/Cholesky>
#include <fmt/format.h>

#include <cmath>

#include "core/error.hpp"

namespace michi::estim {

NormalEquations::NormalEquations(std::vector<std::string> parameterNames)
    : names_(std::move(parameterNames)),
      n_(Eigen::MatrixXd::Zero(size(), size())),
      b_(Eigen::VectorXd::Zero(size())) {}

void NormalEquations::add(const Eigen::Ref<const Eigen::RowVectorXd>& a, double l, double p) {
  if (a.size() != size()) throw Error("NormalEquations: design row of wrong length");
  n_.selfadjointView<Eigen::Upper>().rankUpdate(a.transpose(), p);
  b_.noalias() += (p * l) * a.transpose();
  lPl_ += p * l * l;
  ++observations_;
}

void NormalEquations::add(const Eigen::Ref<const Eigen::MatrixXd>& a,
                          const Eigen::Ref<const Eigen::VectorXd>& l,
                          const Eigen::Ref<const Eigen::MatrixXd>& p) {
  if (a.cols() != size() || a.rows() != l.size() || p.rows() != l.size() || p.cols() != l.size())
    throw Error("NormalEquations: design block of inconsistent size");
  const Eigen::MatrixXd atp = a.transpose() * p;
  n_.triangularView<Eigen::Upper>() += atp * a;
  b_.noalias() += atp * l;
  lPl_ += l.dot(p * l);
  observations_ += static_cast<std::size_t>(l.size());
}

void NormalEquations::constrain(Eigen::Index i, double value, double p) {
  n_(i, i) += p;
  b_(i) += p * value;
  lPl_ += p * value * value;
}

Solution NormalEquations::solve() const {
  const Eigen::MatrixXd full = n_.selfadjointView<Eigen::Upper>();
  // Scale to unit diagonal so that the condition of N does not depend on the units of the
  // parameters (metres next to nm/s^2).
  Eigen::VectorXd d = full.diagonal();
  for (Eigen::Index i = 0; i < size(); ++i)
    if (!(d(i) > 0.0))
      throw Error(fmt::format("normal equations singular: parameter '{}' has no observations",
                              names_[static_cast<std::size_t>(i)]));
  d = d.cwiseSqrt().cwiseInverse();
  const Eigen::MatrixXd scaled = d.asDiagonal() * full * d.asDiagonal();
  Eigen::LLT<Eigen::MatrixXd> llt(scaled);
  if (llt.info() != Eigen::Success)
    throw Error("normal equations not positive definite: parameters not separable by the data");
  Solution s;
  s.dx = d.asDiagonal() * llt.solve(d.asDiagonal() * b_);
  const Eigen::MatrixXd inv =
      d.asDiagonal() * llt.solve(Eigen::MatrixXd::Identity(size(), size())) * d.asDiagonal();
  s.vPv = std::max(0.0, lPl_ - s.dx.dot(b_));  // vPv = lPl - x^T n (Koch 1999, eq. 3.118)
  s.observations = observations_;
  s.parameters = static_cast<std::size_t>(size());
  const double dof = static_cast<double>(observations_) - static_cast<double>(size());
  s.sigma0 = dof > 0 ? std::sqrt(s.vPv / dof) : 0.0;
  s.covariance = s.sigma0 * s.sigma0 * inv;
  s.normalInverse = inv;
  s.sigma = s.covariance.diagonal().cwiseSqrt();
  return s;
}

}  // namespace michi::estim
