// The [calibration] reader (study/calibration/calibration_spec.cpp): the
// budgets, extend_bounds and the warning for bounds beyond what the
// material can have.
#include <catch2/catch.hpp>
#include <fmt/core.h>

#include "engine/core/errors.hpp"
#include "study/calibration/calibration.hpp"
#include "study/calibration/run_cost.hpp"
#include "study/design.hpp"

using namespace triaxcal;
using namespace triaxcal::study;
using Catch::Matchers::Contains;

namespace {

// Targets given as responses (no recordings), 300 spheres; `extra` goes at
// the end of [calibration].
Design design_with(const std::string& free, const std::string& extra) {
  return design_from_text(fmt::format(R"([study]
name = "spec"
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
budget_runs = 10
replicate_seeds = 1
{}
)",
                                      free, extra),
                          "spec.toml");
}

const char* kFriction = R"("material.sliding_friction" = [0.2, 0.45])";

}  // namespace

TEST_CASE("budget_particle_steps and extend_bounds are read, with their defaults", "[calibration][budget]") {
  const auto plain = calibration::read_calibration_spec(design_with(kFriction, ""));
  CHECK_FALSE(plain.budget_particle_steps.has_value());
  CHECK(plain.extend_bounds);
  const auto set = calibration::read_calibration_spec(
      design_with(kFriction, "budget_particle_steps = 2.5e9\nextend_bounds = false"));
  REQUIRE(set.budget_particle_steps);
  CHECK(*set.budget_particle_steps == Approx(2.5e9));
  CHECK_FALSE(set.extend_bounds);
  // An integer count is a count too.
  const auto whole = calibration::read_calibration_spec(design_with(kFriction, "budget_particle_steps = 3000000000"));
  CHECK(*whole.budget_particle_steps == Approx(3.0e9));
}

TEST_CASE("bad budgets and extend_bounds are refused naming the file and key", "[calibration][budget]") {
  CHECK_THROWS_WITH(calibration::read_calibration_spec(design_with(kFriction, "budget_particle_steps = -4.0")),
                    Contains("spec.toml: calibration.budget_particle_steps") && Contains("positive"));
  CHECK_THROWS_WITH(calibration::read_calibration_spec(design_with(kFriction, "budget_particle_steps = \"lots\"")),
                    Contains("spec.toml: calibration.budget_particle_steps"));
  CHECK_THROWS_WITH(calibration::read_calibration_spec(design_with(kFriction, "extend_bounds = 1")),
                    Contains("spec.toml: calibration.extend_bounds must be true or false"));
  // Less than one point (both tests at the centre) cannot be spent.
  const Design design = design_with(kFriction, "");
  const auto spec = calibration::read_calibration_spec(design);
  const auto cost = calibration::run_particle_steps_model(design, spec);
  const double point = cost({0.325}, 0, calibration::Fidelity::high) + cost({0.325}, 1, calibration::Fidelity::high);
  CHECK_THROWS_WITH(calibration::read_calibration_spec(
                        design_with(kFriction, fmt::format("budget_particle_steps = {:.6g}", 0.5 * point))),
                    Contains("spec.toml: calibration.budget_particle_steps") && Contains("less than one point's"));
  CHECK_NOTHROW(calibration::read_calibration_spec(
      design_with(kFriction, fmt::format("budget_particle_steps = {:.6g}", 1.01 * point))));
}

TEST_CASE("bounds beyond the physical range are read with a warning naming the file and key", "[calibration][bounds]") {
  // The bounds' warnings (300 spheres also draw one per test for D/d50, specimen_size.test.cpp).
  const auto bound_warnings = [](const calibration::CalibrationSpec& spec) {
    std::vector<std::string> out;
    for (const auto& w : spec.warnings)
      if (w.find("calibration.free") != std::string::npos) out.push_back(w);
    return out;
  };
  const auto inside = calibration::read_calibration_spec(design_with(kFriction, ""));
  CHECK(bound_warnings(inside).empty());
  const auto soft = calibration::read_calibration_spec(
      design_with(R"("material.sliding_friction" = [0.2, 0.45], "material.young_modulus_MPa" = [25.0, 400.0])", ""));
  const auto warned = bound_warnings(soft);
  REQUIRE(warned.size() == 1);
  CHECK_THAT(warned[0], Contains("spec.toml: calibration.free: ") &&
                                   Contains("material.young_modulus_MPa bounds [25, 400] MPa") &&
                                   Contains("outside what the material can have"));
  // Bounds stay as given: a soft E is allowed.
  CHECK(soft.free[1].upper == Approx(400.0));
}

TEST_CASE("low_fidelity_particles is read, and refused where it cannot explore", "[calibration][fidelity]") {
  CHECK(calibration::read_calibration_spec(design_with(kFriction, "")).low_fidelity_particles == 0);
  const Design design = design_with(kFriction, "low_fidelity_particles = 100");
  const auto spec = calibration::read_calibration_spec(design);
  CHECK(spec.low_fidelity_particles == 100);
  // The small specimens' runs: the same inputs but the particle count, and
  // cheaper (fewer and larger spheres, a longer time step).
  const auto low = calibration::spec_for(design, spec, spec.targets[0], {0.3}, 1, calibration::Fidelity::low);
  const auto high = calibration::spec_for(design, spec, spec.targets[0], {0.3}, 1, calibration::Fidelity::high);
  CHECK(low.particle_count == 100);
  CHECK(high.particle_count == 300);
  CHECK(low.diameter == high.diameter);
  const auto cost = calibration::run_particle_steps_model(design, spec);
  CHECK(cost({0.3}, 0, calibration::Fidelity::low) < 0.5 * cost({0.3}, 0, calibration::Fidelity::high));

  CHECK_THROWS_WITH(calibration::read_calibration_spec(design_with(kFriction, "low_fidelity_particles = 300")),
                    Contains("spec.toml:") && Contains("calibration.low_fidelity_particles = 300 must be fewer than") &&
                        Contains("particle_count = 300"));
  CHECK_THROWS_WITH(
      calibration::read_calibration_spec(design_with(kFriction, "low_fidelity_particles = 100\nmode = \"direct\"")),
      Contains("calibration.low_fidelity_particles needs mode = \"surrogate\""));
  CHECK_THROWS_WITH(calibration::read_calibration_spec(design_with(kFriction, "low_fidelity_particles = 2.5")),
                    Contains("calibration.low_fidelity_particles") && Contains("must be an integer"));
}

TEST_CASE("calibrate --holdout replaces the design's held-out tests, refusing pressures no test has", "[calibration]") {
  auto spec = calibration::read_calibration_spec(design_with(kFriction, "holdout_kPa = [100]"));
  REQUIRE(spec.targets.size() == 2);
  CHECK(spec.targets[0].held_out);
  calibration::hold_out_pressures(spec, {300.0});
  CHECK_FALSE(spec.targets[0].held_out);
  CHECK(spec.targets[1].held_out);
  CHECK_THROWS_WITH(calibration::hold_out_pressures(spec, {250.0}),
                    Contains("--holdout 250: no test") && Contains("100, 300 kPa"));
  CHECK_THROWS_WITH(calibration::hold_out_pressures(spec, {100.0, 300.0}), Contains("leaves no test to fit"));
}
