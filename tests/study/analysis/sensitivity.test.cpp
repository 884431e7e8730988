#include "study/analysis/sensitivity.hpp"

#include <catch2/catch.hpp>
#include <cmath>

using namespace triaxcal::study::analysis;

namespace {

// An oat design around `base`: for each factor its levels, the others at base;
// the base point run `base_reps` times.
struct Oat {
  Eigen::MatrixXd x;
  Eigen::VectorXd y;
};
template <class F>
Oat oat(const Eigen::VectorXd& base, const std::vector<std::vector<double>>& levels, F f,
        int base_reps = 1) {
  std::vector<Eigen::VectorXd> pts(base_reps, base);
  for (std::size_t j = 0; j < levels.size(); ++j)
    for (double v : levels[j])
      if (v != base[j]) {
        Eigen::VectorXd p = base;
        p[j] = v;
        pts.push_back(p);
      }
  Oat o{Eigen::MatrixXd(pts.size(), base.size()), Eigen::VectorXd(pts.size())};
  for (std::size_t r = 0; r < pts.size(); ++r) {
    o.x.row(r) = pts[r].transpose();
    o.y[r] = f(pts[r]);
  }
  return o;
}

}  // namespace

TEST_CASE("oat sensitivity of a power law gives its exponents", "[analysis]") {
  const auto power = [](const Eigen::VectorXd& x) { return std::pow(x[0], 2) * std::pow(x[1], -0.5); };
  Eigen::VectorXd base(2);
  base << 1.0, 4.0;
  const Oat o = oat(base, {{0.5, 1.0, 1.5}, {2.0, 4.0, 6.0}}, power, 2);
  const auto s = oat_sensitivity({"x1", "x2"}, o.x, o.y, base);
  REQUIRE(s.size() == 2);
  CHECK(s[0].name == "x1");  // ranked by |S|
  CHECK(s[0].rank == 1);
  CHECK(s[0].S == Approx(2.0).epsilon(1e-12));
  CHECK(s[0].scheme == DifferenceScheme::central);
  CHECK(s[0].log_form);
  CHECK(s[1].S == Approx(-0.5).epsilon(1e-12));
  CHECK(s[1].x_low == 2.0);
  CHECK(s[1].x_high == 6.0);

  // The base at a bound of the levels: a one-sided difference, still exact.
  const Oat edge = oat(base, {{1.0, 1.2, 1.4}, {1.0, 2.0, 4.0}}, power);
  const auto e = oat_sensitivity({}, edge.x, edge.y, base);
  CHECK(e[0].scheme == DifferenceScheme::forward);
  CHECK(e[0].S == Approx(2.0));
  CHECK(e[1].scheme == DifferenceScheme::backward);
  CHECK(e[1].S == Approx(-0.5));
}

TEST_CASE("oat sensitivity near zero: relative changes, then NaN with a reason", "[analysis]") {
  Eigen::VectorXd base(3);
  base << 1.0, 1.0, 0.0;
  // y crosses zero along x1 (relative form); x2 has y0 = 0 at another base; x3's base is 0.
  const auto lin = [](const Eigen::VectorXd& x) { return 3.0 * x[0] - 2.0 + 0.5 * x[2]; };
  const Oat o = oat(base, {{0.5, 1.0, 1.5}, {0.5, 1.0, 1.5}, {0.0, 0.2}}, lin);
  const auto s = oat_sensitivity({"x1", "x2", "x3"}, o.x, o.y, base);
  CHECK(s[0].name == "x1");
  CHECK_FALSE(s[0].log_form);
  CHECK(s[0].S == Approx(3.0));  // (x0 / y0) dy/dx = 1 * 3 / 1
  CHECK(s[1].S == Approx(0.0).margin(1e-12));  // x2 does nothing
  CHECK(s[2].name == "x3");
  CHECK(std::isnan(s[2].S));
  CHECK(s[2].per_range == Approx(0.5 * 0.2 / 1.0));
  CHECK_THAT(s[2].reason, Catch::Matchers::Contains("base value is 0"));

  const auto zero = [](const Eigen::VectorXd& x) { return x[0] - 1.0; };
  const Oat z = oat(base, {{0.5, 1.0, 1.5}, {}, {}}, zero);
  const auto sz = oat_sensitivity({"x1", "x2", "x3"}, z.x, z.y, base);
  CHECK(std::isnan(sz[0].S));
  CHECK_THAT(sz[0].reason, Catch::Matchers::Contains("~0"));
  CHECK(sz[1].scheme == DifferenceScheme::none);

  Eigen::MatrixXd off(1, 3);
  off << 2.0, 2.0, 2.0;
  const auto none = oat_sensitivity({}, off, Eigen::VectorXd::Ones(1), base);
  CHECK_THAT(none[0].reason, Catch::Matchers::Contains("no run at the base"));
}
