// The calibration loop on an analytic stand-in for the DEM (fast and exact):
// it must find known parameters, say which one the curves cannot determine,
// stop at its budget with the best verified point, and survive failed runs.
#include <catch2/catch.hpp>

#include <limits>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <random>

#include "engine/core/errors.hpp"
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
                                   const std::vector<std::uint64_t>& seeds, const std::string& origin,
                                   Fidelity fidelity) override {
    std::vector<Evaluation> out;
    for (const auto& v : points) {
      Evaluation e;
      e.values = v;
      e.origin = origin;
      e.fidelity = fidelity;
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
          // The small specimens (multi-fidelity) are a biased and noisier
          // version of the model: stronger, softer, as fewer and larger
          // grains across a specimen are.
          const bool low = fidelity == Fidelity::low;
          std::vector<double> at = v;
          if (low) at[0] *= 1.0 + low_fidelity_bias, at[1] *= 1.0 - low_fidelity_bias;
          r.particles = low ? 1000 : 4000;
          r.curve = model_curve(at, spec_.targets[static_cast<std::size_t>(t)].confining_pressure_kPa,
                                low ? 2.0 * noise_ : noise_, seed * 7919 + static_cast<std::uint64_t>(runs));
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
  std::vector<Evaluation> stored(const std::vector<int>&, const std::vector<std::uint64_t>&, Fidelity) override {
    return {};
  }
  int runs = 0;
  std::optional<double> fail_above_mu;
  double low_fidelity_bias = 0.0;  // relative shift of mu (up) and E (down) on the small specimens

 private:
  const CalibrationSpec& spec_;
  double noise_;
};

// A stand-in for the cost model: a run's particle-timesteps grow as
// sqrt(E) (the shear steps at a fixed inertial number, docs/design.md
// section 7), the 50 kPa test dearer than the 200 kPa one as sqrt(1/p).
double model_run_steps(const std::vector<double>& values, int target, Fidelity = Fidelity::high) {
  return 1.0e6 * std::sqrt(values[1] / 100.0) * (target == 0 ? 2.0 : 1.0);
}

// The model's three effective parameters (mu, E, mu_r), mu bounded by
// [0.1, mu_upper].
CalibrationSpec three_parameter_spec(const std::vector<double>& truth, double mu_upper, int budget) {
  auto s = model_spec({truth[0], truth[1], truth[2], 0.5}, budget);
  s.free = {{"material.sliding_friction", 0.1, mu_upper, false},
            {"material.young_modulus_MPa", 20.0, 400.0, true},
            {"material.rolling_friction", 0.0, 0.6, false}};
  return s;
}

}  // namespace

TEST_CASE("keys on a bound follow the one rule in the search's own coded space", "[calibration][bounds]") {
  const auto spec = model_spec({0.5, 100.0, 0.2, 0.5}, 40);
  // E in [20, 400] is coded in log space: 390 MPa is 0.017 from the upper
  // end there (0.053 in linear units), 385 MPa 0.026.
  CHECK(keys_on_bound(spec.free, {0.5, 390.0, 0.3, 0.5}) == std::vector<std::string>{"material.young_modulus_MPa"});
  CHECK(keys_on_bound(spec.free, {0.5, 385.0, 0.3, 0.5}).empty());
  // mu in [0.1, 1]: within 0.009 of an end (1 % of the width) is on it.
  CHECK(keys_on_bound(spec.free, {0.108, 100.0, 0.3, 0.5}) == std::vector<std::string>{"material.sliding_friction"});
  CHECK(keys_on_bound(spec.free, {0.11, 100.0, 0.3, 0.5}).empty());
  CHECK(keys_on_bound(spec.free, {0.3, 100.0, 0.0, 0.9}) ==
        std::vector<std::string>{"material.rolling_friction", "material.restitution"});
}

TEST_CASE("values beyond the physical range are listed with the range and its source", "[calibration][bounds]") {
  // mu [0.1, 0.5], E [70, 95] GPa and mu_r [0, 0.5] are quartz's
  // (parameter_table.cpp); platen friction, a property of the apparatus,
  // declares none, so is never listed.
  const std::vector<FreeParameter> free = {{"material.sliding_friction", 0.1, 0.9, false},
                                           {"material.young_modulus_MPa", 20.0, 4.0e5, true},
                                           {"material.rolling_friction", 0.0, 0.9, false},
                                           {"boundary.platen_friction", 0.0, 1.0, false}};
  CHECK(beyond_physical_range(free, {0.5, 80000.0, 0.5, 1.0}).empty());  // on the physical limits: within
  // A softened E (88 MPa) is the usual numerical lever, not a claim about
  // the grains: not listed; an E stiffer than quartz's is.
  const auto beyond = beyond_physical_range(free, {0.73, 88.0, 0.3, 1.0});
  REQUIRE(beyond.size() == 1);
  CHECK(beyond[0].key == "material.sliding_friction");
  CHECK(beyond[0].value == 0.73);
  CHECK(beyond[0].physical_max == 0.5);
  CHECK_FALSE(beyond[0].source.empty());
  const auto stiff = beyond_physical_range(free, {0.3, 2.0e5, 0.6, 1.0});
  REQUIRE(stiff.size() == 2);
  CHECK(stiff[0].key == "material.young_modulus_MPa");
  CHECK(stiff[0].physical_max == 95000.0);
  CHECK(stiff[1].key == "material.rolling_friction");
  CHECK_THROWS(beyond_physical_range(free, {0.5}));
}

TEST_CASE("an answer is held beyond the physical range only when its whole valley is", "[calibration][bounds]") {
  CalibrationResult r;
  r.free = {{"material.sliding_friction", 0.1, 0.9, false}, {"material.rolling_friction", 0.0, 0.9, false}};
  r.best = {0.54, 0.62};
  // Without a valley the value alone cannot say how far the recordings pin it.
  auto beyond = beyond_physical_range(r);
  REQUIRE(beyond.size() == 2);
  CHECK_FALSE(beyond[0].valley);
  CHECK_FALSE(beyond[0].whole_valley_beyond);
  // mu 0.54 with a valley reaching back to 0.46: the recordings cannot tell
  // it from quartz's 0.5; mu_r 0.62 whose valley starts at 0.55: beyond.
  r.valley.samples = 20;
  r.valley.lower = {0.46, 0.55};
  r.valley.upper = {0.66, 0.71};
  beyond = beyond_physical_range(r);
  REQUIRE(beyond.size() == 2);
  REQUIRE(beyond[0].valley);
  CHECK((*beyond[0].valley)[0] == 0.46);
  CHECK_FALSE(beyond[0].whole_valley_beyond);
  CHECK(beyond[1].whole_valley_beyond);
  // Below a range that is not numerical: the valley's top must be below it.
  r.best = {0.05, 0.3};
  r.free[0].lower = 0.0;
  r.valley.lower = {0.02, 0.2};
  r.valley.upper = {0.09, 0.4};
  beyond = beyond_physical_range(r);
  REQUIRE(beyond.size() == 1);
  CHECK(beyond[0].whole_valley_beyond);
  r.valley.upper = {0.12, 0.4};
  CHECK_FALSE(beyond_physical_range(r).at(0).whole_valley_beyond);
  // The valley of the finding's own key: the first parameter within its
  // range, the second beyond with its valley beyond.
  r.best = {0.3, 0.7};
  r.valley.lower = {0.05, 0.62};
  r.valley.upper = {0.35, 0.8};
  beyond = beyond_physical_range(r);
  REQUIRE(beyond.size() == 1);
  CHECK(beyond[0].key == "material.rolling_friction");
  CHECK((*beyond[0].valley)[0] == 0.62);
  CHECK(beyond[0].whole_valley_beyond);
  // An empty valley as valley() leaves it (no sample inside: infinite ends).
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  r.valley.samples = 0;
  r.valley.lower = {kInfinity, kInfinity};
  r.valley.upper = {-kInfinity, -kInfinity};
  beyond = beyond_physical_range(r);
  REQUIRE(beyond.size() == 1);
  CHECK_FALSE(beyond[0].valley);
  CHECK_FALSE(beyond[0].whole_valley_beyond);
}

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
  auto evs = ev.evaluate(pts, {0, 1}, {1}, "test", Fidelity::high);
  std::vector<std::vector<double>> grids;
  for (const auto& t : spec.targets) grids.push_back(strain_grid(t, 0.1, spec.grid_points));
  CurveSurrogate sur(spec, {0, 1}, grids);
  REQUIRE(sur.fit(evs));
  CHECK(sur.terms() == 15);  // 1 + 4 + 4 + 6: the full quadratic
  // The surrogate's misfit at a fresh point is close to the model's.
  const std::vector<double> x{0.6, 150.0, 0.25, 0.5};
  const auto e = ev.evaluate({x}, {0, 1}, {1}, "test", Fidelity::high).front();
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

TEST_CASE("a budget in particle-timesteps stops the search before a point it cannot pay for", "[calibration][budget]") {
  const std::vector<double> truth{0.45, 120.0, 0.3, 0.5};
  auto spec = model_spec(truth, 1000);  // the runs do not bind
  // About 14 points at the centre (E 89 MPa: 2.8e6 a point), fewer where E is stiffer.
  spec.budget_particle_steps = 4.0e7;
  ModelEvaluator ev(spec, 0.01);
  CalibrateOptions o;
  o.run_particle_steps = model_run_steps;
  const auto r = calibrate(spec, {1}, ev, o);
  INFO(r.stop_reason);
  CHECK(r.budget_exhausted);
  CHECK_THAT(r.stop_reason, Catch::Matchers::Contains("particle-timesteps"));
  CHECK(r.runs_used < 1000);
  // What it spent is what the cost model says its runs cost, within the budget.
  double spent = 0.0, dearest_point = 0.0;
  for (const auto& e : r.history)
    for (const auto& run : e.runs) spent += model_run_steps(e.values, run.target);
  CHECK(r.particle_steps_used == Approx(spent));
  CHECK(r.particle_steps_used <= *spec.budget_particle_steps);
  // It stopped because the next point (and the answer's replicates, kept
  // back) would not fit, not sooner: what is left is less than the dearest
  // point and its replicates cost (E at 400 MPa).
  dearest_point = model_run_steps({0, 400.0}, 0) + model_run_steps({0, 400.0}, 1);
  CHECK(*spec.budget_particle_steps - r.particle_steps_used < 2.0 * dearest_point);
  // The replicates at the answer were paid for first.
  CHECK(r.replicate_scatter >= 0.0);
  const auto j = nlohmann::json::parse(result_json(spec, r));
  CHECK(j["budget_particle_steps"].get<double>() == Approx(4.0e7));
  CHECK(j["particle_steps_used"].get<double>() == Approx(spent));

  // Without a cost model the budget cannot be held: refused.
  ModelEvaluator ev2(spec, 0.01);
  CHECK_THROWS_AS(calibrate(spec, {1}, ev2), engine::InputError);
}

TEST_CASE("an answer on a bound widens it toward the physical range and the search ends off it",
          "[calibration][bounds]") {
  // The truth's mu, 0.45, lies beyond the upper bound 0.35, inside quartz's 0.1-0.5.
  const std::vector<double> truth{0.45, 120.0, 0.3};
  auto spec = three_parameter_spec(truth, 0.35, 160);
  ModelEvaluator ev(spec, 0.01);
  const auto r = calibrate(spec, {1}, ev);
  INFO(r.stop_reason);
  for (const auto& n : r.notes) UNSCOPED_INFO(n);
  REQUIRE_FALSE(r.bound_extensions.empty());
  const auto& x = r.bound_extensions.front();
  CHECK(x.key == "material.sliding_friction");
  CHECK(x.side == "upper");
  CHECK(x.old_bound == Approx(0.35));
  CHECK(x.new_bound > truth[0]);
  CHECK(r.free[0].upper == Approx(r.bound_extensions.back().new_bound));
  CHECK(r.best[0] == Approx(truth[0]).margin(0.03));
  CHECK(r.on_bound.empty());
  CHECK(r.runs_used <= spec.budget_runs);
  CHECK(std::any_of(r.notes.begin(), r.notes.end(), [](const std::string& n) {
    return n.find("material.sliding_friction") != std::string::npos && n.find("bound moved from 0.35") != std::string::npos;
  }));
  // calibration.json lists the extension and no parameter on a bound.
  const auto j = nlohmann::json::parse(result_json(spec, r));
  REQUIRE(j["bound_extensions"].is_array());
  CHECK(j["bound_extensions"][0]["key"] == "material.sliding_friction");
  CHECK(j["bound_extensions"][0]["side"] == "upper");
  CHECK(j["bound_extensions"][0]["old_bound"].get<double>() == Approx(0.35));
  CHECK(j["bound_extensions"][0]["new_bound"].get<double>() == Approx(x.new_bound));
  CHECK(j["on_bound"] == nlohmann::json::array());
  CHECK(j["extend_bounds"] == true);
  CHECK(j["free"][0]["upper"].get<double>() == Approx(r.free[0].upper));

  // With extend_bounds off, the same search ends on the bound and says so.
  spec.extend_bounds = false;
  ModelEvaluator held(spec, 0.01);
  const auto h = calibrate(spec, {1}, held);
  CHECK(h.bound_extensions.empty());
  CHECK(h.best[0] == Approx(0.35).margin(0.005));
  CHECK(h.on_bound == std::vector<std::string>{"material.sliding_friction"});
  CHECK(nlohmann::json::parse(result_json(spec, h))["on_bound"] == nlohmann::json::array({"material.sliding_friction"}));
  CHECK(std::any_of(h.notes.begin(), h.notes.end(),
                    [](const std::string& n) { return n.find("extend_bounds = false") != std::string::npos; }));
}

TEST_CASE("a bound at the physical limit is not widened and stays listed on a bound", "[calibration][bounds]") {
  // mu beyond what quartz contacts can have (0.7 > 0.5): the bound widens
  // to 0.5 once, and the answer stays there.
  const std::vector<double> truth{0.7, 120.0, 0.3};
  auto spec = three_parameter_spec(truth, 0.35, 160);
  ModelEvaluator ev(spec, 0.01);
  const auto r = calibrate(spec, {1}, ev);
  INFO(r.stop_reason);
  REQUIRE(r.bound_extensions.size() == 1);
  CHECK(r.bound_extensions[0].new_bound == Approx(0.5));
  CHECK(r.bound_extensions[0].at_limit);
  CHECK(r.best[0] == Approx(0.5).margin(0.005));
  CHECK(r.on_bound == std::vector<std::string>{"material.sliding_friction"});
  CHECK(std::any_of(r.notes.begin(), r.notes.end(),
                    [](const std::string& n) { return n.find("physical limit 0.5") != std::string::npos; }));
}

TEST_CASE("the surrogate tells the small specimens' bias from the large specimens' surface", "[calibration][fidelity]") {
  const std::vector<double> truth{0.45, 120.0, 0.3};
  const auto spec = three_parameter_spec(truth, 1.0, 200);
  ModelEvaluator ev(spec, 0.0);
  ev.low_fidelity_bias = 0.3;
  // Points about the truth (coded half-width 0.4), where a quadratic
  // follows the model closely: what is left is the bias.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-0.4, 0.4);
  const auto at_truth = to_coded(spec.free, truth);
  const auto near_truth = [&] {
    std::vector<double> c = at_truth;
    for (double& x : c) x += u(rng);
    return from_coded(spec.free, c);
  };
  std::vector<std::vector<double>> low, high;
  for (int i = 0; i < 16; ++i) low.push_back(near_truth());
  for (int i = 0; i < 6; ++i) high.push_back(near_truth());
  auto evs = ev.evaluate(low, {0, 1}, {1}, "space-filling", Fidelity::low);
  std::vector<std::vector<double>> grids;
  for (const auto& t : spec.targets) grids.push_back(strain_grid(t, 0.1, spec.grid_points));

  // The small specimens alone: their surface has its minimum elsewhere, so
  // the truth fits badly there.
  CurveSurrogate small_only(spec, {0, 1}, grids);
  REQUIRE(small_only.fit(evs));
  const double biased = small_only.misfit(at_truth);
  CHECK(biased > 0.03);

  // With a few large-specimen points, the fidelity terms take the bias up
  // and the prediction is the large specimens': the truth fits closely.
  for (auto& e : ev.evaluate(high, {0, 1}, {1}, "surrogate", Fidelity::high)) evs.push_back(e);
  CurveSurrogate both(spec, {0, 1}, grids);
  REQUIRE(both.fit(evs));
  CHECK_THAT(both.description(), Catch::Matchers::Contains("16 of them on the small specimens"));
  CHECK_THAT(both.description(), Catch::Matchers::Contains("products with the linear terms"));
  CHECK(both.misfit(at_truth) < 0.1 * biased);
  CHECK(both.misfit(at_truth) < 0.01);
}

TEST_CASE("a multi-fidelity calibration explores on small specimens and answers on the design's",
          "[calibration][fidelity]") {
  const std::vector<double> truth{0.45, 120.0, 0.3};
  auto spec = three_parameter_spec(truth, 1.0, 90);
  spec.low_fidelity_particles = 1000;
  ModelEvaluator ev(spec, 0.01);
  ev.low_fidelity_bias = 0.15;
  const auto r = calibrate(spec, {1}, ev);
  INFO(r.stop_reason);
  REQUIRE(r.best.size() == 3);
  // 4 (k + 1) = 16 space-filling points on the small specimens, 2 tests each.
  CHECK(r.low_fidelity_runs == 32);
  int low_points = 0;
  for (const auto& e : r.history) {
    if (e.origin == "space-filling") CHECK(e.fidelity == Fidelity::low);
    if (e.fidelity == Fidelity::low) ++low_points;
  }
  CHECK(low_points == 16);
  // The answer is a point verified on the design's specimens, whatever a
  // small specimen scored.
  const auto answer = std::find_if(r.history.begin(), r.history.end(), [&](const Evaluation& e) {
    return e.values == r.best && e.fidelity == Fidelity::high && e.misfit == r.best_misfit;
  });
  CHECK(answer != r.history.end());
  CHECK(r.runs_used <= spec.budget_runs);
  // The answer is the large specimens' truth, not the small ones' biased
  // optimum (mu 15 % lower, E 15 % higher there).
  CHECK(r.best[0] == Approx(truth[0]).margin(0.03));
  CHECK(r.best[1] == Approx(truth[1]).epsilon(0.10));
  CHECK(r.best[2] == Approx(truth[2]).margin(0.04));
  CHECK(r.best_misfit < 0.03);
  const auto j = nlohmann::json::parse(result_json(spec, r));
  CHECK(j["fidelity"]["low_fidelity_particles"] == 1000);
  CHECK(j["fidelity"]["low_fidelity_runs"] == 32);
  CHECK(j["history"][0]["fidelity"] == "low");
}

namespace {

// At the design's seed (1) the "lucky" point's runs come out as the
// truth's, as one packing's luck can make a wrong point look right; at any
// other seed every point gives its own curves.
bool same_values(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::abs(a[i] - b[i]) > 1e-9 * std::max(1.0, std::abs(a[i]))) return false;
  return true;
}

class LuckyEvaluator final : public Evaluator {
 public:
  LuckyEvaluator(ModelEvaluator& inner, std::vector<double> lucky, std::vector<double> truth)
      : inner_(inner), lucky_(std::move(lucky)), truth_(std::move(truth)) {}
  std::vector<Evaluation> evaluate(const std::vector<std::vector<double>>& points, const std::vector<int>& targets,
                                   const std::vector<std::uint64_t>& seeds, const std::string& origin,
                                   Fidelity fidelity) override {
    std::vector<Evaluation> out;
    for (const auto& v : points) {
      const bool lucky = seeds == std::vector<std::uint64_t>{1} && std::abs(v[0] - lucky_[0]) < 1e-9;
      auto e = inner_.evaluate({lucky ? truth_ : v}, targets, seeds, origin, fidelity).front();
      e.values = v;
      if (fail_selection_of && seeds == std::vector<std::uint64_t>{2001} && std::abs(v[0] - *fail_selection_of) < 1e-9)
        for (auto& run : e.runs) {
          run.ok = false;
          run.error = "particle escaped";
        }
      out.push_back(std::move(e));
    }
    return out;
  }
  std::vector<Evaluation> stored(const std::vector<int>&, const std::vector<std::uint64_t>&, Fidelity) override {
    return {};
  }
  std::optional<double> fail_selection_of;  // the mu of a point whose runs fail at the selection seed

 private:
  ModelEvaluator& inner_;
  std::vector<double> lucky_, truth_;
};

}  // namespace

TEST_CASE("finalists compete with the search's luckiest point at a packing none was searched on",
          "[calibration][finalists]") {
  const std::vector<double> truth{0.5, 100.0, 0.2};
  const std::vector<double> lucky{0.8, 100.0, 0.2};
  auto spec = three_parameter_spec(truth, 0.9, 40);
  ModelEvaluator model(spec, 0.0);
  LuckyEvaluator ev(model, lucky, truth);
  CalibrateOptions o;
  o.initial_points = {lucky, truth};  // the lucky point first: the search's best on a tie
  SECTION("without finalists the lucky point is the answer") {
    const auto r = calibrate(spec, {1}, ev, o);
    REQUIRE_FALSE(r.best.empty());
    CHECK(r.best[0] == Approx(lucky[0]));
  }
  SECTION("with the truth a finalist, the selection seed exposes the lucky point") {
    o.finalists = {truth};
    const auto r = calibrate(spec, {1}, ev, o);
    REQUIRE_FALSE(r.best.empty());
    CHECK(r.best[0] == Approx(truth[0]).margin(1e-9));
    CHECK(r.best_misfit == Approx(0.0).margin(1e-12));
    const bool noted = std::any_of(r.notes.begin(), r.notes.end(), [](const std::string& n) {
      return n.find("selection seed 2001") != std::string::npos && n.find("the answer: finalist 1") != std::string::npos;
    });
    CHECK(noted);
    // The selection runs are not search points: no finite misfit of theirs in the history.
    for (const auto& e : r.history)
      if (e.origin == "selection") CHECK_FALSE(std::isfinite(e.misfit));
    // The replicates judge the finalist.
    const auto replicate = std::find_if(r.history.begin(), r.history.end(),
                                        [](const Evaluation& e) { return e.origin == "replicate"; });
    REQUIRE(replicate != r.history.end());
    CHECK(replicate->values[0] == Approx(truth[0]).margin(1e-9));
    CHECK(r.runs_used <= spec.budget_runs);
  }
  SECTION("a finalist beyond the margin of the search's best is not run again and its runs go to the search") {
    const std::vector<double> far{0.25, 300.0, 0.05};
    o.initial_points.push_back(far);  // evaluated first, as a diagnosis's joint fits are
    o.finalists = {far};
    const auto search_points = [](const CalibrationResult& r) {
      return std::count_if(r.history.begin(), r.history.end(), [](const Evaluation& e) {
        return e.origin != "selection" && e.origin != "replicate" && e.origin != "given";
      });
    };
    const auto every = calibrate(spec, {1}, ev, o);  // no margin: the far finalist is run
    CHECK(std::any_of(every.history.begin(), every.history.end(),
                      [](const Evaluation& e) { return e.origin == "selection"; }));
    o.finalist_margin = 0.01;
    const auto r = calibrate(spec, {1}, ev, o);
    REQUIRE_FALSE(r.best.empty());
    const auto far_eval = std::find_if(r.history.begin(), r.history.end(),
                                       [&](const Evaluation& e) { return std::abs(e.values[0] - far[0]) < 1e-9; });
    REQUIRE(far_eval != r.history.end());
    REQUIRE(far_eval->misfit > r.best_misfit + 0.01);  // the premise: it is beyond the margin
    CHECK(std::none_of(r.history.begin(), r.history.end(), [](const Evaluation& e) { return e.origin == "selection"; }));
    CHECK(std::any_of(r.notes.begin(), r.notes.end(), [](const std::string& n) {
      return n.find("not run at the selection seed") != std::string::npos && n.find("finalist 1") != std::string::npos;
    }));
    CHECK(r.runs_used <= spec.budget_runs);
    // On a budget that ends both searches, the runs the far finalist did not
    // take go to search points.
    spec.budget_runs = 24;
    o.finalist_margin = std::numeric_limits<double>::infinity();
    const auto tight_every = calibrate(spec, {1}, ev, o);
    o.finalist_margin = 0.01;
    const auto tight = calibrate(spec, {1}, ev, o);
    INFO(tight_every.stop_reason << " / " << tight.stop_reason);
    REQUIRE(tight_every.stop_reason.find("budget") != std::string::npos);
    REQUIRE(tight.stop_reason.find("budget") != std::string::npos);
    CHECK(search_points(tight) > search_points(tight_every));
  }
  SECTION("a finalist within the margin is run, also after it was the search's best for a while") {
    // The finalist is the only given point: the search's best until the
    // search finds better, then a contender again. Its selection runs stay
    // reserved all along, so the choice is made, not skipped for want of
    // budget, on a budget the search spends to the end.
    const std::vector<double> near{0.56, 115.0, 0.26};
    o.initial_points = {near};
    o.finalists = {near};
    o.finalist_margin = 10.0;
    spec.budget_runs = 24;
    const auto r = calibrate(spec, {1}, ev, o);
    REQUIRE_FALSE(r.best.empty());
    for (const auto& n : r.notes) UNSCOPED_INFO(n);
    REQUIRE_FALSE(same_values(r.best, near));  // the premise: the search found better
    CHECK(std::any_of(r.history.begin(), r.history.end(), [](const Evaluation& e) { return e.origin == "selection"; }));
    CHECK(std::none_of(r.notes.begin(), r.notes.end(),
                       [](const std::string& n) { return n.find("no budget left to choose") != std::string::npos; }));
    CHECK(r.runs_used <= spec.budget_runs);
  }
  SECTION("a negative margin is refused") {
    o.finalist_margin = -0.1;
    CHECK_THROWS_AS(calibrate(spec, {1}, ev, o), triaxcal::engine::InputError);
  }
  SECTION("a finalist that is the search's best costs no selection run") {
    o.initial_points = {truth};
    o.finalists = {truth};
    const auto r = calibrate(spec, {1}, ev, o);
    CHECK(std::none_of(r.history.begin(), r.history.end(), [](const Evaluation& e) { return e.origin == "selection"; }));
  }
  SECTION("a finalist whose selection run fails is out") {
    o.finalists = {truth};
    ev.fail_selection_of = truth[0];
    const auto r = calibrate(spec, {1}, ev, o);
    REQUIRE_FALSE(r.best.empty());
    CHECK(r.best[0] == Approx(lucky[0]));
    SECTION("and the search's best is kept when its own fails") {
      ev.fail_selection_of = lucky[0];
      const auto again = calibrate(spec, {1}, ev, o);
      CHECK(again.best[0] == Approx(lucky[0]));
      CHECK(std::any_of(again.notes.begin(), again.notes.end(), [](const std::string& n) {
        return n.find("its own selection run failed") != std::string::npos;
      }));
    }
  }
}
