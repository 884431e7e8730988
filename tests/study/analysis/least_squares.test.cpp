#include "study/analysis/least_squares.hpp"

#include <catch2/catch.hpp>
#include <stdexcept>

#include "study/analysis/model_terms.hpp"
#include "tests/study/analysis/synthetic.hpp"

using namespace triaxcal::study::analysis;
using testing::coded_grid;
using testing::Normal;

namespace {

// The full quadratic model matrix of a 3 x 3 grid in two coded factors.
Eigen::MatrixXd quadratic_grid() { return model_matrix(model_terms(2, ModelOrder::quadratic), coded_grid(2, {-1, 0, 1})); }

Eigen::VectorXd noisy(const Eigen::MatrixXd& X, const Eigen::VectorXd& b, std::uint64_t seed) {
  Normal noise(seed);
  Eigen::VectorXd y = X * b;
  for (Eigen::Index i = 0; i < y.size(); ++i) y[i] += 0.3 * noise();
  return y;
}

const Eigen::VectorXd kTruth = (Eigen::VectorXd(6) << 30.0, 4.0, 2.0, 1.5, -1.0, 0.5).finished();

}  // namespace

TEST_CASE("least squares: ordinary fit, covariance and leverage agree with the normal equations", "[analysis]") {
  const Eigen::MatrixXd X = quadratic_grid();
  const LeastSquares fit(X);
  CHECK((fit.solve(Eigen::VectorXd(X * kTruth)) - kTruth).cwiseAbs().maxCoeff() < 1e-12);

  const Eigen::VectorXd y = noisy(X, kTruth, 5);
  const Eigen::MatrixXd XtX = X.transpose() * X;
  const Eigen::VectorXd normal_b = XtX.fullPivLu().solve(X.transpose() * y);
  CHECK((fit.solve(y) - normal_b).cwiseAbs().maxCoeff() < 1e-10);
  CHECK((fit.unscaled_covariance() - XtX.inverse()).cwiseAbs().maxCoeff() < 1e-12);
  const Eigen::MatrixXd hat = X * XtX.inverse() * X.transpose();
  CHECK((fit.leverage() - hat.diagonal()).cwiseAbs().maxCoeff() < 1e-12);
  CHECK(fit.leverage().sum() == Approx(6.0).epsilon(1e-12));  // trace of the hat matrix: p
}

TEST_CASE("least squares: an integer weight counts a row that many times", "[analysis]") {
  const Eigen::MatrixXd X = quadratic_grid();
  const Eigen::VectorXd y = noisy(X, kTruth, 9);
  // Row 4 weighted 3 against the same row written three times.
  LeastSquaresOptions weighted;
  weighted.weights = Eigen::VectorXd::Ones(X.rows());
  weighted.weights[4] = 3.0;
  Eigen::MatrixXd X3(X.rows() + 2, X.cols());
  Eigen::VectorXd y3(X.rows() + 2);
  X3 << X, X.row(4), X.row(4);
  y3 << y, y[4], y[4];
  const Eigen::VectorXd by_weight = LeastSquares(X, weighted).solve(y);
  const Eigen::VectorXd by_copies = LeastSquares(X3).solve(y3);
  CHECK((by_weight - by_copies).cwiseAbs().maxCoeff() < 1e-10);
  CHECK((by_weight - LeastSquares(X).solve(y)).cwiseAbs().maxCoeff() > 1e-6);  // the weight does act
}

TEST_CASE("least squares: a relative ridge solves the penalised normal equations, many right-hand sides at once",
          "[analysis]") {
  const Eigen::MatrixXd X = quadratic_grid();
  LeastSquaresOptions options;
  options.weights = Eigen::VectorXd::LinSpaced(X.rows(), 0.5, 2.0);
  options.ridge = Eigen::VectorXd::Constant(X.cols(), 0.05);
  options.ridge[0] = 0.0;  // the intercept unpenalised
  Eigen::MatrixXd Y(X.rows(), 2);
  Y << noisy(X, kTruth, 1), noisy(X, -kTruth, 2);
  const Eigen::MatrixXd B = LeastSquares(X, options).solve_columns(Y);

  const Eigen::MatrixXd W = options.weights.asDiagonal();
  Eigen::MatrixXd A = X.transpose() * W * X;
  Eigen::VectorXd lambda = Eigen::VectorXd::Zero(X.cols());
  for (Eigen::Index j = 1; j < X.cols(); ++j) lambda[j] = 0.05 * std::max(1.0, A(j, j));
  A += Eigen::MatrixXd(lambda.asDiagonal());
  const Eigen::MatrixXd expected = A.fullPivLu().solve(X.transpose() * W * Y);
  CHECK((B - expected).cwiseAbs().maxCoeff() < 1e-10);
  // The ridge shrinks the penalty sum_j lambda_j b_j^2 below that of the unpenalised fit.
  const Eigen::MatrixXd plain = LeastSquares(X, {options.weights, {}}).solve_columns(Y);
  for (Eigen::Index c = 0; c < Y.cols(); ++c)
    CHECK(lambda.dot(B.col(c).cwiseAbs2()) < lambda.dot(plain.col(c).cwiseAbs2()));
}

TEST_CASE("least squares refuses options and right-hand sides of the wrong size", "[analysis]") {
  const Eigen::MatrixXd X = quadratic_grid();
  CHECK_THROWS_AS(LeastSquares(X, {Eigen::VectorXd::Ones(3), {}}), std::invalid_argument);
  CHECK_THROWS_AS(LeastSquares(X, {{}, Eigen::VectorXd::Ones(2)}), std::invalid_argument);
  CHECK_THROWS_AS(LeastSquares(X).solve(Eigen::VectorXd(Eigen::VectorXd::Ones(4))), std::invalid_argument);
}
