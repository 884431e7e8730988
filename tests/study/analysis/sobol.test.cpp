#include "study/analysis/sobol.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "tests/study/analysis/synthetic.hpp"

using namespace triaxcal::study::analysis;

namespace {

// |estimate - exact| within 3 bootstrap standard errors, and the error small
// enough for the check to mean something.
void check_within(double estimate, double se, double exact, double max_se) {
  INFO("estimate " << estimate << " +- " << se << ", exact " << exact);
  CHECK(se > 0.0);
  CHECK(se < max_se);
  CHECK(std::abs(estimate - exact) < 3.0 * se);
}

}  // namespace

TEST_CASE("Sobol indices of the Ishigami function", "[analysis]") {
  // f = sin x1 + a sin^2 x2 + b x3^4 sin x1, x_i uniform on [-pi, pi]
  // (Ishigami & Homma 1990). With mu4 = pi^4/5, mu8 = pi^8/9:
  //   V1 = (1 + b pi^4/5)^2 / 2, V2 = a^2/8, V13 = b^2 pi^8 (1/18 - 1/50), V = V1 + V2 + V13.
  const double a = 7.0, b = 0.1, pi = std::numbers::pi;
  const double V1 = 0.5 * std::pow(1.0 + b * std::pow(pi, 4) / 5.0, 2);
  const double V2 = a * a / 8.0;
  const double V13 = b * b * std::pow(pi, 8) * (1.0 / 18.0 - 1.0 / 50.0);
  const double V = V1 + V2 + V13;
  CHECK(V1 / V == Approx(0.3139).margin(1e-4));
  CHECK(V13 / V == Approx(0.2437).margin(1e-4));

  const auto ishigami = [&](const Eigen::VectorXd& c) {
    const Eigen::VectorXd x = pi * c;
    return std::sin(x[0]) + a * std::pow(std::sin(x[1]), 2) + b * std::pow(x[2], 4) * std::sin(x[0]);
  };
  SobolOptions o;
  o.n = 1 << 14;
  o.seed = 12345;
  const SobolIndices s = sobol_indices_mc(ishigami, 3, o);
  CHECK(s.n_evaluations == (1 << 14) * 8);
  CHECK(s.variance == Approx(V).epsilon(0.05));

  INFO("Ishigami N=2^14: S = " << s.first_order.transpose() << " +- " << s.first_order_se.transpose()
                                << "; ST = " << s.total.transpose() << " +- " << s.total_se.transpose()
                                << "; S13 = " << s.second_order(0, 2) << " +- "
                                << s.second_order_se(0, 2) << " (exact S = " << V1 / V << " "
                                << V2 / V << " 0, ST = " << (V1 + V13) / V << " " << V2 / V << " "
                                << V13 / V << ", S13 = " << V13 / V << ")");
  check_within(s.first_order[0], s.first_order_se[0], V1 / V, 0.02);
  check_within(s.first_order[1], s.first_order_se[1], V2 / V, 0.02);
  check_within(s.first_order[2], s.first_order_se[2], 0.0, 0.02);
  check_within(s.total[0], s.total_se[0], (V1 + V13) / V, 0.02);
  check_within(s.total[1], s.total_se[1], V2 / V, 0.02);
  check_within(s.total[2], s.total_se[2], V13 / V, 0.02);
  check_within(s.second_order(0, 2), s.second_order_se(0, 2), V13 / V, 0.03);
  check_within(s.second_order(0, 1), s.second_order_se(0, 1), 0.0, 0.03);
  check_within(s.second_order(1, 2), s.second_order_se(1, 2), 0.0, 0.03);
}

TEST_CASE("closed-form Sobol indices of quadratic polynomials", "[analysis]") {
  const auto form = [](double b0, Eigen::Vector2d g, double a11, double a22, double b12) {
    QuadraticForm q{b0, g, Eigen::Matrix2d()};
    q.A << a11, 0.5 * b12, 0.5 * b12, a22;
    return q;
  };
  // y = c1: all of the variance is c1's.
  SobolIndices s = sobol_indices_exact(form(1, {1, 0}, 0, 0, 0));
  CHECK(s.first_order[0] == Approx(1.0));
  CHECK(s.total[1] == Approx(0.0).margin(1e-15));
  CHECK(s.variance == Approx(1.0 / 3.0));
  // y = c1^2: Var = 4/45, mean 1/3.
  s = sobol_indices_exact(form(0, {0, 0}, 1, 0, 0));
  CHECK(s.variance == Approx(4.0 / 45.0));
  CHECK(s.mean == Approx(1.0 / 3.0));
  // y = c1 c2: pure interaction.
  s = sobol_indices_exact(form(0, {0, 0}, 0, 0, 1));
  CHECK(s.first_order[0] == Approx(0.0).margin(1e-15));
  CHECK(s.second_order(0, 1) == Approx(1.0));
  CHECK(s.total[0] == Approx(1.0));
  // y = c1 + c1 c2: V1 = 1/3, V12 = 1/9.
  s = sobol_indices_exact(form(0, {1, 0}, 0, 0, 1));
  CHECK(s.first_order[0] == Approx(0.75));
  CHECK(s.second_order(1, 0) == Approx(0.25));
  CHECK(s.total[1] == Approx(0.25));
  // Flat: undefined, said so.
  s = sobol_indices_exact(form(2, {0, 0}, 0, 0, 0));
  CHECK(std::isnan(s.first_order[0]));
  CHECK_FALSE(s.note.empty());
}

TEST_CASE("Monte Carlo Sobol indices of a quadratic match the closed form", "[analysis]") {
  // Three factors with every kind of term; the surface comes from a fit.
  const auto f = [](const Eigen::VectorXd& c) {
    return 3.0 + 1.5 * c[0] - 0.8 * c[1] + 0.3 * c[2] + 1.2 * c[0] * c[1] - 0.6 * c[1] * c[2] +
           0.9 * c[0] * c[0] + 0.5 * c[2] * c[2];
  };
  testing::Normal noise(8);
  const Samples data = testing::make_samples(testing::coded_grid(3, {-1, 0, 1}), 1,
                                             testing::three_factors(), f, 0.0, noise);
  const ResponseSurface fit = fit_response_surface(data);
  REQUIRE(fit.n_parameters == 10);
  const SobolIndices exact = sobol_indices_exact(fit);
  CHECK(exact.exact);
  CHECK(exact.first_order.sum() + exact.second_order(0, 1) + exact.second_order(0, 2) +
            exact.second_order(1, 2) ==
        Approx(1.0));
  SobolOptions o;
  o.n = 1 << 13;
  const SobolIndices mc = sobol_indices_mc(fit, o);
  for (int i = 0; i < 3; ++i) {
    check_within(mc.first_order[i], mc.first_order_se[i], exact.first_order[i], 0.03);
    check_within(mc.total[i], mc.total_se[i], exact.total[i], 0.03);
    for (int j = i + 1; j < 3; ++j)
      check_within(mc.second_order(i, j), mc.second_order_se(i, j), exact.second_order(i, j), 0.03);
  }
  CHECK(mc.mean == Approx(exact.mean).epsilon(0.02));
  CHECK(mc.variance == Approx(exact.variance).epsilon(0.05));
}

TEST_CASE("Monte Carlo Sobol indices are reproducible from their seed", "[analysis]") {
  const auto f = [](const Eigen::VectorXd& c) { return c[0] + 2.0 * c[1] * c[1]; };
  SobolOptions o;
  o.n = 512;
  o.bootstrap = 20;
  const SobolIndices a = sobol_indices_mc(f, 2, o), b = sobol_indices_mc(f, 2, o);
  CHECK(a.first_order == b.first_order);
  CHECK(a.total_se == b.total_se);
  o.second_order = false;
  o.bootstrap = 0;
  const SobolIndices c = sobol_indices_mc(f, 2, o);
  CHECK(c.second_order.size() == 0);
  CHECK(std::isnan(c.first_order_se[0]));
  CHECK(c.n_evaluations == 512 * 4);
  CHECK_THROWS_AS(sobol_indices_mc(f, 0, o), std::invalid_argument);
}
