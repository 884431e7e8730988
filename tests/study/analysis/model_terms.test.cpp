#include "study/analysis/model_terms.hpp"

#include <catch2/catch.hpp>

using namespace triaxcal::study::analysis;

namespace {

std::vector<std::string> labels(const std::vector<Term>& terms) {
  std::vector<std::string> out;
  for (const auto& t : terms) out.push_back(label(t, {"a", "b", "c"}));
  return out;
}

}  // namespace

TEST_CASE("model orders list their terms in one hierarchical order", "[analysis]") {
  using V = std::vector<std::string>;
  CHECK(labels(model_terms(3, ModelOrder::linear)) == V{"1", "a", "b", "c"});
  CHECK(labels(model_terms(3, ModelOrder::linear_interactions)) == V{"1", "a", "b", "c", "a*b", "a*c", "b*c"});
  CHECK(labels(model_terms(3, ModelOrder::linear_squares)) == V{"1", "a", "b", "c", "a^2", "b^2", "c^2"});
  CHECK(labels(model_terms(3, ModelOrder::quadratic)) ==
        V{"1", "a", "b", "c", "a*b", "a*c", "b*c", "a^2", "b^2", "c^2"});
  CHECK(model_terms(4, ModelOrder::quadratic).size() == 15);  // 1 + 4 + 6 + 4
  CHECK(to_string(ModelOrder::linear_squares) == "linear+squares");
}

TEST_CASE("a model row is the terms' values at a point, and the matrix stacks the rows", "[analysis]") {
  const auto terms = model_terms(2, ModelOrder::quadratic);
  const Eigen::Vector2d c(0.5, -2.0);
  const Eigen::RowVectorXd row = model_row(terms, c);
  REQUIRE(row.size() == 6);
  // 1, c1, c2, c1 c2, c1^2, c2^2
  CHECK(row(0) == 1.0);
  CHECK(row(1) == 0.5);
  CHECK(row(2) == -2.0);
  CHECK(row(3) == -1.0);
  CHECK(row(4) == 0.25);
  CHECK(row(5) == 4.0);
  Eigen::MatrixXd points(2, 2);
  points << 0.5, -2.0, 1.0, 3.0;
  const Eigen::MatrixXd m = model_matrix(terms, points);
  CHECK(m.row(0) == row);
  CHECK(m.row(1) == model_row(terms, Eigen::Vector2d(1.0, 3.0)));
}
