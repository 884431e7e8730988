#include "study/analysis/sobol.hpp"

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

namespace triaxcal::study::analysis {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Uniform on [0, 1) from the top 53 bits: the same stream on every platform
// (std::uniform_real_distribution's algorithm is implementation-defined).
double unit(std::mt19937_64& g) { return static_cast<double>(g() >> 11) * 0x1.0p-53; }

// The model evaluations of one estimation, row r of each matrix.
struct Evaluations {
  Eigen::VectorXd fA, fB;
  Eigen::MatrixXd fAB;  // N x k: f(A_B^i)
  Eigen::MatrixXd fBA;  // N x k: f(B_A^i), empty without second order
};

struct Estimate {
  Eigen::VectorXd S, ST;
  Eigen::MatrixXd S2;
  double V = 0.0;
};

// The estimators of the header over the rows `rows` (all rows, or a bootstrap resample).
Estimate estimate(const Evaluations& e, const std::vector<long>& rows) {
  const auto k = e.fAB.cols();
  const auto n = static_cast<double>(rows.size());
  Estimate out;
  double s1 = 0.0, s2 = 0.0;
  for (long r : rows) {
    s1 += e.fA[r] + e.fB[r];
    s2 += e.fA[r] * e.fA[r] + e.fB[r] * e.fB[r];
  }
  const double m = s1 / (2.0 * n);
  out.V = s2 / (2.0 * n) - m * m;
  out.S = Eigen::VectorXd::Zero(k);
  out.ST = Eigen::VectorXd::Zero(k);
  for (long r : rows)
    for (Eigen::Index i = 0; i < k; ++i) {
      out.S[i] += e.fB[r] * (e.fAB(r, i) - e.fA[r]);
      out.ST[i] += 0.5 * std::pow(e.fA[r] - e.fAB(r, i), 2);
    }
  out.S /= n * out.V;
  out.ST /= n * out.V;
  if (e.fBA.size() == 0) return out;
  out.S2 = Eigen::MatrixXd::Constant(k, k, kNaN);
  for (Eigen::Index i = 0; i < k; ++i)
    for (Eigen::Index j = i + 1; j < k; ++j) {
      double vc = 0.0;
      for (long r : rows) vc += e.fBA(r, i) * e.fAB(r, j) - e.fA[r] * e.fB[r];
      out.S2(i, j) = out.S2(j, i) = vc / (n * out.V) - out.S[i] - out.S[j];
    }
  return out;
}

}  // namespace

SobolIndices sobol_indices_mc(const CodedFunction& f, int k, const SobolOptions& options) {
  if (k < 1) throw std::invalid_argument("sobol_indices_mc: need at least one input");
  if (options.n < 2) throw std::invalid_argument("sobol_indices_mc: need n >= 2");
  const long n = options.n;
  std::mt19937_64 gen(options.seed);
  Eigen::MatrixXd A(n, k), B(n, k);
  for (long r = 0; r < n; ++r)
    for (int i = 0; i < k; ++i) A(r, i) = 2.0 * unit(gen) - 1.0;
  for (long r = 0; r < n; ++r)
    for (int i = 0; i < k; ++i) B(r, i) = 2.0 * unit(gen) - 1.0;

  Evaluations e;
  e.fA.resize(n);
  e.fB.resize(n);
  e.fAB.resize(n, k);
  if (options.second_order) e.fBA.resize(n, k);
  for (long r = 0; r < n; ++r) {
    const Eigen::VectorXd a = A.row(r).transpose(), b = B.row(r).transpose();
    e.fA[r] = f(a);
    e.fB[r] = f(b);
    for (int i = 0; i < k; ++i) {
      Eigen::VectorXd ab = a;
      ab[i] = b[i];
      e.fAB(r, i) = f(ab);
      if (options.second_order) {
        Eigen::VectorXd ba = b;
        ba[i] = a[i];
        e.fBA(r, i) = f(ba);
      }
    }
  }
  // Centre every value by one constant (see the header).
  const double centre = 0.5 * (e.fA.mean() + e.fB.mean());
  e.fA.array() -= centre;
  e.fB.array() -= centre;
  e.fAB.array() -= centre;
  if (options.second_order) e.fBA.array() -= centre;

  SobolIndices out;
  out.k = k;
  out.n_base = n;
  out.n_evaluations = n * (options.second_order ? 2L * k + 2 : k + 2L);
  out.n_bootstrap = options.bootstrap;
  std::vector<long> all(n);
  for (long r = 0; r < n; ++r) all[r] = r;
  const Estimate full = estimate(e, all);
  out.mean = centre;
  out.variance = full.V;
  out.first_order = full.S;
  out.total = full.ST;
  out.second_order = full.S2;
  if (!(full.V > 0.0)) out.note = "the function does not vary over the cube: indices undefined";

  // Bootstrap standard errors: resample rows, recompute, take the spread.
  Eigen::VectorXd sum_s = Eigen::VectorXd::Zero(k), sq_s = sum_s, sum_t = sum_s, sq_t = sum_s;
  Eigen::MatrixXd sum_2 = Eigen::MatrixXd::Zero(k, k), sq_2 = sum_2;
  std::mt19937_64 boot(options.seed ^ 0x9e3779b97f4a7c15ULL);
  std::vector<long> rows(n);
  for (int b = 0; b < options.bootstrap; ++b) {
    for (long r = 0; r < n; ++r)
      rows[r] = std::min(n - 1, static_cast<long>(unit(boot) * static_cast<double>(n)));
    const Estimate est = estimate(e, rows);
    sum_s += est.S;
    sq_s += est.S.cwiseAbs2();
    sum_t += est.ST;
    sq_t += est.ST.cwiseAbs2();
    if (options.second_order) {
      const Eigen::MatrixXd s2 = est.S2.unaryExpr([](double v) { return std::isnan(v) ? 0.0 : v; });
      sum_2 += s2;
      sq_2 += s2.cwiseAbs2();
    }
  }
  const double nb = options.bootstrap;
  auto sd = [nb](const auto& sum, const auto& sq) {
    return ((sq - sum.cwiseAbs2() / nb) / (nb - 1.0)).cwiseMax(0.0).cwiseSqrt().eval();
  };
  if (options.bootstrap >= 2) {
    out.first_order_se = sd(sum_s, sq_s);
    out.total_se = sd(sum_t, sq_t);
    if (options.second_order) {
      out.second_order_se = sd(sum_2, sq_2);
      out.second_order_se.diagonal().setConstant(kNaN);
    }
  } else {
    out.first_order_se = out.total_se = Eigen::VectorXd::Constant(k, kNaN);
    if (options.second_order) out.second_order_se = Eigen::MatrixXd::Constant(k, k, kNaN);
  }
  return out;
}

SobolIndices sobol_indices_mc(const ResponseSurface& s, const SobolOptions& options) {
  return sobol_indices_mc([&s](const Eigen::VectorXd& c) { return s.predict_coded(c); }, s.k(),
                          options);
}

SobolIndices sobol_indices_exact(const QuadraticForm& q) {
  const auto k = q.g.size();
  SobolIndices out;
  out.k = static_cast<int>(k);
  out.exact = true;
  Eigen::VectorXd Vi(k);
  Eigen::MatrixXd Vij = Eigen::MatrixXd::Zero(k, k);
  out.mean = q.b0;
  for (Eigen::Index i = 0; i < k; ++i) {
    out.mean += q.A(i, i) / 3.0;
    Vi[i] = q.g[i] * q.g[i] / 3.0 + 4.0 * q.A(i, i) * q.A(i, i) / 45.0;
    for (Eigen::Index j = 0; j < k; ++j)
      if (j != i) Vij(i, j) = std::pow(2.0 * q.A(i, j), 2) / 9.0;  // b_ij = 2 A_ij
  }
  out.variance = Vi.sum() + 0.5 * Vij.sum();
  const double V = out.variance;
  if (!(V > 0.0)) out.note = "the surface is flat: indices undefined";
  out.first_order = Vi / V;
  out.total = (Vi + Vij.rowwise().sum()) / V;
  out.second_order = Vij / V;
  out.second_order.diagonal().setConstant(kNaN);
  out.first_order_se = out.total_se = Eigen::VectorXd::Zero(k);
  out.second_order_se = Eigen::MatrixXd::Zero(k, k);
  return out;
}

SobolIndices sobol_indices_exact(const ResponseSurface& s) { return sobol_indices_exact(quadratic_form(s)); }

}  // namespace triaxcal::study::analysis
