#include "study/analysis/least_squares.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace triaxcal::study::analysis {
namespace {

// sqrt(W) X over one row sqrt(lambda_j) e_j per penalised column j.
Eigen::MatrixXd stacked_system(const Eigen::MatrixXd& X, const Eigen::VectorXd& root_weights,
                               const Eigen::VectorXd& ridge) {
  const Eigen::MatrixXd weighted = root_weights.asDiagonal() * X;
  Eigen::Index penalised = 0;
  for (Eigen::Index j = 0; j < ridge.size(); ++j) penalised += ridge[j] > 0.0;
  Eigen::MatrixXd system = Eigen::MatrixXd::Zero(X.rows() + penalised, X.cols());
  system.topRows(X.rows()) = weighted;
  Eigen::Index row = X.rows();
  for (Eigen::Index j = 0; j < ridge.size(); ++j) {
    if (!(ridge[j] > 0.0)) continue;
    const double lambda = ridge[j] * std::max(1.0, weighted.col(j).squaredNorm());
    system(row++, j) = std::sqrt(lambda);
  }
  return system;
}

// The right-hand side of the stacked system: sqrt(w_i) y_i, then zeros
// against the ridge rows.
template <typename Rhs>
Rhs stacked_rhs(const Rhs& y, const Eigen::VectorXd& root_weights, Eigen::Index system_rows) {
  if (y.rows() != root_weights.size())
    throw std::invalid_argument("LeastSquares::solve: " + std::to_string(y.rows()) + " values for " +
                                std::to_string(root_weights.size()) + " rows");
  Rhs rhs = Rhs::Zero(system_rows, y.cols());
  rhs.topRows(y.rows()) = root_weights.asDiagonal() * y;
  return rhs;
}

}  // namespace

LeastSquares::LeastSquares(const Eigen::MatrixXd& X, const LeastSquaresOptions& options) : rows_(X.rows()) {
  if (options.weights.size() != 0 && options.weights.size() != X.rows())
    throw std::invalid_argument("LeastSquares: weight count and rows of X differ");
  if (options.ridge.size() != 0 && options.ridge.size() != X.cols())
    throw std::invalid_argument("LeastSquares: ridge count and columns of X differ");
  root_weights_ = options.weights.size() == 0 ? Eigen::VectorXd::Ones(X.rows()).eval()
                                              : options.weights.cwiseSqrt().eval();
  system_ = stacked_system(X, root_weights_, options.ridge);
  qr_.compute(system_);
}

Eigen::VectorXd LeastSquares::solve(const Eigen::VectorXd& y) const {
  return qr_.solve(stacked_rhs(y, root_weights_, system_.rows()));
}

Eigen::MatrixXd LeastSquares::solve_columns(const Eigen::MatrixXd& Y) const {
  return qr_.solve(stacked_rhs(Y, root_weights_, system_.rows()));
}

Eigen::MatrixXd LeastSquares::r_inverse() const {
  const Eigen::Index p = system_.cols();
  const Eigen::MatrixXd R = qr_.matrixR().topLeftCorner(p, p).triangularView<Eigen::Upper>();
  return R.triangularView<Eigen::Upper>().solve(Eigen::MatrixXd::Identity(p, p));
}

Eigen::MatrixXd LeastSquares::unscaled_covariance() const {
  // X P = Q R gives (X^T X)^-1 = P R^-1 R^-T P^T.
  const Eigen::MatrixXd Rinv = r_inverse();
  return qr_.colsPermutation() * (Rinv * Rinv.transpose()) * qr_.colsPermutation().transpose();
}

Eigen::VectorXd LeastSquares::leverage() const {
  // h_ii = |x_i P R^-1|^2 over the observation rows only.
  const Eigen::MatrixXd observations = system_.topRows(rows_);
  const Eigen::MatrixXd XPRinv = (observations * qr_.colsPermutation()) * r_inverse();
  return XPRinv.rowwise().squaredNorm();
}

}  // namespace triaxcal::study::analysis
