// The cost model (study/cost_model.hpp): the estimated steps of a run
// against what the engine runs, the sqrt(E / p) rule at a fixed inertial
// number, the wall time of runs at a throughput and on several workers.
#include "study/cost_model.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "engine/protocol/triaxial_test.hpp"
#include "study/design.hpp"

using namespace triaxcal;

namespace {

// A base spec of tests/data/tiny_oat.toml: 300 spheres, 0.2 s a run.
engine::TriaxialSpec tiny_spec() {
  const study::Design d = study::read_design_file(std::string(TRIAXCAL_SOURCE_DIR) + "/tests/data/tiny_oat.toml");
  return study::expand_runs(d).front().spec;
}

// The shear steps at inertial number `inertial` (rate chosen for it), with
// the other inputs changed by `change`.
template <class Change>
double shear_steps_at(double inertial, Change change) {
  engine::TriaxialSpec s = tiny_spec();
  s.final_axial_strain = 0.15;
  change(s);
  // I is proportional to the rate: I at rate 1 gives the rate for `inertial`.
  s.axial_strain_rate = 1.0;
  s.axial_strain_rate = inertial / study::estimate_run_cost(s, true).inertial_number;
  return static_cast<double>(study::estimate_run_cost(s, true).shear_steps);
}

}  // namespace

TEST_CASE("the estimated time step and shear steps are those the engine runs", "[study][cost]") {
  engine::TriaxialSpec s = tiny_spec();
  // Below restitution 0.5 the engine shortens its step (time_step.hpp).
  s.material.restitution = GENERATE(0.5, 0.2);
  INFO("restitution " << s.material.restitution);
  const study::RunCost cost = study::estimate_run_cost(s, true);
  const engine::TriaxialResult r = engine::run_triaxial_test(s);
  CHECK(cost.time_step_s == Approx(r.time_step).epsilon(1e-12));
  CHECK(cost.shear_steps == r.shear_steps);
  CHECK(cost.shear_steps == static_cast<std::uint64_t>(std::ceil(s.final_axial_strain / (s.axial_strain_rate * r.time_step))));
  CHECK(cost.particles == static_cast<std::int64_t>(r.particles));
  CHECK(cost.growth_steps == static_cast<std::uint64_t>(s.growth_steps));
  CHECK(cost.inertial_number == Approx(s.axial_strain_rate * r.d50 * std::sqrt(s.material.density / s.confining_pressure)));

  // The consolidation the engine ran is whole windows of the model's length,
  // at least the four its criterion needs (two passes, two windows each).
  const std::uint64_t consolidation = r.preparation_steps - static_cast<std::uint64_t>(s.growth_steps);
  const std::uint64_t window = study::consolidation_window_steps(s);
  CHECK(consolidation % window == 0);
  CHECK(consolidation >= 4 * window);
}

TEST_CASE("another seed draws other diameters and so another time step", "[study][cost]") {
  engine::TriaxialSpec s = tiny_spec();
  const double dt1 = study::engine_time_step(s);
  s.seed = 2;
  const double dt2 = study::engine_time_step(s);
  CHECK(dt1 != dt2);
  CHECK(dt2 == Approx(dt1).epsilon(0.2));
}

TEST_CASE("the consolidation window is ten servo time constants, at least 50 steps", "[study][cost]") {
  engine::TriaxialSpec s = tiny_spec();
  s.servo.relaxation = 0.1;
  CHECK(study::consolidation_window_steps(s) == 100);
  s.servo.relaxation = 0.01;
  CHECK(study::consolidation_window_steps(s) == 1000);
  s.servo.relaxation = 0.5;
  CHECK(study::consolidation_window_steps(s) == 50);
  s.servo.relaxation = 0.1;
  CHECK(study::typical_consolidation_steps(s) ==
        static_cast<std::uint64_t>(std::llround(study::kTypicalConsolidationWindows * 100)));
  // Never more than the preparation budget leaves after the growth.
  s.max_preparation_steps = s.growth_steps + 250;
  CHECK(study::typical_consolidation_steps(s) == 250);
}

TEST_CASE("a stored packing takes the growth out of a run's cost", "[study][cost]") {
  const engine::TriaxialSpec s = tiny_spec();
  const study::RunCost grown = study::estimate_run_cost(s, true);
  const study::RunCost cached = study::estimate_run_cost(s, false);
  CHECK(cached.growth_steps == 0);
  CHECK(grown.particle_steps() - cached.particle_steps() == Approx(300.0 * s.growth_steps));
  CHECK(cached.shear_steps == grown.shear_steps);
}

TEST_CASE("at a fixed inertial number the shear steps grow as sqrt(E / p), whatever the size and density",
          "[study][cost]") {
  const double inertial = 1e-4;
  const double base = shear_steps_at(inertial, [](engine::TriaxialSpec&) {});
  REQUIRE(base > 1e4);  // rounding up stays far below the tolerance below
  CHECK(shear_steps_at(inertial, [](engine::TriaxialSpec& s) { s.material.young_modulus *= 4.0; }) / base ==
        Approx(2.0).epsilon(1e-3));
  CHECK(shear_steps_at(inertial, [](engine::TriaxialSpec& s) { s.confining_pressure *= 4.0; }) / base ==
        Approx(0.5).epsilon(1e-3));
  CHECK(shear_steps_at(inertial, [](engine::TriaxialSpec& s) {
          s.material.young_modulus *= 9.0;
          s.confining_pressure *= 9.0;
        }) / base ==
        Approx(1.0).epsilon(1e-3));
  // Particles twice as large (the same count in a cell twice as large) and
  // three times as dense take the same steps.
  CHECK(shear_steps_at(inertial, [](engine::TriaxialSpec& s) {
          s.diameter *= 2.0;
          s.height *= 2.0;
        }) / base ==
        Approx(1.0).epsilon(1e-3));
  CHECK(shear_steps_at(inertial, [](engine::TriaxialSpec& s) { s.material.density *= 3.0; }) / base ==
        Approx(1.0).epsilon(1e-3));
  // Halving I doubles them.
  CHECK(shear_steps_at(inertial / 2, [](engine::TriaxialSpec&) {}) / base == Approx(2.0).epsilon(1e-3));
}

TEST_CASE("a run's seconds are its growth and dense steps at their throughputs", "[study][cost]") {
  study::RunCost c;
  c.particles = 1000;
  c.growth_steps = 2000;
  c.consolidation_steps = 1000;
  c.shear_steps = 3000;
  const study::EngineThroughput t{2.0e6, 1.0e6, 1.0e6, 0.5e6};
  CHECK(study::run_seconds(c, t) == Approx(1000.0 * 2000 / 2.0e6 + 1000.0 * 4000 / 1.0e6));
  c.rolling_resistance = true;
  CHECK(study::run_seconds(c, t) == Approx(1000.0 * 2000 / 1.0e6 + 1000.0 * 4000 / 0.5e6));
}

TEST_CASE("runs on several workers: each goes to the first worker free", "[study][cost]") {
  CHECK(study::makespan_seconds({}, 2) == 0.0);
  CHECK(study::makespan_seconds({1.0, 1.0, 1.0}, 1) == Approx(3.0));
  CHECK(study::makespan_seconds({1.0, 1.0, 1.0}, 2) == Approx(2.0));
  CHECK(study::makespan_seconds({3.0, 1.0, 1.0, 1.0}, 2) == Approx(3.0));
  CHECK(study::makespan_seconds({1.0, 1.0, 1.0, 3.0}, 2) == Approx(4.0));
  CHECK(study::makespan_seconds({2.0, 2.0}, 8) == Approx(2.0));
}
