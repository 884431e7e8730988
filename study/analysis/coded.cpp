#include "study/analysis/coded.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "study/analysis/model_terms.hpp"

namespace triaxcal::study::analysis {

bool FactorRange::degenerate() const {
  const double scale = std::max({std::abs(min), std::abs(max), 1e-300});
  return !(max - min > 1e-12 * scale);
}

double to_coded(double x, const FactorRange& r) {
  if (r.degenerate()) return 0.0;
  return (x - r.centre()) / r.half_width();
}

double from_coded(double c, const FactorRange& r) { return r.centre() + r.half_width() * c; }

Eigen::MatrixXd to_coded(const Eigen::MatrixXd& x, const std::vector<FactorRange>& ranges) {
  if (static_cast<std::size_t>(x.cols()) != ranges.size())
    throw std::invalid_argument("to_coded: x has " + std::to_string(x.cols()) + " columns but " +
                                std::to_string(ranges.size()) + " ranges");
  Eigen::MatrixXd c(x.rows(), x.cols());
  for (Eigen::Index j = 0; j < x.cols(); ++j)
    for (Eigen::Index i = 0; i < x.rows(); ++i) c(i, j) = to_coded(x(i, j), ranges[j]);
  return c;
}

Eigen::MatrixXd from_coded(const Eigen::MatrixXd& c, const std::vector<FactorRange>& ranges) {
  if (static_cast<std::size_t>(c.cols()) != ranges.size())
    throw std::invalid_argument("from_coded: column count and range count differ");
  Eigen::MatrixXd x(c.rows(), c.cols());
  for (Eigen::Index j = 0; j < c.cols(); ++j)
    for (Eigen::Index i = 0; i < c.rows(); ++i) x(i, j) = from_coded(c(i, j), ranges[j]);
  return x;
}

Eigen::VectorXd to_coded_point(const Eigen::VectorXd& x, const std::vector<FactorRange>& ranges) {
  return to_coded(Eigen::MatrixXd(x.transpose()), ranges).row(0).transpose();
}

std::vector<FactorRange> ranges_from_samples(const Eigen::MatrixXd& x,
                                             const std::vector<std::string>& names) {
  if (!names.empty() && names.size() != static_cast<std::size_t>(x.cols()))
    throw std::invalid_argument("ranges_from_samples: name count and column count differ");
  std::vector<FactorRange> out(x.cols());
  for (Eigen::Index j = 0; j < x.cols(); ++j) {
    out[j].name = names.empty() ? default_factor_name(static_cast<int>(j)) : names[j];
    if (x.rows() == 0) continue;
    out[j].min = x.col(j).minCoeff();
    out[j].max = x.col(j).maxCoeff();
  }
  return out;
}

std::vector<double> distinct_levels(const Eigen::VectorXd& column, double tol) {
  std::vector<double> v(column.data(), column.data() + column.size());
  std::sort(v.begin(), v.end());
  std::vector<double> out;
  for (double a : v) {
    if (!out.empty() && std::abs(a - out.back()) <= tol * std::max(std::abs(a), 1.0)) continue;
    out.push_back(a);
  }
  return out;
}

}  // namespace triaxcal::study::analysis
