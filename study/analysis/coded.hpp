#pragma once
// Coded variables (docs/design.md section 7): each factor's [min, max] in natural
// units maps linearly onto [-1, 1],
//   c = (x - m) / h,   m = (max + min) / 2,   h = (max - min) / 2,
// so that surface coefficients of different factors share one scale and the
// intercept is the response at the centre of the design space.
#include <string>
#include <vector>

#include "study/analysis/eigen.hpp"

namespace triaxcal::study::analysis {

struct FactorRange {
  std::string name;  // the factor's key, e.g. "material.rolling_friction"
  double min = -1.0;  // natural units
  double max = 1.0;

  double centre() const { return 0.5 * (max + min); }
  double half_width() const { return 0.5 * (max - min); }
  // A factor with min == max carries no information: its coded value is 0.
  bool degenerate() const;
};

// c = (x - m) / h; 0 for a degenerate range.
double to_coded(double x, const FactorRange& r);
// x = m + h c.
double from_coded(double c, const FactorRange& r);

// Row-wise: x is n points x k factors, ranges has k entries.
Eigen::MatrixXd to_coded(const Eigen::MatrixXd& x, const std::vector<FactorRange>& ranges);
Eigen::MatrixXd from_coded(const Eigen::MatrixXd& c, const std::vector<FactorRange>& ranges);
Eigen::VectorXd to_coded_point(const Eigen::VectorXd& x, const std::vector<FactorRange>& ranges);

// The observed [min, max] of each column of x (names may be empty: then
// "x1", "x2", ...).
std::vector<FactorRange> ranges_from_samples(const Eigen::MatrixXd& x,
                                             const std::vector<std::string>& names);

// Distinct values of a column, ascending; values closer than
// tol * (max |value|, 1) count as one level.
std::vector<double> distinct_levels(const Eigen::VectorXd& column, double tol = 1e-9);

}  // namespace triaxcal::study::analysis
