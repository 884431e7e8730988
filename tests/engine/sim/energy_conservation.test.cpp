// Energy conservation (MercuryDPM-style invariant test, docs/design.md section 10, item 7):
// elastic (e = 1), frictionless spheres bouncing in a closed box of six
// plane walls, no gravity. Kinetic plus Hertz elastic energy must stay
// within 0.1 % of its start over many collisions; velocity Verlet is
// symplectic, so what drift there is comes from the time step. At
// dt = 0.1 of the Rayleigh step (docs/design.md section 3: usually 0.1-0.3) the worst
// deviation over about 900 collisions measures 3e-4; at 0.2 it is 7e-4
// and at 0.05 it is 6e-5.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <catch2/catch.hpp>

#include "tests/support/split_mix64.hpp"

#include "engine/contact/hertz_mindlin.hpp"
#include "engine/contact/materials.hpp"
#include "engine/protocol/triaxial_cell.hpp"
#include "engine/sim/simulation.hpp"

using namespace triaxcal::engine;

using triaxcal::test_support::SplitMix64;

TEST_CASE("energy is conserved over many elastic frictionless collisions in a closed box",
          "[sim][energy]") {
  ParticleMaterial mat;
  mat.young_modulus = 1.0e8;
  mat.poisson_ratio = 0.25;
  mat.sliding_friction = 0.0;
  mat.restitution = 1.0;
  mat.density = 2650.0;
  WallMaterial wall;
  wall.young_modulus = 2.0e8;
  wall.poisson_ratio = 0.3;
  wall.friction = 0.0;

  const double side = 12.0e-3, r_min = 0.8e-3, r_max = 1.2e-3;
  const BoxCell cell(side, side, side);
  SplitMix64 rng{20240611};
  Particles p;
  std::vector<Vec3> centres;
  std::vector<double> radii;
  std::vector<Vec3> spin;  // by particle id
  while (centres.size() < 40) {
    const double r = rng.uniform(r_min, r_max);
    const Vec3 c{rng.uniform(r, side - r), rng.uniform(r, side - r), rng.uniform(r, side - r)};
    bool free = true;
    for (std::size_t k = 0; k < centres.size() && free; ++k)
      free = norm(c - centres[k]) > r + radii[k] + 0.1e-3;
    if (!free) continue;
    centres.push_back(c);
    radii.push_back(r);
    p.add(c, r, mat.density);
    const std::size_t i = p.size() - 1;
    p.set_velocity(i, {rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5)});
    // Spin too: without friction it must stay untouched, and its energy counts.
    spin.push_back({rng.uniform(-100, 100), rng.uniform(-100, 100), rng.uniform(-100, 100)});
    p.set_omega(i, spin.back());
  }

  SimulationSettings s;
  s.time_step = 0.1 * hertz::rayleigh_time_step(r_min, mat.density, mat.young_modulus, mat.poisson_ratio);
  s.skin = 0.2 * r_min;
  Simulation sim(std::move(p), particle_pair_coefficients(mat), cell.make_walls(mat, wall, wall), s);

  const double e0 = sim.energy().total();
  REQUIRE(e0 > 0.0);
  double worst = 0.0;
  std::size_t pair_prev = 0, pair_collisions = 0, wall_collisions = 0;
  std::vector<int> wall_prev(sim.walls().size(), 0);
  while (sim.time() < 0.1) {
    sim.step();
    worst = std::max(worst, std::abs(sim.energy().total() - e0) / e0);
    const std::size_t now = sim.contact_count();
    if (now > pair_prev) pair_collisions += now - pair_prev;
    pair_prev = now;
    for (std::size_t w = 0; w < sim.walls().size(); ++w) {
      const int c = sim.walls()[w].contacts;
      if (c > wall_prev[w]) wall_collisions += static_cast<std::size_t>(c - wall_prev[w]);
      wall_prev[w] = c;
    }
  }
  const double final_drift = (sim.energy().total() - e0) / e0;
  CAPTURE(sim.steps_done(), pair_collisions, wall_collisions, worst, final_drift);
  REQUIRE(pair_collisions >= 200);
  REQUIRE(wall_collisions >= 200);
  CHECK(worst < 1e-3);

  // Every sphere is still inside the box (no tunnelling through a wall),
  // and frictionless contacts never touched the spins.
  const Particles& q = sim.particles();
  for (std::size_t i = 0; i < q.size(); ++i) {
    const Vec3 w0 = spin.at(static_cast<std::size_t>(q.id[i]));
    CHECK(q.wx[i] == w0.x);
    CHECK(q.wy[i] == w0.y);
    CHECK(q.wz[i] == w0.z);
    CHECK(q.x[i] > 0.0);
    CHECK(q.x[i] < side);
    CHECK(q.y[i] > 0.0);
    CHECK(q.y[i] < side);
    CHECK(q.z[i] > 0.0);
    CHECK(q.z[i] < side);
  }
}
