#include "study/analysis/model_terms.hpp"

#include <fmt/format.h>

namespace triaxcal::study::analysis {

std::string default_factor_name(int i) { return fmt::format("x{}", i + 1); }

std::string to_string(ModelOrder order) {
  switch (order) {
    case ModelOrder::linear: return "linear";
    case ModelOrder::linear_interactions: return "linear+interactions";
    case ModelOrder::linear_squares: return "linear+squares";
    case ModelOrder::quadratic: return "quadratic";
  }
  return "?";
}

double Term::value(const Eigen::VectorXd& c) const {
  switch (kind) {
    case TermKind::intercept: return 1.0;
    case TermKind::linear: return c[i];
    case TermKind::interaction: return c[i] * c[j];
    case TermKind::square: return c[i] * c[i];
  }
  return 0.0;
}

std::string label(const Term& t, const std::vector<std::string>& names) {
  auto name = [&](int i) {
    return i >= 0 && static_cast<std::size_t>(i) < names.size() && !names[i].empty()
               ? names[i]
               : default_factor_name(i);
  };
  switch (t.kind) {
    case TermKind::intercept: return "1";
    case TermKind::linear: return name(t.i);
    case TermKind::interaction: return name(t.i) + "*" + name(t.j);
    case TermKind::square: return name(t.i) + "^2";
  }
  return "?";
}

std::vector<Term> model_terms(int k, ModelOrder order) {
  std::vector<Term> terms{{TermKind::intercept, -1, -1}};
  for (int i = 0; i < k; ++i) terms.push_back({TermKind::linear, i, -1});
  if (order == ModelOrder::linear_interactions || order == ModelOrder::quadratic)
    for (int i = 0; i < k; ++i)
      for (int j = i + 1; j < k; ++j) terms.push_back({TermKind::interaction, i, j});
  if (order == ModelOrder::linear_squares || order == ModelOrder::quadratic)
    for (int i = 0; i < k; ++i) terms.push_back({TermKind::square, i, -1});
  return terms;
}

Eigen::RowVectorXd model_row(const std::vector<Term>& terms, const Eigen::VectorXd& c) {
  Eigen::RowVectorXd row(static_cast<Eigen::Index>(terms.size()));
  for (std::size_t t = 0; t < terms.size(); ++t) row(static_cast<Eigen::Index>(t)) = terms[t].value(c);
  return row;
}

Eigen::MatrixXd model_matrix(const std::vector<Term>& terms, const Eigen::MatrixXd& c) {
  Eigen::MatrixXd m(c.rows(), static_cast<Eigen::Index>(terms.size()));
  for (Eigen::Index r = 0; r < c.rows(); ++r) m.row(r) = model_row(terms, c.row(r).transpose());
  return m;
}

}  // namespace triaxcal::study::analysis
