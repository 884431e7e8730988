// Isotropic consolidation (engine/protocol/consolidation.cpp and its use in
// triaxial_test.cpp): the monitor's rules, the servo and time step it relies
// on at low restitution, and whole runs that must reach sigma3 on every wall
// within a bounded number of steps, or fail early saying why.
#include "engine/protocol/consolidation.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <regex>
#include <string>

#include "engine/core/errors.hpp"
#include "engine/protocol/specimen.hpp"
#include "engine/protocol/time_step.hpp"
#include "engine/protocol/triaxial_test.hpp"
#include "engine/walls/servo.hpp"

using namespace triaxcal::engine;
using Catch::Matchers::Contains;

namespace {

using Reading = ConsolidationMonitor::WallReading;

ConsolidationMonitor three_walls(long window, std::uint64_t patience) {
  ConsolidationCriteria c;
  c.target_stress = 100.0e3;
  c.tolerance = 0.01;
  c.window_steps = window;
  c.contact_patience = {patience, patience, patience};
  return ConsolidationMonitor({"bottom_platen", "top_platen", "x_min"}, c);
}

std::vector<Reading> readings(double a, double b, double c, int contacts = 5) {
  return {{a, contacts, 0.01}, {b, contacts, 0.01}, {c, contacts, 0.01}};
}

// The consolidation runs: 20 x 40 mm cylinders and a 29 mm box of spheres
// with rough platens, sand-like grains at E = 100 MPa.
TriaxialSpec specimen(SpecimenShape shape, int count, double porosity, double restitution) {
  TriaxialSpec s = TriaxialSpec::from_table_defaults();
  s.material.young_modulus = 1.0e8;
  s.material.sliding_friction = 0.5;
  s.material.rolling_friction = 0.0;
  s.material.restitution = restitution;
  s.shape = shape;
  s.diameter = shape == SpecimenShape::box ? 0.029 : 0.020;
  s.height = shape == SpecimenShape::box ? 0.029 : 0.040;
  s.particle_count = count;
  s.porosity = porosity;
  s.psd = {{0.25e-3, 0.0}, {0.35e-3, 0.5}, {0.5e-3, 1.0}};
  s.platen_friction = 0.6;  // the end_restraint entry of the diagnosis catalog
  s.lateral_rings = 8;
  s.final_axial_strain = 0.001;  // the checks look at the start of shear
  s.measurement = StrainMeasurement::global;
  s.output_rows = 10;
  return s;
}

// Consolidation (both passes) must end within this many steps: about ten
// times what these specimens take (1 000 - 3 500), a twentieth of the
// default budget of 400 000 that the failing runs used up.
constexpr long kConsolidationStepBound = 20000;

TriaxialResult consolidate_within_bound(TriaxialSpec s) {
  s.max_preparation_steps = s.growth_steps + kConsolidationStepBound;
  return run_triaxial_test(s);
}

std::uint64_t consolidation_steps(const TriaxialSpec& s, const TriaxialResult& r) {
  return r.preparation_steps - static_cast<std::uint64_t>(s.growth_steps);
}

// sigma3 on every wall as the run left consolidation (the monitor's window
// means), and, measured apart from the walls' window means, at the start of
// shear: the platens' and the lateral walls' instantaneous mean stresses and
// the Love-Weber stress of the middle part from its contact forces.
void check_isotropic_at(double sigma3_kPa, const TriaxialResult& r, double love_weber_tolerance) {
  for (std::size_t w = 0; w < r.consolidated_wall_stress.size(); ++w) {
    CAPTURE(w, r.consolidated_wall_stress[w]);
    CHECK(r.consolidated_wall_stress[w] / 1e3 == Approx(sigma3_kPa).epsilon(0.01));
  }
  const ShearRow& start = r.rows.front();
  CAPTURE(start.sigma1_kPa, start.sigma3_kPa, start.middle_mean_stress_kPa, start.middle_deviator_kPa);
  CHECK(start.sigma1_kPa == Approx(sigma3_kPa).epsilon(0.02));
  CHECK(start.sigma3_kPa == Approx(sigma3_kPa).epsilon(0.02));
  CHECK(start.middle_mean_stress_kPa == Approx(sigma3_kPa).epsilon(love_weber_tolerance));
  CHECK(std::abs(start.middle_deviator_kPa) <= 2.0 * love_weber_tolerance * sigma3_kPa);
}

}  // namespace

TEST_CASE("consolidation ends after two successive windows with every wall within the tolerance", "[consolidation]") {
  ConsolidationMonitor m = three_walls(10, 1000);
  for (int s = 1; s < 20; ++s) REQUIRE(m.add_step(readings(100.5e3, 99.5e3, 100.0e3)) == ConsolidationMonitor::State::running);
  CHECK(m.add_step(readings(100.5e3, 99.5e3, 100.0e3)) == ConsolidationMonitor::State::consolidated);
  CHECK(m.windows_done() == 2);
  CHECK(m.window_means()[0] == Approx(100.5e3));

  // A fixed wall 1.5 % off keeps it running however long the servo walls hold.
  ConsolidationMonitor off = three_walls(10, 1000);
  for (int s = 0; s < 500; ++s) off.add_step(readings(100.0e3, 100.0e3, 98.5e3));
  CHECK(off.state() == ConsolidationMonitor::State::running);
  CHECK_THAT(off.window_means_text(), Contains("x_min=98.5kPa"));

  // Windows in and out of the tolerance by turns are never two in a row.
  ConsolidationMonitor alternating = three_walls(10, 1000);
  for (int s = 0; s < 400; ++s) {
    const double x = (s / 10) % 2 == 0 ? 100.0e3 : 102.0e3;
    alternating.add_step(readings(100.0e3, 100.0e3, x));
  }
  CHECK(alternating.state() == ConsolidationMonitor::State::running);
}

TEST_CASE("a wall without particles ends consolidation once its patience is spent, naming the wall", "[consolidation]") {
  ConsolidationMonitor m = three_walls(10, 50);
  std::vector<Reading> r = readings(100.0e3, 100.0e3, 0.0);
  r[2].contacts = 0;
  // A contact part way resets the count.
  for (int s = 1; s <= 30; ++s) REQUIRE(m.add_step(r) == ConsolidationMonitor::State::running);
  r[2].contacts = 1;
  REQUIRE(m.add_step(r) == ConsolidationMonitor::State::running);
  r[2].contacts = 0;
  for (int s = 1; s <= 50; ++s) REQUIRE(m.add_step(r) == ConsolidationMonitor::State::running);
  CHECK(m.add_step(r) == ConsolidationMonitor::State::unreachable);
  CHECK_THAT(m.reason(), Contains("x_min") && Contains("touched no particle for 51 steps"));

  // A wall that has crossed the specimen (a ring past the axis) ends it at once.
  ConsolidationMonitor crossed = three_walls(10, 1000);
  std::vector<Reading> past = readings(100.0e3, 100.0e3, 100.0e3);
  past[1].crossing_distance = -1e-6;
  CHECK(crossed.add_step(past) == ConsolidationMonitor::State::unreachable);
  CHECK_THAT(crossed.reason(), Contains("top_platen has moved across the whole specimen"));

  // The patience is the crossing time at the servo's speed limit, rounded up.
  CHECK(consolidation_contact_patience(0.01, 0.2, 1.0e-6) == 50000);
  CHECK(consolidation_contact_patience(0.0100001, 0.2, 1.0e-6) == 50001);
}

TEST_CASE("a servo holds its wall on strongly damped contacts instead of chattering", "[consolidation][servo]") {
  // One wall pressed on contacts of stiffness k and dashpot G (particles held
  // still): F = k overlap - G v, v the wall's speed away. d = G / (k dt) = 12
  // is what wall contacts reach at restitution 0.1 (servo.hpp); the loop of
  // a servo that ignores its own dashpot has a root beyond -1 there.
  const double k = 4.0e5, dt = 6.0e-6, g = 12.0 * k * dt, target = 28.0;
  const ServoSettings settings{0.1, 0.2, 0.02};
  auto run = [&](double damping_seen) {
    double overlap = 0.9 * target / k, speed = 0.0, integral = 0.0, worst_late = 0.0;
    for (int n = 0; n < 400; ++n) {
      overlap -= speed * dt;
      const double force = k * overlap - g * speed;
      if (n >= 380) worst_late = std::max(worst_late, std::abs(force / target - 1.0));
      speed = servo_speed({force, k, damping_seen, speed}, target, dt, settings, integral);
    }
    return worst_late;
  };
  CHECK(run(g) < 1.0e-3);
  CHECK(run(0.0) > 0.1);  // the dashpot hidden from the servo: it chatters
}

TEST_CASE("the time step shrinks below restitution 0.5 with the damped stability limit", "[consolidation]") {
  CHECK(damped_time_step_factor(0.5) == 1.0);
  CHECK(damped_time_step_factor(0.9) == 1.0);
  // sqrt(1 + z²) - z at z = sqrt(35/12) |beta(e)|, relative to e = 0.5.
  CHECK(damped_time_step_factor(0.1) == Approx(0.5898).epsilon(1e-3));
  CHECK(damped_time_step_factor(0.2) == Approx(0.7006).epsilon(1e-3));
  CHECK(damped_time_step_factor(0.05) < damped_time_step_factor(0.1));
}

TEST_CASE("a generated box specimen lies inside its cell", "[consolidation]") {
  // The box cell spans [-D/2, D/2] across; its particles were placed in
  // [0, D] and most of them began behind the x_max and y_max walls.
  const TriaxialSpec s = specimen(SpecimenShape::box, 1200, 0.40, 0.5);
  const GeneratedSpecimen g = generate_specimen(s);
  const double half = 0.5 * s.diameter;
  std::size_t outside = 0;
  for (std::size_t i = 0; i < g.particles.size(); ++i) {
    const double r = g.particles.radius[i] / g.initial_size_ratio;  // full size
    if (std::abs(g.particles.x[i]) > half - r + 1e-12 || std::abs(g.particles.y[i]) > half - r + 1e-12) ++outside;
  }
  CHECK(outside == 0);
}

TEST_CASE("a box with rough platens consolidates to sigma3 on every wall", "[consolidation]") {
  // Its fixed walls x_min and y_min used to sit 1-2 % below sigma3 for good,
  // held there by platen friction, while x_max and y_max held it exactly.
  for (const double sigma3_kPa : {100.0, 200.0}) {
    TriaxialSpec s = specimen(SpecimenShape::box, 1200, 0.40, 0.5);
    s.confining_pressure = sigma3_kPa * 1e3;
    const TriaxialResult r = consolidate_within_bound(s);
    CAPTURE(sigma3_kPa, consolidation_steps(s, r));
    CHECK(consolidation_steps(s, r) <= static_cast<std::uint64_t>(kConsolidationStepBound));
    REQUIRE(r.consolidated_wall_stress.size() == 6);
    check_isotropic_at(sigma3_kPa, r, 0.05);
    // A box has no rings: the run says so rather than ignore the setting.
    CHECK(std::any_of(r.warnings.begin(), r.warnings.end(),
                      [](const std::string& w) { return w.find("lateral_rings") != std::string::npos; }));
  }
}

TEST_CASE("a small loose cylinder at low restitution consolidates about as fast as at 0.5", "[consolidation]") {
  // 500 spheres at porosity 0.45, 8 rings. At restitution 0.1 the servos
  // chattered and the particles' rotations gained energy: it never got there.
  TriaxialSpec reference_spec = specimen(SpecimenShape::cylinder, 500, 0.45, 0.5);
  const TriaxialResult reference = consolidate_within_bound(reference_spec);
  TriaxialSpec low_spec = specimen(SpecimenShape::cylinder, 500, 0.45, 0.1);
  const TriaxialResult low = consolidate_within_bound(low_spec);
  REQUIRE(low.consolidated_wall_stress.size() == 10);
  check_isotropic_at(100.0, low, 0.05);
  // In simulated time (the low-restitution step is shorter): within a
  // factor 3 of the reference, where it was more than 300 times slower.
  const double t_reference = static_cast<double>(consolidation_steps(reference_spec, reference)) * reference.time_step;
  const double t_low = static_cast<double>(consolidation_steps(low_spec, low)) * low.time_step;
  CAPTURE(consolidation_steps(reference_spec, reference), consolidation_steps(low_spec, low), t_reference, t_low);
  CHECK(t_low < 3.0 * t_reference);
}

TEST_CASE("a run whose rings cannot all touch a particle fails early and says why", "[consolidation]") {
  // 120 equal spheres of radius 2.5 mm and 20 rings of 2 mm: no particle
  // centre can enter an end ring's band, so that ring meets nothing.
  TriaxialSpec s = specimen(SpecimenShape::cylinder, 120, 0.40, 0.5);
  s.psd = {{0.34e-3, 0.0}, {0.36e-3, 1.0}};
  s.lateral_rings = 20;
  std::string message;
  try {
    run_triaxial_test(s);
  } catch (const SimulationError& e) {
    message = e.what();
  }
  INFO(message);
  CHECK_THAT(message, Contains("cannot reach sigma3") && Contains("no particle is in its way"));
  CHECK(std::regex_search(message, std::regex("ring_(1|20) has")));
  // Early: a few thousand steps, against the 400 000 of the budget.
  std::smatch steps;
  REQUIRE(std::regex_search(message, steps, std::regex("after ([0-9]+) steps")));
  CHECK(std::stol(steps[1].str()) < kConsolidationStepBound);
}
