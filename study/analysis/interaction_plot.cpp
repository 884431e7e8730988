#include "study/analysis/interaction_plot.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>


#include "study/analysis/coded.hpp"
#include "study/analysis/distributions.hpp"
#include "study/analysis/model_terms.hpp"

namespace triaxcal::study::analysis {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

int level_index(const std::vector<double>& levels, double v) {
  for (std::size_t i = 0; i < levels.size(); ++i)
    if (std::abs(levels[i] - v) <= 1e-9 * std::max(std::abs(v), 1.0)) return static_cast<int>(i);
  return -1;
}

}  // namespace

InteractionPlot interaction_plot(const Eigen::VectorXd& a_in, const Eigen::VectorXd& b_in,
                                 const Eigen::VectorXd& y_in, const std::string& name_a,
                                 const std::string& name_b) {
  if (a_in.size() != y_in.size() || b_in.size() != y_in.size())
    throw std::invalid_argument("interaction_plot: a, b and y differ in length");
  std::vector<Eigen::Index> used;
  for (Eigen::Index r = 0; r < y_in.size(); ++r)
    if (std::isfinite(y_in[r]) && std::isfinite(a_in[r]) && std::isfinite(b_in[r])) used.push_back(r);
  const auto n = static_cast<Eigen::Index>(used.size());
  Eigen::VectorXd a(n), b(n), y(n);
  for (Eigen::Index r = 0; r < n; ++r) {
    a[r] = a_in[used[r]];
    b[r] = b_in[used[r]];
    y[r] = y_in[used[r]];
  }

  InteractionPlot p;
  p.factor_a = name_a;
  p.factor_b = name_b;
  p.a_levels = distinct_levels(a);
  p.b_levels = distinct_levels(b);
  const auto na = static_cast<Eigen::Index>(p.a_levels.size());
  const auto nb = static_cast<Eigen::Index>(p.b_levels.size());
  std::vector<int> ia(n), ib(n);
  for (Eigen::Index r = 0; r < n; ++r) {
    ia[r] = level_index(p.a_levels, a[r]);
    ib[r] = level_index(p.b_levels, b[r]);
  }

  // Cell means and standard deviations.
  Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(nb, na), sq = sum;
  Eigen::MatrixXi count = Eigen::MatrixXi::Zero(nb, na);
  for (Eigen::Index r = 0; r < n; ++r) {
    sum(ib[r], ia[r]) += y[r];
    ++count(ib[r], ia[r]);
  }
  Eigen::MatrixXd mean = sum.cwiseQuotient(count.cast<double>());  // NaN (0/0) in empty cells
  for (Eigen::Index r = 0; r < n; ++r) sq(ib[r], ia[r]) += std::pow(y[r] - mean(ib[r], ia[r]), 2);
  p.complete = n > 0 && (count.array() > 0).all();

  Eigen::VectorXd av = Eigen::Map<const Eigen::VectorXd>(p.a_levels.data(), na);
  for (Eigen::Index bi = 0; bi < nb; ++bi) {
    InteractionCurve c;
    c.b_level = p.b_levels[bi];
    c.mean = mean.row(bi).transpose();
    c.count = count.row(bi).transpose();
    c.sd.resize(na);
    for (Eigen::Index ai = 0; ai < na; ++ai)
      c.sd[ai] = count(bi, ai) >= 2 ? std::sqrt(sq(bi, ai) / (count(bi, ai) - 1)) : kNaN;
    // Slope of the means against A over the filled cells.
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    int m = 0;
    for (Eigen::Index ai = 0; ai < na; ++ai)
      if (count(bi, ai) > 0) {
        sx += av[ai]; sy += c.mean[ai]; sxx += av[ai] * av[ai]; sxy += av[ai] * c.mean[ai]; ++m;
      }
    const double den = m * sxx - sx * sx;
    c.slope = m >= 2 && den > 0 ? (m * sxy - sx * sy) / den : kNaN;
    p.curves.push_back(c);
  }

  p.non_parallelism = p.interaction_f = p.interaction_p = kNaN;
  p.dof_interaction = static_cast<int>((na - 1) * (nb - 1));
  p.dof_error = static_cast<int>(n - na * nb);
  if (!p.complete) {
    p.note = "incomplete grid: some (A, B) cell has no sample";
    return p;
  }
  if (na < 2 || nb < 2) {
    p.note = "a factor has one level: no interaction to see";
    return p;
  }
  const double grand = mean.mean();
  const Eigen::VectorXd row = mean.rowwise().mean();  // per B level
  const Eigen::RowVectorXd col = mean.colwise().mean();  // per A level
  Eigen::MatrixXd gamma = mean;
  for (Eigen::Index bi = 0; bi < nb; ++bi)
    for (Eigen::Index ai = 0; ai < na; ++ai) gamma(bi, ai) = mean(bi, ai) - row[bi] - col[ai] + grand;
  const double total = (mean.array() - grand).square().sum();
  p.non_parallelism = total > 0.0 ? gamma.squaredNorm() / total : kNaN;
  if (!(total > 0.0)) p.note = "the response does not vary over the grid";

  if (p.dof_error <= 0) {
    if (p.note.empty()) p.note = "no replicates: no interaction test";
    return p;
  }
  // Additive model by least squares: intercept, A dummies, B dummies (first level as reference).
  Eigen::MatrixXd X = Eigen::MatrixXd::Zero(n, na + nb - 1);
  for (Eigen::Index r = 0; r < n; ++r) {
    X(r, 0) = 1.0;
    if (ia[r] > 0) X(r, ia[r]) = 1.0;
    if (ib[r] > 0) X(r, na - 1 + ib[r]) = 1.0;
  }
  const Eigen::VectorXd coef = X.colPivHouseholderQr().solve(y);
  const double sse_add = (y - X * coef).squaredNorm();
  const double sse_cell = sq.sum();
  const double ss_int = std::max(sse_add - sse_cell, 0.0);
  if (sse_cell > 0.0) {
    p.interaction_f = (ss_int / p.dof_interaction) / (sse_cell / p.dof_error);
    p.interaction_p = f_upper_p(p.interaction_f, p.dof_interaction, p.dof_error);
  } else if (ss_int > 0.0) {
    p.interaction_f = std::numeric_limits<double>::infinity();
    p.interaction_p = 0.0;
  }
  return p;
}

InteractionPlot interaction_plot(const Samples& s, int i, int j, const Eigen::VectorXd& base,
                                 double tol) {
  const Eigen::Index k = s.x.cols();
  if (i < 0 || j < 0 || i >= k || j >= k || i == j || base.size() != k)
    throw std::invalid_argument("interaction_plot: bad factor indices or base size");
  std::vector<Eigen::Index> rows;
  for (Eigen::Index r = 0; r < s.x.rows(); ++r) {
    bool on = true;
    for (Eigen::Index c = 0; c < k && on; ++c)
      if (c != i && c != j)
        on = std::abs(s.x(r, c) - base[c]) <= tol * std::max(std::abs(base[c]), 1e-300) ||
             s.x(r, c) == base[c];
    if (on) rows.push_back(r);
  }
  Eigen::VectorXd a(rows.size()), b(rows.size()), y(rows.size());
  for (std::size_t r = 0; r < rows.size(); ++r) {
    a[r] = s.x(rows[r], i);
    b[r] = s.x(rows[r], j);
    y[r] = s.y[rows[r]];
  }
  auto name = [&](int f) {
    return s.factor_names.empty() ? default_factor_name(f) : s.factor_names[f];
  };
  return interaction_plot(a, b, y, name(i), name(j));
}

}  // namespace triaxcal::study::analysis
