#pragma once
// Which terms of a model a design can estimate. A term is kept when its
// column of the model matrix is not (numerically) a linear combination of
// the columns already kept, taken in hierarchical order (model_terms): the
// kept columns then have full rank and a least-squares fit is unique.
// This is how a design's information is read off its own matrix: in a
// one-at-a-time design every c_i c_j column is a combination of 1, c_i, c_j
// (zero, or +-c_i +-c_j -+1 when the base is at a bound), so no interaction
// survives; a factor with two levels has c_i^2 = a + b c_i, so its square is
// dropped.
#include <string>
#include <vector>

#include "study/analysis/eigen.hpp"

#include "study/analysis/model_terms.hpp"

namespace triaxcal::study::analysis {

struct DroppedTerm {
  Term term;
  std::string reason;  // one line, e.g. "aliased: factor has only 2 levels"
};

struct TermSelection {
  std::vector<Term> kept;        // full column rank, hierarchical order
  std::vector<DroppedTerm> dropped;
};

// c: coded points (n x k). A column is aliased when its residual after
// projection on the kept columns is at most tol times its own norm.
TermSelection select_estimable_terms(const Eigen::MatrixXd& c, const std::vector<Term>& candidates,
                                     const std::vector<std::string>& factor_names,
                                     double tol = 1e-8);

}  // namespace triaxcal::study::analysis
