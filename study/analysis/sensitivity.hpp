#pragma once
// One-at-a-time sensitivity (docs/design.md section 1, step 3): the normalised
// sensitivity (elasticity) of a response y to a factor x at the base point,
//   S = d ln y / d ln x = (x0 / y0) dy/dx,
// the % change of y per % change of x, from the oat points next to the base.
// With neighbours x- < x0 < x+ (responses averaged over seeds):
//   log form, when x-, x0, x+ share a sign and so do y-, y0, y+:
//     central  S = (ln|y+| - ln|y-|) / (ln|x+| - ln|x-|)   (exact for a power law)
//     one-sided S = (ln|y+-| - ln|y0|) / (ln|x+-| - ln|x0|)
//   relative form, otherwise (a y crosses or touches zero):
//     central  S = ((y+ - y-) / y0) / ((x+ - x-) / x0), one-sided likewise
// S is NaN with a reason when y0 is ~0 (|y0| <= zero_tol * max |y| of the
// factor's points) or x0 is 0 (the elasticity is 0 there by definition;
// per_range below still ranks such a factor).
//   per_range = (dy/dx) (x_max - x_min) / |y0|: the relative change of y over
//   the factor's whole oat range, for factors whose base is at zero.
// Factors are ranked by |S|, NaN last.
#include <string>
#include <vector>

#include "study/analysis/eigen.hpp"

namespace triaxcal::study::analysis {

enum class DifferenceScheme { central, forward, backward, none };
std::string to_string(DifferenceScheme s);

struct OatSensitivity {
  int factor = 0;  // column index
  std::string name;
  double x0 = 0.0, y0 = 0.0;    // base point value and response (mean over seeds)
  double x_low = 0.0, y_low = 0.0;    // neighbour used below the base (NaN if none)
  double x_high = 0.0, y_high = 0.0;  // neighbour used above the base (NaN if none)
  DifferenceScheme scheme = DifferenceScheme::none;
  bool log_form = false;
  double S = 0.0;          // d ln y / d ln x
  double per_range = 0.0;  // see the header
  int rank = 0;            // 1 = largest |S|
  std::string reason;      // why S is NaN, or which form was used
};

struct OatOptions {
  double zero_tol = 1e-9;   // |y0| below this times max |y| counts as zero
  double match_tol = 1e-9;  // relative tolerance when matching a point to the base
};

// x: n x k natural units (replicates may repeat rows), y: n responses; base:
// the oat centre (k values). Points that differ from base in one factor only
// belong to that factor; others are ignored. Returned ranked.
std::vector<OatSensitivity> oat_sensitivity(const std::vector<std::string>& names,
                                            const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                                            const Eigen::VectorXd& base,
                                            const OatOptions& options = {});

}  // namespace triaxcal::study::analysis
