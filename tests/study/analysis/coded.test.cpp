#include "study/analysis/coded.hpp"

#include <catch2/catch.hpp>

using namespace triaxcal::study::analysis;

TEST_CASE("coded variables map [min, max] onto [-1, 1]", "[analysis]") {
  const FactorRange r{"material.sliding_friction", 0.2, 0.6};
  CHECK(to_coded(0.2, r) == Approx(-1.0));
  CHECK(to_coded(0.4, r) == Approx(0.0).margin(1e-15));
  CHECK(to_coded(0.6, r) == Approx(1.0));
  CHECK(from_coded(0.5, r) == Approx(0.5));
  CHECK(from_coded(to_coded(0.37, r), r) == Approx(0.37));

  // A factor that does not vary has coded value 0 everywhere.
  const FactorRange flat{"k", 3.0, 3.0};
  CHECK(flat.degenerate());
  CHECK(to_coded(3.0, flat) == 0.0);
}

TEST_CASE("coded matrices, observed ranges and distinct levels", "[analysis]") {
  Eigen::MatrixXd x(3, 2);
  x << 0.2, 1e8, 0.4, 3e8, 0.6, 1e8;
  const auto ranges = ranges_from_samples(x, {"mu", "E"});
  REQUIRE(ranges.size() == 2);
  CHECK(ranges[1].name == "E");
  CHECK(ranges[1].min == 1e8);
  CHECK(ranges[1].max == 3e8);
  const Eigen::MatrixXd c = to_coded(x, ranges);
  CHECK(c(0, 0) == Approx(-1.0));
  CHECK(c(1, 1) == Approx(1.0));
  CHECK((from_coded(c, ranges) - x).cwiseAbs().maxCoeff() < 1e-6);
  CHECK(distinct_levels(c.col(1)).size() == 2);
  CHECK(ranges_from_samples(x, {})[0].name == "x1");
  CHECK_THROWS_AS(to_coded(x, {ranges[0]}), std::invalid_argument);
}
