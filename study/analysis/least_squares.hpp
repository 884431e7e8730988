#pragma once
// Linear least squares: the one solver of the response surfaces
// (response_surface.cpp) and of the calibration surrogate
// (calibration/surrogate.cpp).
//
//   B = argmin  sum_i w_i |y_i - x_i B|^2  +  sum_j lambda_j |B_j|^2
//
// by column-pivoted Householder QR of the rows sqrt(w_i) x_i stacked over
// the ridge rows sqrt(lambda_j) e_j, never through the normal equations
// X^T W X, whose condition number is the square of X's. Without weights or
// a ridge this is the ordinary fit b = P R^-1 Q^T y of X P = Q R.
#include "study/analysis/eigen.hpp"

namespace triaxcal::study::analysis {

struct LeastSquaresOptions {
  // Per row of X, positive; empty: every row weighs 1.
  Eigen::VectorXd weights;
  // Per column of X, relative: lambda_j = ridge_j max(1, sum_i w_i x_ij^2),
  // so that a small ridge is negligible against a column's own weight yet
  // keeps nearly collinear columns from blowing up the fit; 0 leaves a
  // column unpenalised. Empty: no ridge.
  Eigen::VectorXd ridge;
};

class LeastSquares {
 public:
  // X: one row per observation, one column per coefficient. Throws
  // std::invalid_argument when the options' sizes do not match X.
  explicit LeastSquares(const Eigen::MatrixXd& X, const LeastSquaresOptions& options = {});

  // The coefficients for y (one value per row of X).
  [[nodiscard]] Eigen::VectorXd solve(const Eigen::VectorXd& y) const;
  // The coefficients for each column of Y at once, one column each.
  [[nodiscard]] Eigen::MatrixXd solve_columns(const Eigen::MatrixXd& Y) const;

  // (X^T W X + Lambda)^-1: the coefficients' covariance for a unit error
  // variance. X (with the ridge rows) must have full column rank.
  [[nodiscard]] Eigen::MatrixXd unscaled_covariance() const;

  // The hat matrix's diagonal, one value per row of X:
  // h_ii = w_i x_i (X^T W X + Lambda)^-1 x_i^T. Full column rank as above.
  [[nodiscard]] Eigen::VectorXd leverage() const;

 private:
  // R^-1 of the QR's leading p x p triangle.
  [[nodiscard]] Eigen::MatrixXd r_inverse() const;

  Eigen::Index rows_ = 0;        // observations (rows of X)
  Eigen::VectorXd root_weights_;  // sqrt(w_i), per row of X
  Eigen::MatrixXd system_;       // sqrt(W) X over the ridge rows
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr_;
};

}  // namespace triaxcal::study::analysis
