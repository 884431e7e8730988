#include "study/analysis/distributions.hpp"

#include <cmath>
#include <limits>

#include <boost/math/distributions/fisher_f.hpp>
#include <boost/math/distributions/students_t.hpp>

namespace triaxcal::study::analysis {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

double t_two_sided_p(double t, double dof) {
  if (!(dof > 0.0) || std::isnan(t)) return kNaN;
  if (std::isinf(t)) return 0.0;
  const boost::math::students_t dist(dof);
  return 2.0 * boost::math::cdf(boost::math::complement(dist, std::abs(t)));
}

double t_critical(double confidence, double dof) {
  if (!(dof > 0.0) || !(confidence > 0.0 && confidence < 1.0)) return kNaN;
  const boost::math::students_t dist(dof);
  return boost::math::quantile(boost::math::complement(dist, 0.5 * (1.0 - confidence)));
}

double f_upper_p(double f, double dof1, double dof2) {
  if (!(dof1 > 0.0) || !(dof2 > 0.0) || std::isnan(f)) return kNaN;
  if (std::isinf(f)) return f > 0 ? 0.0 : 1.0;
  if (f <= 0.0) return 1.0;
  const boost::math::fisher_f dist(dof1, dof2);
  return boost::math::cdf(boost::math::complement(dist, f));
}

}  // namespace triaxcal::study::analysis
