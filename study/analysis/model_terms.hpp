#pragma once
// The terms of a second-order polynomial in coded variables c_1..c_k
// (docs/design.md section 7, the baseline response surface):
//   y = b_0 + sum_i b_i c_i + sum_{i<j} b_ij c_i c_j + sum_i b_ii c_i^2.
// A reduced model keeps a subset: linear (1, c_i), linear with the
// two-factor interactions (1, c_i, c_i c_j), or linear with the squares
// (1, c_i, c_i^2). The one polynomial basis of the response surfaces and
// of the calibration surrogate (calibration/surrogate.hpp).
#include <string>
#include <vector>

#include "study/analysis/eigen.hpp"

namespace triaxcal::study::analysis {

enum class ModelOrder { linear, linear_interactions, linear_squares, quadratic };
std::string to_string(ModelOrder order);

enum class TermKind { intercept, linear, interaction, square };

struct Term {
  TermKind kind = TermKind::intercept;
  int i = -1;  // factor index (linear, square, interaction)
  int j = -1;  // second factor index (interaction, i < j)

  // The term's value at a point in coded variables.
  double value(const Eigen::VectorXd& c) const;
  bool operator==(const Term&) const = default;
};

// "x1", "x2", ...: the name of factor i when a caller gives none.
std::string default_factor_name(int i);

// "1", "x1", "x1*x2", "x1^2" with factor names in place of x1, x2.
std::string label(const Term& t, const std::vector<std::string>& factor_names);

// The candidate terms of a model order for k factors, in hierarchical order:
// intercept, the k linear terms, the k(k-1)/2 interactions (i < j, by i then
// j), the k squares (each group only where the order has it). Terms are
// kept in this order when some are dropped, so that an aliased pair keeps
// the lower-order term.
std::vector<Term> model_terms(int k, ModelOrder order);

// One row of the model matrix: the terms' values at one coded point c (k values).
Eigen::RowVectorXd model_row(const std::vector<Term>& terms, const Eigen::VectorXd& c);

// The model matrix: one row per point of c (coded, n x k), one column per term.
Eigen::MatrixXd model_matrix(const std::vector<Term>& terms, const Eigen::MatrixXd& c);

}  // namespace triaxcal::study::analysis
