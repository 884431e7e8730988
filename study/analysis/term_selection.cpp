#include "study/analysis/term_selection.hpp"

#include "study/analysis/coded.hpp"

namespace triaxcal::study::analysis {

namespace {

// Why a term is not estimable, in the user's terms.
std::string alias_reason(const Term& t, const Eigen::MatrixXd& c,
                         const std::vector<std::string>& names) {
  auto levels = [&](int i) { return distinct_levels(c.col(i)).size(); };
  if (c.rows() == 0) return "no samples";
  switch (t.kind) {
    case TermKind::intercept: return "no samples";
    case TermKind::linear:
      if (levels(t.i) < 2) return "factor " + label({TermKind::linear, t.i, -1}, names) + " has one level";
      break;
    case TermKind::square:
      if (levels(t.i) < 3)
        return "factor " + label({TermKind::linear, t.i, -1}, names) + " has only " +
               std::to_string(levels(t.i)) + " level(s): a square needs 3";
      break;
    case TermKind::interaction:
      if (levels(t.i) < 2 || levels(t.j) < 2) return "a factor of the pair has one level";
      return "the design does not vary the pair together (the interaction column is a "
             "combination of lower-order columns)";
  }
  return "aliased with terms already in the model";
}

}  // namespace

TermSelection select_estimable_terms(const Eigen::MatrixXd& c, const std::vector<Term>& candidates,
                                     const std::vector<std::string>& names, double tol) {
  TermSelection out;
  // Orthonormal basis of the kept columns, grown by Gram-Schmidt with one
  // re-orthogonalisation pass ("twice is enough", Giraud et al. 2005).
  Eigen::MatrixXd basis(c.rows(), 0);
  for (const Term& t : candidates) {
    const Eigen::MatrixXd col = model_matrix({t}, c);
    Eigen::VectorXd v = col.col(0);
    const double norm0 = v.norm();
    bool independent = norm0 > 0.0;
    if (independent) {
      for (int pass = 0; pass < 2; ++pass) v -= basis * (basis.transpose() * v);
      independent = v.norm() > tol * norm0;
    }
    if (!independent) {
      out.dropped.push_back({t, alias_reason(t, c, names)});
      continue;
    }
    basis.conservativeResize(Eigen::NoChange, basis.cols() + 1);
    basis.col(basis.cols() - 1) = v / v.norm();
    out.kept.push_back(t);
  }
  return out;
}

}  // namespace triaxcal::study::analysis
