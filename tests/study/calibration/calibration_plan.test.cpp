// The calibration's plan (study/calibration/calibration_plan.hpp): the
// budget's runs at the centre of the free bounds, who prepares packings,
// the spread over the bounds, and the wall time a point at a time.
#include "study/calibration/calibration_plan.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <fmt/core.h>

#include "study/design.hpp"

using namespace triaxcal;
using namespace triaxcal::study;

namespace {

// Two target tests (100 and 300 kPa), targets given as responses (no
// recordings needed), 300 spheres.
Design design_with(const std::string& free, int budget, const std::string& extra = "") {
  return design_from_text(fmt::format(R"(
[study]
name = "plan"
kind = "calibrate"
seeds = [1]
[base.material]
sliding_friction = 0.5
young_modulus_MPa = 100.0
[base.specimen]
diameter_mm = 15.0
height_mm = 30.0
particle_count = 300
psd = [[0.3, 0.0], [0.35, 0.5], [0.4, 1.0]]
[base.test]
axial_strain_rate_per_s = 2.0
final_axial_strain = 0.03
[base.run]
growth_steps = 1000
[calibration]
targets = {{ "100" = {{ phi_peak_deg = 35.0 }}, "300" = {{ phi_peak_deg = 33.0 }} }}
objective = "responses"
free = {{ {} }}
budget_runs = {}
replicate_seeds = 1
{}
)",
                                  free, budget, extra),
                      "plan.toml");
}

}  // namespace

TEST_CASE("a calibration plan costs its budget of runs at the centre of the free bounds", "[calibration][cost]") {
  const Design design = design_with(R"("material.sliding_friction" = [0.2, 0.8], "material.young_modulus_MPa" = [25.0, 400.0])", 10);
  const auto spec = calibration::read_calibration_spec(design);
  auto db = results_db::ResultsDb::open(":memory:");
  const auto plan = calibration::plan_calibration(design, spec, db);
  REQUIRE(plan.runs.size() == 10);
  CHECK(plan.runs_per_point == 2);
  // E spans a factor 16: searched in log space, its centre is 100 MPa.
  CHECK(plan.centre[0] == Approx(0.5));
  CHECK(plan.centre[1] == Approx(100.0));
  // E enters the packing: every run prepares its own.
  CHECK(plan.packing_follows_free);
  CHECK(plan.packings_prepared == 10);
  double sum = 0.0;
  for (const auto& r : plan.runs) {
    CHECK(r.growth_steps == 1000);
    sum += r.particle_steps();
  }
  CHECK(plan.particle_steps == Approx(sum));
  // The shear steps go as sqrt(E): E from 25 to 400 MPa spans them by 4.
  CHECK(plan.run_particle_steps_min < plan.runs.front().particle_steps());
  CHECK(plan.run_particle_steps_max > plan.runs.front().particle_steps());
  const auto at = [&](double e) {
    engine::TriaxialSpec s = calibration::spec_for(design, spec, spec.targets[0], {0.5, e}, 1);
    return static_cast<double>(estimate_run_cost(s, true).shear_steps);
  };
  CHECK(at(400.0) / at(25.0) == Approx(4.0).epsilon(2e-3));
}

TEST_CASE("with only the sliding friction free, the runs share their packings", "[calibration][cost]") {
  const Design design = design_with(R"("material.sliding_friction" = [0.2, 0.8])", 12);
  const auto spec = calibration::read_calibration_spec(design);
  auto db = results_db::ResultsDb::open(":memory:");
  const auto plan = calibration::plan_calibration(design, spec, db);
  CHECK_FALSE(plan.packing_follows_free);
  // One packing serves both pressures at seed 1, one more the replicate seed.
  CHECK(plan.packings_prepared == 2);
  CHECK(plan.runs.front().growth_steps == 1000);
  CHECK(plan.runs[1].growth_steps == 0);
  CHECK(plan.runs[10].growth_steps == 1000);  // the replicate seed's, among the budget's last two runs
  CHECK(plan.runs[11].growth_steps == 0);
  // The sliding friction changes no step.
  CHECK(plan.run_particle_steps_min == Approx(plan.run_particle_steps_max));

  // A stored packing is not prepared again.
  auto with_packing = results_db::ResultsDb::open(":memory:");
  with_packing.store_packing(packing_key(calibration::spec_for(design, spec, spec.targets[0], plan.centre, 1)), 300,
                             "# a packing\n");
  CHECK(calibration::plan_calibration(design, spec, with_packing).packings_prepared == 1);
}

TEST_CASE("a calibration's wall time runs a point's tests together, a point at a time", "[calibration][cost]") {
  const Design design = design_with(R"("material.young_modulus_MPa" = [25.0, 400.0])", 6);
  const auto spec = calibration::read_calibration_spec(design);
  auto db = results_db::ResultsDb::open(":memory:");
  const auto plan = calibration::plan_calibration(design, spec, db);
  const EngineThroughput t{1.0e7, 5.0e6, 1.0e7, 5.0e6};
  double one_core = 0.0, two_workers = 0.0;
  for (std::size_t r = 0; r < plan.runs.size(); r += 2) {
    const double a = run_seconds(plan.runs[r], t), b = run_seconds(plan.runs[r + 1], t);
    one_core += a + b;
    two_workers += std::max(a, b);
  }
  CHECK(calibration::calibration_wall_seconds(plan, t, 1) == Approx(one_core));
  CHECK(calibration::calibration_wall_seconds(plan, t, 2) == Approx(two_workers));
  // More workers than a point's runs do not help.
  CHECK(calibration::calibration_wall_seconds(plan, t, 8) == Approx(two_workers));

  const std::string text = calibration::calibration_plan_text(design, spec, plan, std::nullopt, 2);
  INFO(text);
  CHECK(text.find("at most 6 DEM runs") != std::string::npos);
  CHECK(text.find("2 at a time") != std::string::npos);
  CHECK(text.find(fmt::format("estimate runs=6 particle_steps={:.6g} wall_s=unknown workers=2", plan.particle_steps)) !=
        std::string::npos);
}

TEST_CASE("the plan says which budget binds, runs or particle-timesteps", "[calibration][cost][budget]") {
  const std::string free = R"("material.sliding_friction" = [0.2, 0.8], "material.young_modulus_MPa" = [25.0, 400.0])";
  auto db = results_db::ResultsDb::open(":memory:");
  const Design runs_only = design_with(free, 10);
  const auto full = calibration::plan_calibration(runs_only, calibration::read_calibration_spec(runs_only), db);
  REQUIRE(full.runs.size() == 10);
  CHECK_FALSE(full.particle_steps_bind);
  CHECK_THAT(calibration::calibration_plan_text(runs_only, calibration::read_calibration_spec(runs_only), full,
                                                std::nullopt, 1),
             Catch::Matchers::Contains("no budget in particle-timesteps"));

  // A particle-step budget of 65 % of the ten runs pays for six of them.
  const double budget = 0.65 * full.particle_steps;
  const Design tight = design_with(free, 10, fmt::format("budget_particle_steps = {:.17g}", budget));
  const auto tight_spec = calibration::read_calibration_spec(tight);
  const auto plan = calibration::plan_calibration(tight, tight_spec, db);
  CHECK(plan.particle_steps_bind);
  CHECK(plan.budget_runs_given == 10);
  CHECK(plan.budget_runs == 6);
  CHECK(plan.runs.size() == 6);
  CHECK(plan.particle_steps <= budget);
  // The runs cost nearly the same at the centre (each grows its packing), so a seventh would not fit.
  CHECK(plan.particle_steps + plan.runs.back().particle_steps() > budget);
  const std::string text = calibration::calibration_plan_text(tight, tight_spec, plan, std::nullopt, 1);
  INFO(text);
  CHECK_THAT(text, Catch::Matchers::Contains("(calibration.budget_particle_steps) binds"));
  CHECK_THAT(text, Catch::Matchers::Contains("at most 6 DEM runs"));
  CHECK_THAT(text, Catch::Matchers::Contains("estimate runs=6 "));

  // A generous one leaves the runs binding.
  const Design loose = design_with(free, 10, fmt::format("budget_particle_steps = {:.17g}", 3.0 * full.particle_steps));
  const auto loose_spec = calibration::read_calibration_spec(loose);
  const auto wide = calibration::plan_calibration(loose, loose_spec, db);
  CHECK_FALSE(wide.particle_steps_bind);
  CHECK(wide.runs.size() == 10);
  CHECK_THAT(calibration::calibration_plan_text(loose, loose_spec, wide, std::nullopt, 1),
             Catch::Matchers::Contains("10 runs (calibration.budget_runs) bind"));
}

TEST_CASE("the plan prints what a run costs at E's bounds and at the physical limit", "[calibration][cost][bounds]") {
  const Design design = design_with(R"("material.sliding_friction" = [0.2, 0.8], "material.young_modulus_MPa" = [25.0, 400.0])", 10);
  const auto spec = calibration::read_calibration_spec(design);
  auto db = results_db::ResultsDb::open(":memory:");
  const auto plan = calibration::plan_calibration(design, spec, db);
  // The sliding friction changes no step: only E is listed.
  REQUIRE(plan.bound_costs.size() == 1);
  const auto& e = plan.bound_costs.front();
  CHECK(e.key == "material.young_modulus_MPa");
  CHECK(e.at_lower < e.at_centre);
  CHECK(e.at_centre < e.at_upper);
  // extend_bounds may take E up to quartz's 95 GPa, dearer still.
  REQUIRE(e.upper_limit);
  CHECK(*e.upper_limit == Approx(95000.0));
  CHECK(e.at_upper_limit > e.at_upper);
  // Consolidation and growth aside, the shear steps go as sqrt(E): from
  // 400 MPa to 95 GPa, by sqrt(237.5) = 15.4.
  const auto shear = [&](double modulus) {
    return static_cast<double>(
        estimate_run_cost(calibration::spec_for(design, spec, spec.targets[0], {0.5, modulus}, 1), true).shear_steps);
  };
  CHECK(shear(95000.0) / shear(400.0) == Approx(std::sqrt(95000.0 / 400.0)).epsilon(2e-3));
  const std::string text = calibration::calibration_plan_text(design, spec, plan, std::nullopt, 1);
  INFO(text);
  CHECK_THAT(text, Catch::Matchers::Contains("material.young_modulus_MPa [25, 400] MPa: a run costs"));
  CHECK_THAT(text, Catch::Matchers::Contains("extend_bounds may widen the upper bound to 95000 MPa"));
}

TEST_CASE("a multi-fidelity plan runs its space-filling points on the small specimens first", "[calibration][cost][fidelity]") {
  // One free parameter: 4 (k + 1) = 8 space-filling points, 16 runs, fewer
  // than half of the 40 - 2 replicate runs' 19 points.
  const Design design = design_with(R"("material.sliding_friction" = [0.2, 0.8])", 40, "low_fidelity_particles = 100");
  const auto spec = calibration::read_calibration_spec(design);
  auto db = results_db::ResultsDb::open(":memory:");
  const auto plan = calibration::plan_calibration(design, spec, db);
  REQUIRE(plan.runs.size() == 40);
  CHECK(plan.low_fidelity_runs == 16);
  for (std::size_t i = 0; i < plan.runs.size(); ++i) CHECK(plan.runs[i].particles == (i < 16 ? 100 : 300));
  CHECK(plan.runs.front().particle_steps() < 0.5 * plan.runs.back().particle_steps());
  const std::string text = calibration::calibration_plan_text(design, spec, plan, std::nullopt, 2);
  CHECK_THAT(text, Catch::Matchers::Contains("multi-fidelity: the first 16 runs (8 space-filling points) on specimens of "
                                             "100 particles"));
  // A budget that leaves few points: the small specimens take at most half.
  const Design tight = design_with(R"("material.sliding_friction" = [0.2, 0.8])", 10, "low_fidelity_particles = 100");
  const auto tight_plan = calibration::plan_calibration(tight, calibration::read_calibration_spec(tight), db);
  CHECK(tight_plan.low_fidelity_runs == 4);  // (10 - 2) runs = 4 points left, 2 of them small
}
