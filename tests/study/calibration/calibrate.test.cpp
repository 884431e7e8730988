// The calibration loop on an analytic stand-in for the DEM (fast and exact):
// it must find known parameters, say which one the curves cannot determine,
// stop at its budget with the best verified point, and survive failed runs.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "engine/measure/responses.hpp"
#include "study/calibration/calibration.hpp"
#include "study/calibration/surrogate.hpp"

using namespace triaxcal;
using namespace triaxcal::study::calibration;

namespace {

// q/sigma3 = a (1 - exp(-eps k / a)) with a = 1 + 3 mu and k = E/2 (a
// hyperbola-like hardening), eps_v = 0.004 (1 - exp(-eps/0.005)) - d eps
// with d = 0.5 mu_r: mu sets strength, E stiffness, mu_r dilation; the
// third parameter does nothing (like restitution in a quasi-static test).
engine::TestCurve model_curve(const std::vector<double>& v, double p_kPa, double noise, std::uint64_t seed) {
  const double mu = v[0], e = v[1], mur = v[2];
  const double a = 1.0 + 3.0 * mu * (1.0 + 0.1 * std::log(100.0 / p_kPa)), k = e / 2.0, d = 0.5 * mur;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  engine::TestCurve c;
  c.confining_pressure_kPa = p_kPa;
  for (int i = 0; i <= 100; ++i) {
    const double eps = 0.001 * i;
    c.axial_strain.push_back(eps);
    c.deviator_stress_kPa.push_back(p_kPa * a * (1.0 - std::exp(-eps * k / a)) + (i ? noise * p_kPa * n(rng) : 0.0));
    c.volumetric_strain.push_back(0.004 * (1.0 - std::exp(-eps / 0.005)) - d * eps + (i ? 1e-5 * noise * 100 * n(rng) : 0.0));
  }
  return c;
}

CalibrationSpec model_spec(const std::vector<double>& truth, int budget) {
  CalibrationSpec s;
  s.free = {{"material.sliding_friction", 0.1, 1.0, false},
            {"material.young_modulus_MPa", 20.0, 400.0, true},
            {"material.rolling_friction", 0.0, 0.6, false},
            {"material.restitution", 0.2, 0.9, false}};
  for (double p : {50.0, 200.0}) {
    Target t;
    t.confining_pressure_kPa = p;
    t.source = "model";
    t.curve = model_curve(truth, p, 0.0, 99);
    for (const auto& [name, value] : engine::named_values(engine::compute_responses(*t.curve))) t.responses[name] = value;
    s.targets.push_back(t);
  }
  s.budget_runs = budget;
  s.replicate_seeds = 1;
  return s;
}

class ModelEvaluator final : public Evaluator {
 public:
  ModelEvaluator(const CalibrationSpec& s, double noise) : spec_(s), noise_(noise) {}
  std::vector<Evaluation> evaluate(const std::vector<std::vector<double>>& points, const std::vector<int>& targets,
                                   const std::vector<std::uint64_t>& seeds, const std::string& origin) override {
    std::vector<Evaluation> out;
    for (const auto& v : points) {
      Evaluation e;
      e.values = v;
      e.origin = origin;
      for (int t : targets)
        for (auto seed : seeds) {
          TestRun r;
          r.target = t;
          r.seed = seed;
          r.key = "model";
          ++runs;
          ++e.new_runs;
          if (fail_above_mu && v[0] > *fail_above_mu) {
            r.error = "particle escaped";
            e.runs.push_back(r);
            continue;
          }
          r.curve = model_curve(v, spec_.targets[static_cast<std::size_t>(t)].confining_pressure_kPa, noise_,
                                seed * 7919 + static_cast<std::uint64_t>(runs));
          for (const auto& [name, value] : engine::named_values(engine::compute_responses(r.curve)))
            r.responses[name] = value;
          r.misfit = test_misfit(r.curve, r.responses, spec_.targets[static_cast<std::size_t>(t)], spec_);
          r.ok = true;
          e.runs.push_back(r);
        }
      out.push_back(e);
    }
    return out;
  }
  std::vector<Evaluation> stored(const std::vector<int>&, const std::vector<std::uint64_t>&) override { return {}; }
  int runs = 0;
  std::optional<double> fail_above_mu;

 private:
  const CalibrationSpec& spec_;
  double noise_;
};

}  // namespace

TEST_CASE("misfit is zero for a curve against itself and grows with the difference", "[calibration]") {
  const auto spec = model_spec({0.5, 100.0, 0.2, 0.5}, 40);
  const auto& t = spec.targets[0];
  const auto same = test_misfit(*t.curve, t.responses, t, spec);
  CHECK(same.total == Approx(0.0).margin(1e-12));
  const auto c1 = model_curve({0.55, 100.0, 0.2, 0.5}, 50.0, 0.0, 1);
  const auto c2 = model_curve({0.7, 100.0, 0.2, 0.5}, 50.0, 0.0, 1);
  const auto m1 = test_misfit(c1, {}, t, spec), m2 = test_misfit(c2, {}, t, spec);
  CHECK(m1.total > 0.0);
  CHECK(m2.total > m1.total);
  CHECK(m2.volumetric == Approx(0.0).margin(1e-12));  // mu does not change eps_v in the model
}

TEST_CASE("coded coordinates round-trip, in log space for wide positive ranges", "[calibration]") {
  const auto spec = model_spec({0.5, 100.0, 0.2, 0.5}, 40);
  const std::vector<double> v{0.3, 60.0, 0.1, 0.7};
  const auto c = to_coded(spec.free, v);
  const auto back = from_coded(spec.free, c);
  for (std::size_t i = 0; i < v.size(); ++i) CHECK(back[i] == Approx(v[i]).epsilon(1e-12));
  // log scale: the geometric middle of [20, 400] is coded 0.
  CHECK(to_coded(spec.free, {0.55, std::sqrt(20.0 * 400.0), 0.3, 0.55})[1] == Approx(0.0).margin(1e-12));
}

TEST_CASE("the surrogate reproduces a model that is quadratic in the coded parameters", "[calibration]") {
  const auto spec = model_spec({0.5, 100.0, 0.2, 0.5}, 200);
  ModelEvaluator ev(spec, 0.0);
  std::vector<std::vector<double>> pts;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 40; ++i) pts.push_back(from_coded(spec.free, {u(rng), u(rng), u(rng), u(rng)}));
  auto evs = ev.evaluate(pts, {0, 1}, {1}, "test");
  std::vector<std::vector<double>> grids;
  for (const auto& t : spec.targets) grids.push_back(strain_grid(t, 0.1, spec.grid_points));
  CurveSurrogate sur(spec, {0, 1}, grids);
  REQUIRE(sur.fit(evs));
  CHECK(sur.terms() == 15);  // 1 + 4 + 4 + 6: the full quadratic
  // The surrogate's misfit at a fresh point is close to the model's.
  const std::vector<double> x{0.6, 150.0, 0.25, 0.5};
  const auto e = ev.evaluate({x}, {0, 1}, {1}, "test").front();
  std::vector<TestMisfit> ms;
  for (const auto& r : e.runs) ms.push_back(r.misfit);
  CHECK(sur.misfit(to_coded(spec.free, x)) == Approx(overall_misfit(ms)).margin(0.03));
}

TEST_CASE("calibration finds known parameters and reports the one the curves cannot determine", "[calibration]") {
  const std::vector<double> truth{0.45, 120.0, 0.3, 0.5};
  auto spec = model_spec(truth, 80);
  ModelEvaluator ev(spec, 0.01);
  const auto r = calibrate(spec, {1}, ev);
  INFO(r.stop_reason);
  REQUIRE(r.best.size() == 4);
  CHECK(r.runs_used <= spec.budget_runs);
  CHECK(r.runs_used == ev.runs);
  CHECK(r.best_misfit < 0.02);
  CHECK(r.best[0] == Approx(truth[0]).margin(0.03));
  CHECK(r.best[1] == Approx(truth[1]).epsilon(0.10));
  CHECK(r.best[2] == Approx(truth[2]).margin(0.04));
  // restitution has no effect in the model: not identified, and its valley
  // spans a good part of its range instead of a false precise answer.
  REQUIRE(r.valley.identified.size() == 4);
  CHECK(r.valley.identified[0]);
  CHECK(r.valley.identified[2]);
  CHECK_FALSE(r.valley.identified[3]);
  CHECK(r.valley.upper[3] - r.valley.lower[3] > 0.25 * (0.9 - 0.2));
  CHECK(r.replicate_scatter >= 0.0);
  const std::string json = result_json(spec, r);
  CHECK(json.find("\"parameters\"") != std::string::npos);
  CHECK(json.find("\"budget_exhausted\": false") != std::string::npos);
}

TEST_CASE("a calibration whose budget runs out returns its best verified point and says so", "[calibration]") {
  const std::vector<double> truth{0.45, 120.0, 0.3, 0.5};
  auto spec = model_spec(truth, 12);  // 6 points at 2 tests: fewer than the 10 space-filling points
  ModelEvaluator ev(spec, 0.01);
  const auto r = calibrate(spec, {1}, ev);
  CHECK(r.budget_exhausted);
  CHECK(r.runs_used <= 12);
  REQUIRE_FALSE(r.best.empty());
  double best_seen = 1e300;
  for (const auto& e : r.history)
    if (std::isfinite(e.misfit)) best_seen = std::min(best_seen, e.misfit);
  CHECK(r.best_misfit == best_seen);  // the best verified point, not a prediction
  CHECK(result_json(spec, r).find("\"budget_exhausted\": true") != std::string::npos);
}

TEST_CASE("failed runs are recorded and the calibration goes on", "[calibration]") {
  const std::vector<double> truth{0.45, 120.0, 0.3, 0.5};
  auto spec = model_spec(truth, 60);
  ModelEvaluator ev(spec, 0.01);
  ev.fail_above_mu = 0.8;
  const auto r = calibrate(spec, {1}, ev);
  CHECK(r.failed_runs > 0);
  REQUIRE_FALSE(r.best.empty());
  CHECK(r.best[0] <= 0.8);
  CHECK(r.best[0] == Approx(truth[0]).margin(0.05));
}

TEST_CASE("direct mode lets NLopt drive the runs within the budget", "[calibration]") {
  const std::vector<double> truth{0.45, 120.0, 0.3, 0.5};
  auto spec = model_spec(truth, 60);
  spec.mode = Mode::direct;
  ModelEvaluator ev(spec, 0.0);
  const auto r = calibrate(spec, {1}, ev);
  CHECK(r.runs_used <= 60);
  REQUIRE_FALSE(r.best.empty());
  CHECK(r.best_misfit < 0.2);
  CHECK(r.surrogate.find("direct") != std::string::npos);
}
