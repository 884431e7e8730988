// A run that re-sorts its particles (engine/neighbor/particle_reorder.hpp,
// from Simulation's neighbour update) is still a pure function of its
// inputs: bitwise identical for 1, 2 and 3 threads, the re-sorts included.
// The spheres fly about fast in a box with friction on every wall, so they
// drift far from their first order and re-sort several times, while many
// collisions load tangential and rolling histories that must survive the
// renumbering.
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <numeric>
#include <vector>

#include <catch2/catch.hpp>

#include "engine/contact/hertz_mindlin.hpp"
#include "engine/contact/materials.hpp"
#include "engine/protocol/triaxial_cell.hpp"
#include "engine/sim/simulation.hpp"
#include "tests/support/split_mix64.hpp"

using namespace triaxcal::engine;
using triaxcal::test_support::SplitMix64;

namespace {

struct Outcome {
  Particles initial;  // just after construction (the first spatial sort)
  Particles final;
  std::vector<double> wall_forces;
  std::size_t contacts_seen = 0;  // particle-particle contacts summed over the steps
  std::uint64_t builds = 0;
};

Outcome run_flying_box(int threads) {
  ParticleMaterial mat;
  mat.sliding_friction = 0.5;
  mat.rolling_model = RollingModel::epsd2;
  mat.rolling_friction = 0.1;
  mat.restitution = 0.9;
  const WallMaterial wall{1.0e8, 0.25, 0.3, 0.1};
  constexpr int per_side = 6;
  const double spacing = 2.0e-3;
  SplitMix64 rng{2024};
  Particles p;
  for (int i = 0; i < per_side; ++i)
    for (int j = 0; j < per_side; ++j)
      for (int k = 0; k < per_side; ++k) {
        p.add({(i + 0.5) * spacing, (j + 0.5) * spacing, (k + 0.5) * spacing}, rng.uniform(0.75e-3, 0.95e-3),
              mat.density);
        const std::size_t n = p.size() - 1;
        p.set_velocity(n, {rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1.5)});
        p.set_omega(n, {rng.uniform(-100, 100), rng.uniform(-100, 100), rng.uniform(-100, 100)});
      }
  const double side = per_side * spacing;
  const BoxCell cell(side, side, side);
  SimulationSettings s;
  s.time_step = 0.2 * hertz::rayleigh_time_step(0.75e-3, mat.density, mat.young_modulus, mat.poisson_ratio);
  s.skin = 0.05e-3;
  s.threads = threads;
  s.gravity = {0.0, 0.0, -9.81};
  Simulation sim(std::move(p), particle_pair_coefficients(mat), cell.make_walls(mat, wall, wall), s);
  Outcome out;
  out.initial = sim.particles();
  for (int n = 0; n < 1500; ++n) {
    sim.step();
    out.contacts_seen += sim.contact_count();
  }
  out.final = sim.particles();
  for (const Wall& w : sim.walls())
    for (const double v : {w.force.x, w.force.y, w.force.z, w.normal_force}) out.wall_forces.push_back(v);
  out.builds = sim.neighbor_builds();
  return out;
}

template <class T>
bool bitwise_equal(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

}  // namespace

TEST_CASE("a run that re-sorts its particles is bitwise identical for 1, 2 and 3 threads", "[neighbor][determinism]") {
  const Outcome one = run_flying_box(1);
  CAPTURE(one.contacts_seen, one.builds);
  // Worth comparing: many contacts, many rebuilds, and re-sorted (the ids
  // no longer stand in the order of the first sort) ...
  REQUIRE(one.contacts_seen > 2000);
  REQUIRE(one.builds > 50);
  REQUIRE(one.final.id != one.initial.id);
  // ... with every particle still there once.
  std::vector<std::int64_t> ids = one.final.id;
  std::sort(ids.begin(), ids.end());
  std::vector<std::int64_t> all(ids.size());
  std::iota(all.begin(), all.end(), 0);
  REQUIRE(ids == all);

  for (const int threads : {2, 3}) {
    const Outcome other = run_flying_box(threads);
    CAPTURE(threads);
    const Particles& p = one.final;
    const Particles& q = other.final;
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
    CHECK(bitwise_equal(p.tx, q.tx));
    CHECK(bitwise_equal(one.wall_forces, other.wall_forces));
    CHECK(one.builds == other.builds);
    CHECK(one.contacts_seen == other.contacts_seen);
  }
}
