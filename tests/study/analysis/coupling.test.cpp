#include "study/analysis/coupling.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "study/analysis/sobol.hpp"
#include "tests/study/analysis/synthetic.hpp"

using namespace triaxcal::study::analysis;
using testing::coded_grid;
using testing::make_samples;
using testing::Normal;
using testing::three_factors;

namespace {

// Main effects of three factors; `b12` couples the first two.
auto response(double b12) {
  return [b12](const Eigen::VectorXd& c) {
    return 10.0 + 2.0 * c[0] - 1.0 * c[1] + 0.5 * c[2] + b12 * c[0] * c[1] - 0.7 * c[2] * c[2];
  };
}

const CoupledEffect& pair(const std::vector<CoupledEffect>& all, int i, int j) {
  for (const auto& e : all)
    if (e.i == i && e.j == j) return e;
  throw std::logic_error("no such pair");
}

}  // namespace

TEST_CASE("one known interaction: that pair is coupled, the others are not", "[analysis]") {
  Normal noise(43);
  // 3^3 factorial, two seeds per point: 54 runs.
  const Samples s = make_samples(coded_grid(3, {-1, 0, 1}), 2, three_factors(), response(1.0), 0.5, noise);
  const ResponseSurface fit = fit_response_surface(s);
  const auto effects = coupled_effects(fit);
  REQUIRE(effects.size() == 3);

  const CoupledEffect& e01 = pair(effects, 0, 1);
  CHECK(e01.verdict == CouplingVerdict::coupled);
  CHECK(e01.factor_i == "material.sliding_friction");
  CHECK(e01.ci_low < 1.0);
  CHECK(e01.ci_high > 1.0);
  CHECK(e01.p_value < 1e-6);
  CHECK(e01.relative_to_main == Approx(std::abs(e01.interaction) / std::abs(e01.main_i)));
  CHECK(e01.relative_to_main == Approx(0.5).margin(0.1));
  CHECK(e01.range_share > 0.0);
  CHECK(e01.range_share < 1.0);
  CHECK(e01.variance_share == Approx(sobol_indices_exact(fit).second_order(0, 1)));
  CHECK_THAT(e01.reason, Catch::Matchers::StartsWith("p = "));

  CHECK(pair(effects, 0, 2).verdict == CouplingVerdict::not_coupled);
  CHECK(pair(effects, 1, 2).verdict == CouplingVerdict::not_coupled);
  CHECK(to_string(CouplingVerdict::not_enough_data) == "not enough data");
}

TEST_CASE("with no interaction, pairs are called coupled at about the 5 % level", "[analysis]") {
  Normal noise(99);
  const Eigen::MatrixXd c = coded_grid(3, {-1, 0, 1});
  int coupled = 0, tests = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const Samples s = make_samples(c, 2, three_factors(), response(0.0), 0.5, noise);
    for (const auto& e : coupled_effects(fit_response_surface(s))) {
      REQUIRE(e.verdict != CouplingVerdict::not_enough_data);
      ++tests;
      if (e.verdict == CouplingVerdict::coupled) ++coupled;
    }
  }
  const double rate = static_cast<double>(coupled) / tests;
  INFO("false-coupling rate " << rate);
  CHECK(rate > 0.02);
  CHECK(rate < 0.08);
}

TEST_CASE("a design without interaction information gives 'not enough data'", "[analysis]") {
  Normal noise(1);
  // One-at-a-time around the centre, three seeds.
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(7, 3);
  for (int f = 0; f < 3; ++f) {
    c(1 + 2 * f, f) = -1.0;
    c(2 + 2 * f, f) = 1.0;
  }
  const Samples s = make_samples(c, 3, three_factors(), response(1.0), 0.5, noise);
  const auto effects = coupled_effects(fit_response_surface(s));
  REQUIRE(effects.size() == 3);
  for (const auto& e : effects) {
    CHECK(e.verdict == CouplingVerdict::not_enough_data);
    CHECK(std::isnan(e.interaction));
    CHECK_THAT(e.reason, Catch::Matchers::Contains("does not vary the pair together"));
  }

  // A 2 x 2 grid of two factors without replicates leaves no dof for b_12.
  const std::vector<FactorRange> two{{"a", 0, 1}, {"b", 0, 1}};
  const auto f = [](const Eigen::VectorXd& x) { return x[0] + x[1] + x[0] * x[1]; };
  const Samples g = make_samples(coded_grid(2, {-1, 1}), 1, two, f, 0.1, noise);
  FitOptions keep;
  keep.keep_residual_dof = false;
  const auto saturated = coupled_effects(fit_response_surface(g, keep));
  CHECK(saturated.at(0).verdict == CouplingVerdict::not_enough_data);
  CHECK_THAT(saturated.at(0).reason, Catch::Matchers::Contains("degrees of freedom"));
  const auto reduced = coupled_effects(fit_response_surface(g));  // linear: b_12 left out
  CHECK(reduced.at(0).verdict == CouplingVerdict::not_enough_data);
  CHECK_THAT(reduced.at(0).reason, Catch::Matchers::Contains("left out"));
}
