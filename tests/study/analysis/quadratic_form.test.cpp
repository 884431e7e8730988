#include "study/analysis/quadratic_form.hpp"

#include <catch2/catch.hpp>

#include "tests/study/analysis/synthetic.hpp"

using namespace triaxcal::study::analysis;

TEST_CASE("exact range of a quadratic over the coded cube", "[analysis]") {
  SECTION("an interior maximum") {
    // y = -(c1 - 0.3)^2 - (c2 + 0.2)^2 = -0.13 + 0.6 c1 - 0.4 c2 - c1^2 - c2^2
    QuadraticForm q{-0.13, Eigen::Vector2d(0.6, -0.4), -Eigen::Matrix2d::Identity()};
    const Range r = range_over_cube(q);
    CHECK(r.max == Approx(0.0).margin(1e-12));
    CHECK(r.argmax[0] == Approx(0.3));
    CHECK(r.argmax[1] == Approx(-0.2));
    CHECK(r.min == Approx(-(1.3 * 1.3 + 1.2 * 1.2)));
  }
  SECTION("random quadratics against a dense grid") {
    testing::Normal noise(5);
    for (int t = 0; t < 20; ++t) {
      QuadraticForm q{noise(), Eigen::Vector3d(noise(), noise(), noise()), Eigen::Matrix3d()};
      for (int i = 0; i < 3; ++i)
        for (int j = i; j < 3; ++j) q.A(i, j) = q.A(j, i) = noise();
      const Range r = range_over_cube(q);
      double lo = 1e300, hi = -1e300;
      const Eigen::MatrixXd c = testing::coded_grid(3, [] {
        std::vector<double> l;
        for (int i = 0; i <= 40; ++i) l.push_back(-1.0 + i / 20.0);
        return l;
      }());
      for (Eigen::Index p = 0; p < c.rows(); ++p) {
        const double v = q(c.row(p).transpose());
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
      CHECK(r.max >= hi - 1e-12);
      CHECK(r.min <= lo + 1e-12);
      CHECK(r.max - hi < 0.02);
      CHECK(lo - r.min < 0.02);
    }
  }
}
