// Servo-controlled walls (engine/walls/servo.hpp) through the whole
// engine: a loose box of spheres, servos on the three moving faces
// (x_max, y_max and the top platen), compressed to an isotropic target
// stress, which the walls must then hold.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include <catch2/catch.hpp>

#include "tests/support/split_mix64.hpp"

#include "engine/contact/hertz_mindlin.hpp"
#include "engine/contact/materials.hpp"
#include "engine/protocol/triaxial_cell.hpp"
#include "engine/sim/simulation.hpp"

using namespace triaxcal::engine;
using namespace triaxcal;

namespace {

using test_support::SplitMix64;

// Stresses on the servo-controlled faces x_max, y_max and the top platen [Pa].
std::array<double, 3> servo_wall_stresses(const BoxCell& cell, const Simulation& sim) {
  return {cell.wall_stress(sim, BoxCell::kXMax), cell.wall_stress(sim, BoxCell::kYMax),
          cell.wall_stress(sim, kTopPlaten)};
}

// Stresses on the fixed faces x_min, y_min and the bottom platen [Pa].
std::array<double, 3> fixed_wall_stresses(const BoxCell& cell, const Simulation& sim) {
  return {cell.wall_stress(sim, BoxCell::kXMin), cell.wall_stress(sim, BoxCell::kYMin),
          cell.wall_stress(sim, kBottomPlaten)};
}

}  // namespace

TEST_CASE("servo walls bring a box of spheres to an isotropic stress and hold it", "[walls][servo]") {
  ParticleMaterial mat;
  mat.young_modulus = 1.0e8;
  mat.poisson_ratio = 0.25;
  mat.sliding_friction = 0.5;
  mat.restitution = 0.5;
  mat.density = 2650.0;
  WallMaterial wall;
  wall.young_modulus = 1.0e8;
  wall.poisson_ratio = 0.25;
  wall.friction = 0.0;
  const double target = 100.0e3;  // [Pa]

  // A loose, slightly disordered lattice: 7 x 7 x 7 spheres of radius
  // 0.9-1.1 mm at a spacing of 2.6 mm (solid fraction about 0.25).
  constexpr int per_side = 7;
  const double spacing = 2.6e-3, r_min = 0.9e-3, r_max = 1.1e-3;
  SplitMix64 rng{7};
  Particles p;
  for (int i = 0; i < per_side; ++i)
    for (int j = 0; j < per_side; ++j)
      for (int k = 0; k < per_side; ++k) {
        const double r = rng.uniform(r_min, r_max);
        const double jitter = 0.5 * spacing - r_max;
        const Vec3 c{(i + 0.5) * spacing + rng.uniform(-jitter, jitter),
                     (j + 0.5) * spacing + rng.uniform(-jitter, jitter),
                     (k + 0.5) * spacing + rng.uniform(-jitter, jitter)};
        p.add(c, r, mat.density);
      }
  const double side = per_side * spacing;
  const BoxCell cell(side, side, side);

  SimulationSettings s;
  s.time_step = 0.2 * hertz::rayleigh_time_step(r_min, mat.density, mat.young_modulus, mat.poisson_ratio);
  s.skin = 0.2 * r_min;
  s.local_damping = 0.3;  // quasi-static compression
  Simulation sim(std::move(p), particle_pair_coefficients(mat), cell.make_walls(mat, wall, wall), s);
  cell.attach_servos(sim, target, true, target);  // x_max, y_max and the top platen

  auto step = [&] {
    cell.update(sim);
    sim.step();
  };

  // Approach: until all three servo walls have been within 1 % of the
  // target for 500 steps in a row.
  int settled = 0;
  while (settled < 500 && sim.steps_done() < 60'000) {
    step();
    const auto st = servo_wall_stresses(cell, sim);
    const bool near = std::all_of(st.begin(), st.end(), [&](double v) { return std::abs(v / target - 1.0) < 0.01; });
    settled = near ? settled + 1 : 0;
  }
  const std::uint64_t approach_steps = sim.steps_done();
  CAPTURE(approach_steps);
  REQUIRE(settled >= 500);

  // Hold: the average over a window of 5000 steps is within 1 % on every
  // servo wall, and the fixed faces opposite carry the same stress
  // (static equilibrium of the specimen).
  std::array<double, 3> sum{}, sum_fixed{}, worst{};
  const int window = 5000;
  for (int n = 0; n < window; ++n) {
    step();
    const auto st = servo_wall_stresses(cell, sim);
    const auto sf = fixed_wall_stresses(cell, sim);
    for (int d = 0; d < 3; ++d) {
      sum[d] += st[d];
      sum_fixed[d] += sf[d];
      worst[d] = std::max(worst[d], std::abs(st[d] / target - 1.0));
    }
  }
  const double volume = cell.volume(sim);
  double solids = 0.0;
  const Particles& q = sim.particles();
  for (std::size_t i = 0; i < q.size(); ++i) solids += 4.0 / 3.0 * 3.14159265358979 * std::pow(q.radius[i], 3);
  CAPTURE(solids / volume, sim.contact_count());
  for (int d = 0; d < 3; ++d) {
    const double mean = sum[d] / window, mean_fixed = sum_fixed[d] / window;
    CAPTURE(d, mean / target, mean_fixed / target, worst[d]);
    CHECK(mean == Approx(target).epsilon(0.01));
    CHECK(mean_fixed == Approx(target).epsilon(0.01));
  }
}
