#include "study/analysis/sensitivity.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

#include "study/analysis/model_terms.hpp"

namespace triaxcal::study::analysis {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool same(double a, double b, double tol) {
  return std::abs(a - b) <= tol * std::max({std::abs(a), std::abs(b), 1e-300}) || a == b;
}

bool same_sign_nonzero(std::initializer_list<double> v) {
  bool pos = true, neg = true;
  for (double a : v) {
    if (std::isnan(a)) continue;
    pos = pos && a > 0.0;
    neg = neg && a < 0.0;
  }
  return pos || neg;
}

}  // namespace

std::string to_string(DifferenceScheme s) {
  switch (s) {
    case DifferenceScheme::central: return "central";
    case DifferenceScheme::forward: return "forward";
    case DifferenceScheme::backward: return "backward";
    case DifferenceScheme::none: return "none";
  }
  return "?";
}

std::vector<OatSensitivity> oat_sensitivity(const std::vector<std::string>& names,
                                            const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                                            const Eigen::VectorXd& base, const OatOptions& options) {
  const Eigen::Index k = x.cols();
  if (y.size() != x.rows() || base.size() != k || (!names.empty() && names.size() != std::size_t(k)))
    throw std::invalid_argument("oat_sensitivity: x, y, base and names differ in size");

  // Which factor each sample varies: -1 the base point, -2 none (differs in
  // two or more factors, or a failed run).
  std::vector<int> varies(x.rows(), -2);
  for (Eigen::Index r = 0; r < x.rows(); ++r) {
    if (!std::isfinite(y[r])) continue;
    int which = -1, count = 0;
    for (Eigen::Index j = 0; j < k; ++j)
      if (!same(x(r, j), base[j], options.match_tol)) {
        which = static_cast<int>(j);
        ++count;
      }
    if (count <= 1) varies[r] = which;
  }
  double y0_sum = 0.0;
  int y0_n = 0;
  for (Eigen::Index r = 0; r < x.rows(); ++r)
    if (varies[r] == -1) {
      y0_sum += y[r];
      ++y0_n;
    }
  const double y0 = y0_n ? y0_sum / y0_n : kNaN;

  std::vector<OatSensitivity> out;
  for (Eigen::Index j = 0; j < k; ++j) {
    OatSensitivity s;
    s.factor = static_cast<int>(j);
    s.name = names.empty() ? default_factor_name(static_cast<int>(j)) : names[j];
    s.x0 = base[j];
    s.y0 = y0;
    s.x_low = s.y_low = s.x_high = s.y_high = kNaN;
    s.S = s.per_range = kNaN;

    // Mean response per level of this factor (the base included).
    std::map<double, std::pair<double, int>> level;  // x -> (sum y, count)
    for (Eigen::Index r = 0; r < x.rows(); ++r)
      if (varies[r] == static_cast<int>(j)) {
        auto& l = level[x(r, j)];
        l.first += y[r];
        ++l.second;
      }
    double ymax = std::abs(y0);
    for (const auto& [xv, l] : level) ymax = std::max(ymax, std::abs(l.first / l.second));
    double xmin = s.x0, xmax = s.x0;
    for (const auto& [xv, l] : level) {
      const double ym = l.first / l.second;
      xmin = std::min(xmin, xv);
      xmax = std::max(xmax, xv);
      if (xv < s.x0 && (std::isnan(s.x_low) || xv > s.x_low)) { s.x_low = xv; s.y_low = ym; }
      if (xv > s.x0 && (std::isnan(s.x_high) || xv < s.x_high)) { s.x_high = xv; s.y_high = ym; }
    }
    const bool lo = !std::isnan(s.x_low), hi = !std::isnan(s.x_high);
    s.scheme = lo && hi ? DifferenceScheme::central
               : hi     ? DifferenceScheme::forward
               : lo     ? DifferenceScheme::backward
                        : DifferenceScheme::none;
    // The two points of the difference.
    const double xa = lo ? s.x_low : s.x0, ya = lo ? s.y_low : y0;
    const double xb = hi ? s.x_high : s.x0, yb = hi ? s.y_high : y0;

    if (std::isnan(y0)) {
      s.reason = "no run at the base point";
    } else if (s.scheme == DifferenceScheme::none) {
      s.reason = "no oat point varies this factor";
    } else if (std::abs(y0) <= options.zero_tol * ymax || y0 == 0.0) {
      s.reason = "base response is ~0: relative change undefined";
    } else {
      const double slope = (yb - ya) / (xb - xa);
      s.per_range = slope * (xmax - xmin) / std::abs(y0);
      if (s.x0 == 0.0) {
        s.reason = "base value is 0: elasticity 0 by definition, see per_range";
      } else if (same_sign_nonzero({xa, s.x0, xb}) && same_sign_nonzero({ya, y0, yb})) {
        s.log_form = true;
        s.S = (std::log(std::abs(yb)) - std::log(std::abs(ya))) /
              (std::log(std::abs(xb)) - std::log(std::abs(xa)));
        s.reason = to_string(s.scheme) + " difference of ln y over ln x";
      } else {
        s.S = slope * s.x0 / y0;
        s.reason = to_string(s.scheme) + " difference of relative changes (a value crosses 0)";
      }
    }
    out.push_back(s);
  }

  std::stable_sort(out.begin(), out.end(), [](const OatSensitivity& a, const OatSensitivity& b) {
    if (std::isnan(a.S) != std::isnan(b.S)) return std::isnan(b.S);
    return std::abs(a.S) > std::abs(b.S);
  });
  for (std::size_t r = 0; r < out.size(); ++r) out[r].rank = static_cast<int>(r + 1);
  return out;
}

}  // namespace triaxcal::study::analysis
