// Determinism (issue 2; the claim in engine/sim/simulation.hpp): a run is
// a pure function of its inputs, bitwise identical for a fixed thread
// count and across thread counts. The run below is small but dense and
// exercises every path that could depend on scheduling: many contacts
// with tangential and epsd2 rolling history, neighbour-list rebuilds that
// carry history over, wall contacts, servo walls, gravity and local
// damping.
#include <cstdint>
#include <cstring>
#include <vector>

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

struct Snapshot {
  Particles particles;
  std::vector<double> wall_state;  // plane points, forces and velocities
  std::uint64_t builds = 0;
  std::size_t contacts = 0;
};

Snapshot run_dense_box(int threads, int steps) {
  ParticleMaterial mat;
  mat.young_modulus = 1.0e8;
  mat.poisson_ratio = 0.25;
  mat.sliding_friction = 0.5;
  mat.rolling_friction = 0.1;
  mat.rolling_model = RollingModel::epsd2;
  mat.restitution = 0.5;
  mat.density = 2650.0;
  WallMaterial platen;
  platen.friction = 0.3;
  platen.rolling_friction = 0.1;
  WallMaterial lateral;
  lateral.friction = 0.0;

  // 6 x 6 x 6 spheres of radius 0.97-1.03 mm on a 2 mm lattice: most
  // neighbours start slightly overlapped, so the packing is dense and
  // pushes itself apart against the walls while the servos push back.
  constexpr int per_side = 6;
  const double spacing = 2.0e-3;
  SplitMix64 rng{42};
  Particles p;
  for (int i = 0; i < per_side; ++i)
    for (int j = 0; j < per_side; ++j)
      for (int k = 0; k < per_side; ++k) {
        p.add({(i + 0.5) * spacing, (j + 0.5) * spacing, (k + 0.5) * spacing}, rng.uniform(0.97e-3, 1.03e-3),
              mat.density);
        const std::size_t n = p.size() - 1;
        p.set_velocity(n, {rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1)});
        p.set_omega(n, {rng.uniform(-50, 50), rng.uniform(-50, 50), rng.uniform(-50, 50)});
      }
  const double side = per_side * spacing;
  const BoxCell cell(side, side, side);

  SimulationSettings s;
  s.time_step = 0.2 * hertz::rayleigh_time_step(0.97e-3, mat.density, mat.young_modulus, mat.poisson_ratio);
  s.skin = 0.05e-3;  // small, so the list is rebuilt during the run
  s.threads = threads;
  s.local_damping = 0.1;
  s.gravity = {0.0, 0.0, -9.81};
  Simulation sim(std::move(p), particle_pair_coefficients(mat), cell.make_walls(mat, platen, lateral), s);
  cell.attach_servos(sim, 50.0e3, true, 50.0e3);  // x_max, y_max and the top platen
  for (int n = 0; n < steps; ++n) {
    cell.update(sim);
    sim.step();
  }

  Snapshot out;
  out.particles = sim.particles();
  for (const Wall& w : sim.walls()) {
    const auto& pl = std::get<PlaneGeometry>(w.geometry);
    for (const double v : {pl.point.x, pl.point.y, pl.point.z, w.force.x, w.force.y, w.force.z, w.velocity.x,
                           w.velocity.y, w.velocity.z, w.normal_force, w.stiffness})
      out.wall_state.push_back(v);
  }
  out.builds = sim.neighbor_builds();
  out.contacts = sim.contact_count();
  return out;
}

template <class T>
bool bitwise_equal(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

// Every field of both runs, bit for bit (memcmp: -0.0 and 0.0 differ, NaN
// equals itself).
void require_identical(const Snapshot& a, const Snapshot& b) {
  const Particles& p = a.particles;
  const Particles& q = b.particles;
  CHECK(bitwise_equal(p.id, q.id));
  CHECK(bitwise_equal(p.x, q.x));
  CHECK(bitwise_equal(p.y, q.y));
  CHECK(bitwise_equal(p.z, q.z));
  CHECK(bitwise_equal(p.vx, q.vx));
  CHECK(bitwise_equal(p.vy, q.vy));
  CHECK(bitwise_equal(p.vz, q.vz));
  CHECK(bitwise_equal(p.wx, q.wx));
  CHECK(bitwise_equal(p.wy, q.wy));
  CHECK(bitwise_equal(p.wz, q.wz));
  CHECK(bitwise_equal(p.fx, q.fx));
  CHECK(bitwise_equal(p.fy, q.fy));
  CHECK(bitwise_equal(p.fz, q.fz));
  CHECK(bitwise_equal(p.tx, q.tx));
  CHECK(bitwise_equal(p.ty, q.ty));
  CHECK(bitwise_equal(p.tz, q.tz));
  CHECK(bitwise_equal(a.wall_state, b.wall_state));
  CHECK(a.builds == b.builds);
  CHECK(a.contacts == b.contacts);
}

constexpr int steps = 600;

}  // namespace

TEST_CASE("two runs with the same thread count are bitwise identical", "[sim][determinism]") {
  for (const int threads : {1, 2}) {
    const Snapshot a = run_dense_box(threads, steps);
    const Snapshot b = run_dense_box(threads, steps);
    CAPTURE(threads);
    require_identical(a, b);
  }
}

TEST_CASE("runs with 1, 2 and 3 threads are bitwise identical", "[sim][determinism]") {
  const Snapshot one = run_dense_box(1, steps);
  // The run is worth comparing: dense, moving, rebuilt.
  CAPTURE(one.contacts, one.builds);
  REQUIRE(one.contacts > 300);
  REQUIRE(one.builds > 3);
  for (const int threads : {2, 3}) {
    const Snapshot other = run_dense_box(threads, steps);
    CAPTURE(threads);
    require_identical(one, other);
  }
}
