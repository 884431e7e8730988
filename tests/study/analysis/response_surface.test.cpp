#include "study/analysis/response_surface.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "tests/study/analysis/synthetic.hpp"

using namespace triaxcal::study::analysis;
using testing::coded_grid;
using testing::make_samples;
using testing::Normal;

namespace {

// A quadratic surface with every term, in coded units of two factors.
const std::vector<FactorRange> kTwo{{"mu", 0.2, 0.6}, {"mu_r", 0.0, 0.4}};
struct TrueSurface {
  double b0 = 30.0, b1 = 4.0, b2 = 2.0, b12 = 1.5, b11 = -1.0, b22 = 0.5;
  double operator()(const Eigen::VectorXd& c) const {
    return b0 + b1 * c[0] + b2 * c[1] + b12 * c[0] * c[1] + b11 * c[0] * c[0] + b22 * c[1] * c[1];
  }
  double of(const Term& t) const {
    switch (t.kind) {
      case TermKind::intercept: return b0;
      case TermKind::linear: return t.i == 0 ? b1 : b2;
      case TermKind::interaction: return b12;
      case TermKind::square: return t.i == 0 ? b11 : b22;
    }
    return NAN;
  }
};

}  // namespace

TEST_CASE("a noise-free quadratic is recovered exactly", "[analysis]") {
  Normal noise(1);
  const TrueSurface truth;
  const Samples s = make_samples(coded_grid(2, {-1, 0, 1}), 1, kTwo, truth, 0.0, noise);
  const ResponseSurface fit = fit_response_surface(s);
  REQUIRE(fit.order == ModelOrder::quadratic);
  REQUIRE(fit.n_parameters == 6);
  CHECK(fit.dof_residual == 3);
  for (const auto& c : fit.coefficients) CHECK(c.estimate == Approx(truth.of(c.term)).margin(1e-10));
  CHECK(fit.r2 == Approx(1.0));
  CHECK(fit.find({TermKind::interaction, 0, 1})->label == "mu*mu_r");
  Eigen::VectorXd x(2);
  x << 0.5, 0.1;  // natural units
  Eigen::VectorXd c(2);
  c << to_coded(0.5, kTwo[0]), to_coded(0.1, kTwo[1]);
  CHECK(fit.predict(x) == Approx(truth(c)));
}

TEST_CASE("95 % intervals cover the true coefficients at about 95 %", "[analysis]") {
  // 3 x 3 grid, 3 seeds per point: 27 samples, 21 residual dof.
  const TrueSurface truth;
  const Eigen::MatrixXd c = coded_grid(2, {-1, 0, 1});
  Normal noise(2024);
  int covered = 0, total = 0;
  double r2_sum = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    const Samples s = make_samples(c, 3, kTwo, truth, 0.8, noise);
    const ResponseSurface fit = fit_response_surface(s);
    REQUIRE(fit.n_parameters == 6);
    REQUIRE(fit.dof_residual == 21);
    for (const auto& co : fit.coefficients) {
      ++total;
      if (co.ci_low <= truth.of(co.term) && truth.of(co.term) <= co.ci_high) ++covered;
    }
    r2_sum += fit.r2;
  }
  const double coverage = static_cast<double>(covered) / total;
  INFO("coverage " << coverage << " over " << total << " intervals");
  CHECK(coverage > 0.90);
  CHECK(coverage < 0.99);
  CHECK(r2_sum / 200 > 0.9);
}

TEST_CASE("statistics of one fit: t, p, R2, Q2 and pure error agree with their definitions",
          "[analysis]") {
  const TrueSurface truth;
  Normal noise(7);
  const Samples s = make_samples(coded_grid(2, {-1, 0, 1}), 3, kTwo, truth, 0.8, noise);
  const ResponseSurface fit = fit_response_surface(s);
  CHECK(fit.has_replicates);
  CHECK(fit.dof_pure_error == 18);
  CHECK(fit.dof_lack_of_fit == 3);
  CHECK(fit.sse == Approx(fit.residuals.squaredNorm()));
  CHECK(fit.r2 == Approx(1.0 - fit.sse / fit.sst));
  CHECK(fit.r2_adj == Approx(1.0 - (fit.sse / 21.0) / (fit.sst / 26.0)));
  CHECK(fit.q2 < fit.r2);
  CHECK(fit.residual_se == Approx(std::sqrt(fit.sse / 21.0)));
  CHECK(fit.leverage.sum() == Approx(6.0));  // trace of the hat matrix = p
  CHECK(fit.ss_lack_of_fit + fit.ss_pure_error == Approx(fit.sse));
  CHECK(fit.lack_of_fit_p > 0.0);
  CHECK(fit.lack_of_fit_p <= 1.0);
  for (const auto& co : fit.coefficients) {
    CHECK(co.t == Approx(co.estimate / co.std_error));
    CHECK(co.ci_high - co.estimate == Approx(co.estimate - co.ci_low));
  }
  // The intercept is large against the noise; a coefficient far from zero has a tiny p.
  CHECK(fit.find({TermKind::intercept, -1, -1})->p_value < 1e-10);

  // Q^2 by the hat-matrix shortcut equals refitting without each sample.
  double press = 0.0;
  for (Eigen::Index i = 0; i < s.y.size(); ++i) {
    Samples loo;
    loo.factor_names = s.factor_names;
    loo.x.resize(s.y.size() - 1, 2);
    loo.y.resize(s.y.size() - 1);
    for (Eigen::Index r = 0, w = 0; r < s.y.size(); ++r)
      if (r != i) {
        loo.x.row(w) = s.x.row(r);
        loo.y[w++] = s.y[r];
      }
    FitOptions o;
    o.ranges = fit.ranges;
    o.keep_residual_dof = false;
    press += std::pow(s.y[i] - fit_response_surface(loo, o).predict(s.x.row(i).transpose()), 2);
  }
  CHECK(fit.press == Approx(press).epsilon(1e-8));

  // Testing against pure error uses the scatter between seeds alone.
  FitOptions pe;
  pe.error = ErrorBasis::pure_error;
  const ResponseSurface fit_pe = fit_response_surface(s, pe);
  CHECK(fit_pe.dof_error == 18);
  CHECK(fit_pe.error_variance == Approx(fit.ss_pure_error / 18.0));
}

TEST_CASE("the lack-of-fit test flags a cubic response fitted with a linear model",
          "[analysis]") {
  const std::vector<FactorRange> one{{"mu", 0.0, 1.0}};
  Normal noise(11);
  const auto cubic = [](const Eigen::VectorXd& c) { return 2.0 + c[0] * c[0] * c[0]; };
  const Samples s = make_samples(coded_grid(1, {-1, -0.5, 0, 0.5, 1}), 3, one, cubic, 0.05, noise);
  FitOptions linear;
  linear.order = ModelOrder::linear;
  const ResponseSurface fit = fit_response_surface(s, linear);
  CHECK(fit.dof_lack_of_fit == 3);
  CHECK(fit.dof_pure_error == 10);
  CHECK(fit.lack_of_fit_p < 1e-6);

  // And when the model is right, it rejects at about its level.
  const auto line = [](const Eigen::VectorXd& c) { return 2.0 + c[0]; };
  int rejected = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Samples t = make_samples(coded_grid(1, {-1, -0.5, 0, 0.5, 1}), 3, one, line, 0.05, noise);
    if (fit_response_surface(t, linear).lack_of_fit_p < 0.05) ++rejected;
  }
  CHECK(rejected / 300.0 > 0.01);
  CHECK(rejected / 300.0 < 0.10);
}

TEST_CASE("terms the design cannot carry are dropped with their reason", "[analysis]") {
  const TrueSurface truth;
  Normal noise(3);
  SECTION("two levels: no square") {
    const Samples s = make_samples(coded_grid(2, {-1, 1}), 2, kTwo, truth, 0.1, noise);
    const ResponseSurface fit = fit_response_surface(s);
    CHECK(fit.n_parameters == 4);  // 1, c1, c2, c1 c2
    CHECK(fit.find({TermKind::interaction, 0, 1}) != nullptr);
    CHECK(fit.find({TermKind::square, 0, -1}) == nullptr);
    CHECK(fit.rank_deficient);
    REQUIRE(fit.dropped.size() == 2);
    CHECK_THAT(fit.dropped[0].reason, Catch::Matchers::Contains("2 level"));
    CHECK(fit.order == ModelOrder::quadratic);  // requested order, reduced by the design only
  }
  SECTION("one-at-a-time: no interaction") {
    Eigen::MatrixXd c(5, 2);
    c << 0, 0, -1, 0, 1, 0, 0, -1, 0, 1;
    const Samples s = make_samples(c, 2, kTwo, truth, 0.1, noise);
    const ResponseSurface fit = fit_response_surface(s);
    CHECK(fit.find({TermKind::interaction, 0, 1}) == nullptr);
    CHECK(fit.find({TermKind::square, 1, -1}) != nullptr);
    CHECK(fit.n_parameters == 5);
    CHECK(fit.dof_error == 5);  // pure error only
    CHECK_THAT(fit.dropped.at(0).reason, Catch::Matchers::Contains("does not vary the pair"));
  }
  SECTION("one-at-a-time with the base at a bound: the interaction is aliased, not zero") {
    Eigen::MatrixXd c(5, 2);
    c << -1, -1, 0, -1, 1, -1, -1, 0, -1, 1;
    const Samples s = make_samples(c, 2, kTwo, truth, 0.1, noise);
    const ResponseSurface fit = fit_response_surface(s);
    CHECK(fit.find({TermKind::interaction, 0, 1}) == nullptr);
    CHECK(fit.n_parameters == 5);
  }
  SECTION("a factor held constant") {
    Eigen::MatrixXd c = coded_grid(2, {-1, 0, 1});
    c.col(1).setZero();
    std::vector<FactorRange> ranges = kTwo;
    const Samples s = make_samples(c, 1, ranges, truth, 0.1, noise);
    const ResponseSurface fit = fit_response_surface(s);  // observed ranges: mu_r is degenerate
    CHECK(fit.find({TermKind::linear, 1, -1}) == nullptr);
    CHECK(fit.find({TermKind::square, 0, -1}) != nullptr);
    CHECK(fit.n_parameters == 3);
  }
}

TEST_CASE("no residual dof: a lower order, or NaN statistics with a flag", "[analysis]") {
  const std::vector<FactorRange> one{{"mu", 0.0, 1.0}};
  Normal noise(5);
  const auto f = [](const Eigen::VectorXd& c) { return 1.0 + c[0] + c[0] * c[0]; };
  const Samples s = make_samples(coded_grid(1, {-1, 0, 1}), 1, one, f, 0.1, noise);

  FitOptions saturated;
  saturated.keep_residual_dof = false;
  const ResponseSurface a = fit_response_surface(s, saturated);
  CHECK(a.n_parameters == 3);
  CHECK(a.dof_residual == 0);
  CHECK(a.no_error_dof);
  CHECK(std::isnan(a.coefficients[1].p_value));
  CHECK(std::isnan(a.coefficients[1].ci_low));
  CHECK(std::isnan(a.residual_se));
  CHECK(std::isnan(a.q2));
  CHECK(std::isnan(a.lack_of_fit_p));
  CHECK(a.r2 == Approx(1.0));

  const ResponseSurface b = fit_response_surface(s);
  CHECK(b.order == ModelOrder::linear);
  CHECK(b.dof_residual == 1);
  CHECK_FALSE(b.no_error_dof);
  CHECK(std::isfinite(b.coefficients[1].p_value));
  CHECK_THAT(b.dropped.at(0).reason, Catch::Matchers::Contains("residual degrees of freedom"));
}

TEST_CASE("degenerate input never crashes the fit", "[analysis]") {
  Samples empty;
  empty.x.resize(0, 2);
  empty.y.resize(0);
  const ResponseSurface e = fit_response_surface(empty);
  CHECK(e.coefficients.empty());
  CHECK(std::isnan(e.r2));
  Eigen::VectorXd point = Eigen::VectorXd::Zero(2);
  CHECK(std::isnan(e.predict_coded(point)));

  // A failed run (NaN response) is left out; a constant response has no R^2.
  Samples s;
  s.x.resize(4, 1);
  s.x << 0, 1, 2, 3;
  s.y.resize(4);
  s.y << 5, 5, NAN, 5;
  const ResponseSurface c = fit_response_surface(s);
  CHECK(c.n_samples == 3);
  CHECK(c.n_discarded == 1);
  CHECK(std::isnan(c.r2));
  CHECK(c.coefficients[0].estimate == Approx(5.0));

  Samples bad = s;
  bad.y.resize(3);
  CHECK_THROWS_AS(fit_response_surface(bad), std::invalid_argument);
}
