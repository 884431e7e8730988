// Bad run settings are an InputError from the Simulation constructor,
// before any step (engine/core/errors.hpp), never a hang or a NaN run.
#include <limits>

#include <catch2/catch.hpp>

#include "engine/contact/materials.hpp"
#include "engine/core/errors.hpp"
#include "engine/sim/simulation.hpp"

using namespace triaxcal::engine;
using Catch::Matchers::Contains;

namespace {

SimulationSettings good_settings() {
  SimulationSettings s;
  s.time_step = 1.0e-6;
  s.skin = 1.0e-4;
  return s;
}

Particles one_sphere() {
  Particles p;
  p.add({0.0, 0.0, 0.0}, 1.0e-3, 2650.0);
  return p;
}

void construct(const SimulationSettings& s) {
  Simulation sim(one_sphere(), particle_pair_coefficients(ParticleMaterial{}), {}, s);
}

}  // namespace

TEST_CASE("valid settings construct a simulation", "[sim][input]") {
  CHECK_NOTHROW(construct(good_settings()));
}

TEST_CASE("a zero, negative or NaN time step is an InputError", "[sim][input]") {
  for (const double dt : {0.0, -1.0e-6, std::numeric_limits<double>::quiet_NaN()}) {
    SimulationSettings s = good_settings();
    s.time_step = dt;
    CAPTURE(dt);
    CHECK_THROWS_AS(construct(s), InputError);
    CHECK_THROWS_WITH(construct(s), Contains("time step"));
  }
}

TEST_CASE("a zero or negative neighbour skin is an InputError", "[sim][input]") {
  for (const double skin : {0.0, -1.0e-4}) {
    SimulationSettings s = good_settings();
    s.skin = skin;
    CHECK_THROWS_AS(construct(s), InputError);
    CHECK_THROWS_WITH(construct(s), Contains("skin"));
  }
}

TEST_CASE("fewer than one thread is an InputError", "[sim][input]") {
  SimulationSettings s = good_settings();
  s.threads = 0;
  CHECK_THROWS_AS(construct(s), InputError);
  CHECK_THROWS_WITH(construct(s), Contains("thread"));
}

TEST_CASE("an infinite time step or skin is an InputError", "[sim][input]") {
  SimulationSettings s = good_settings();
  s.time_step = std::numeric_limits<double>::infinity();
  CHECK_THROWS_AS(construct(s), InputError);
  s = good_settings();
  s.skin = std::numeric_limits<double>::infinity();
  CHECK_THROWS_AS(construct(s), InputError);
}

TEST_CASE("a run that turns a position into NaN throws SimulationError", "[sim][input]") {
  Particles p = one_sphere();
  p.add({3.0e-3, 0.0, 0.0}, 1.0e-3, 2650.0);
  p.set_velocity(0, {std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0});
  Simulation sim(std::move(p), particle_pair_coefficients(ParticleMaterial{}), {}, good_settings());
  CHECK_THROWS_AS(sim.run(3), SimulationError);
}

TEST_CASE("particles with a bad radius or mass are an InputError", "[sim][input]") {
  for (double r : {0.0, -1.0e-3, std::numeric_limits<double>::quiet_NaN()}) {
    Particles p = one_sphere();
    p.radius[0] = r;
    CHECK_THROWS_WITH(Simulation(std::move(p), particle_pair_coefficients(ParticleMaterial{}), {}, good_settings()),
                      Contains("radius"));
  }
  Particles p = one_sphere();
  p.inv_mass[0] = -1.0;
  CHECK_THROWS_WITH(Simulation(std::move(p), particle_pair_coefficients(ParticleMaterial{}), {}, good_settings()),
                    Contains("mass"));
}
