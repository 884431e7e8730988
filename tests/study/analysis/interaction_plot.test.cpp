#include "study/analysis/interaction_plot.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "tests/study/analysis/synthetic.hpp"

using namespace triaxcal::study::analysis;

namespace {

// A full grid of a (A) and b (B) levels, `reps` samples per cell.
struct Grid {
  Eigen::VectorXd a, b, y;
};
template <class F>
Grid grid(const std::vector<double>& al, const std::vector<double>& bl, int reps, F f, double sigma,
          testing::Normal& noise) {
  const long n = static_cast<long>(al.size() * bl.size()) * reps;
  Grid g{Eigen::VectorXd(n), Eigen::VectorXd(n), Eigen::VectorXd(n)};
  long r = 0;
  for (double bv : bl)
    for (double av : al)
      for (int k = 0; k < reps; ++k, ++r) {
        g.a[r] = av;
        g.b[r] = bv;
        g.y[r] = f(av, bv) + sigma * noise();
      }
  return g;
}

}  // namespace

TEST_CASE("graphic method: parallel curves have no non-parallelism", "[analysis]") {
  testing::Normal noise(1);
  const auto g = grid({0.1, 0.2, 0.3}, {0.3, 0.5}, 1, [](double a, double b) { return 5 * a + 2 * b; },
                      0.0, noise);
  const InteractionPlot p = interaction_plot(g.a, g.b, g.y, "mu_r", "mu");
  REQUIRE(p.curves.size() == 2);
  CHECK(p.complete);
  CHECK(p.a_levels.size() == 3);
  CHECK(p.curves[1].b_level == 0.5);
  CHECK(p.curves[0].slope == Approx(5.0));
  CHECK(p.curves[1].slope == Approx(5.0));
  CHECK(p.non_parallelism == Approx(0.0).margin(1e-12));
  CHECK(std::isnan(p.interaction_p));  // one sample per cell: no test
}

TEST_CASE("graphic method: a pure product is all non-parallel, and tested", "[analysis]") {
  testing::Normal noise(2);
  const auto f = [](double a, double b) { return a * b; };
  const auto exact = grid({-1, 0, 1}, {-1, 0, 1}, 1, f, 0.0, noise);
  CHECK(interaction_plot(exact.a, exact.b, exact.y).non_parallelism == Approx(1.0));

  const auto noisy = grid({-1, 0, 1}, {-1, 0, 1}, 3, f, 0.1, noise);
  const InteractionPlot p = interaction_plot(noisy.a, noisy.b, noisy.y);
  CHECK(p.dof_interaction == 4);
  CHECK(p.dof_error == 18);
  CHECK(p.interaction_p < 1e-6);
  CHECK(p.curves[0].count[0] == 3);
  CHECK(p.curves[0].sd[0] > 0.0);
  CHECK(p.curves[0].slope == Approx(-1.0).margin(0.2));
  CHECK(p.curves[2].slope == Approx(1.0).margin(0.2));

  // Additive response with noise: the test rejects at about its level.
  int rejected = 0;
  for (int t = 0; t < 300; ++t) {
    const auto add = grid({-1, 0, 1}, {-1, 0, 1}, 3, [](double a, double b) { return a + b * b; },
                          0.1, noise);
    if (interaction_plot(add.a, add.b, add.y).interaction_p < 0.05) ++rejected;
  }
  CHECK(rejected / 300.0 > 0.01);
  CHECK(rejected / 300.0 < 0.10);
}

TEST_CASE("graphic method from a study's samples and incomplete grids", "[analysis]") {
  testing::Normal noise(3);
  // Pairwise grid of factors 0 and 1 with factor 2 at base, plus an oat point off the grid.
  Samples s;
  s.factor_names = {"a", "b", "c"};
  s.x.resize(5, 3);
  s.x << 0, 0, 7, 1, 0, 7, 0, 1, 7, 1, 1, 7, 0, 0, 9;
  s.y.resize(5);
  s.y << 0, 1, 1, 3, 100;
  Eigen::VectorXd base(3);
  base << 0, 0, 7;
  const InteractionPlot p = interaction_plot(s, 0, 1, base);
  CHECK(p.factor_a == "a");
  CHECK(p.complete);
  CHECK(p.curves[0].mean[1] == 1.0);
  CHECK(p.non_parallelism > 0.0);

  Eigen::VectorXd a(3), b(3), y(3);
  a << 0, 1, 0;
  b << 0, 0, 1;
  y << 1, 2, 3;
  const InteractionPlot q = interaction_plot(a, b, y);
  CHECK_FALSE(q.complete);
  CHECK(std::isnan(q.non_parallelism));
  CHECK_THAT(q.note, Catch::Matchers::Contains("incomplete"));
}
