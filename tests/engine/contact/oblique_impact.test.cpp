// Friction through the whole engine: the Coulomb cap on oblique impacts
// (sphere on wall and sphere on sphere) and the classic slide-to-roll
// transition of a sphere launched without spin on a frictional plane
// (v_roll = 5/7 v0 for a solid sphere: friction mu m g slows the centre
// and spins the sphere up until v = w R; momentum about the contact point
// m v0 R = (m R² + 2/5 m R²) w R / R gives v = 5/7 v0).
#include <algorithm>
#include <cmath>
#include <numbers>

#include <catch2/catch.hpp>

#include "engine/contact/hertz_mindlin.hpp"
#include "engine/contact/materials.hpp"
#include "engine/sim/simulation.hpp"

using namespace triaxcal::engine;

namespace {

constexpr double radius = 1.0e-3;  // [m]
constexpr double gravity = 9.81;   // [m/s²]

ParticleMaterial sand(double friction) {
  ParticleMaterial m;
  m.young_modulus = 1.0e8;
  m.poisson_ratio = 0.25;
  m.sliding_friction = friction;
  m.restitution = 0.6;
  m.density = 2650.0;
  return m;
}

WallMaterial rough_wall(double friction) {
  WallMaterial w;
  w.young_modulus = 1.0e8;
  w.poisson_ratio = 0.25;
  w.friction = friction;
  return w;
}

Wall floor_wall(const ContactCoefficients& c) {
  Wall w;
  w.name = "floor";
  w.geometry = PlaneGeometry{{0.0, 0.0, 0.0}, {0.0, 0.0, 1.0}};
  w.coefficients = c;
  return w;
}

double rayleigh_step(const ParticleMaterial& m) {
  return hertz::rayleigh_time_step(radius, m.density, m.young_modulus, m.poisson_ratio);
}

// Largest |Ft| / (mu |Fn|) over the contact's steps, read from the force
// on particle 0 (its only force: no gravity, one contact). `normal`
// returns the current unit contact normal towards particle 0.
struct CapRecord {
  double worst_ratio = 0.0;  // max over steps of |Ft| / (mu |Fn|)
  int contact_steps = 0;
  int sliding_steps = 0;     // steps at the cap (ratio > 0.999)
};

template <class Normal, class InContact>
CapRecord record_coulomb_ratio(Simulation& sim, double mu, Normal normal, InContact in_contact) {
  CapRecord rec;
  const Particles& p = sim.particles();
  bool touched = false;
  for (int s = 0; s < 200'000; ++s) {
    sim.step();
    if (!in_contact()) {
      if (touched) break;
      continue;
    }
    touched = true;
    const Vec3 f{p.fx[0], p.fy[0], p.fz[0]};
    const Vec3 n = normal();
    const double fn = dot(f, n);
    const double ft = norm(f - fn * n);
    ++rec.contact_steps;
    if (std::abs(fn) == 0.0) {
      CHECK(ft == 0.0);
      continue;
    }
    const double ratio = ft / (mu * std::abs(fn));
    rec.worst_ratio = std::max(rec.worst_ratio, ratio);
    if (ratio > 0.999) ++rec.sliding_steps;
  }
  return rec;
}

}  // namespace

TEST_CASE("oblique impact on a wall: |Ft| never exceeds mu |Fn|", "[contact][friction][walls]") {
  const double mu = 0.3;
  const ParticleMaterial mat = sand(0.5);
  const ContactCoefficients wc = particle_wall_coefficients(mat, rough_wall(mu));
  const double vn = 0.5;
  // Tangential-to-normal speed ratios from sticking to gross sliding, and
  // one with backspin (the contact point slides faster than the centre).
  struct Case {
    double ratio;
    double spin;  // w_y R / vn
  };
  for (const Case k : {Case{0.05, 0.0}, Case{0.3, 0.0}, Case{1.0, 0.0}, Case{4.0, 0.0}, Case{1.0, -2.0}}) {
    DYNAMIC_SECTION("vt/vn = " << k.ratio << ", spin " << k.spin) {
      SimulationSettings s;
      s.time_step = 0.02 * rayleigh_step(mat);
      s.skin = 0.2 * radius;
      Particles p;
      p.add({0.0, 0.0, radius + 3.0 * vn * s.time_step}, radius, mat.density);
      p.set_velocity(0, {k.ratio * vn, 0.0, -vn});
      p.set_omega(0, {0.0, k.spin * vn / radius, 0.0});
      Simulation sim(std::move(p), particle_pair_coefficients(mat), {floor_wall(wc)}, s);
      const Particles& q = sim.particles();
      const CapRecord rec = record_coulomb_ratio(
          sim, mu, [] { return Vec3{0.0, 0.0, 1.0}; }, [&] { return q.z[0] < q.radius[0]; });
      CAPTURE(k.ratio, k.spin, rec.worst_ratio, rec.contact_steps, rec.sliding_steps);
      REQUIRE(rec.contact_steps > 20);
      CHECK(rec.worst_ratio <= 1.0 + 1e-9);
      // Not vacuous: the fast cases do reach the cap.
      if (k.ratio >= 1.0) CHECK(rec.sliding_steps > rec.contact_steps / 2);
    }
  }
}

TEST_CASE("oblique impact of two spheres: |Ft| never exceeds mu |Fn|", "[contact][friction]") {
  const double mu = 0.4;
  const ParticleMaterial mat = sand(mu);
  const ContactCoefficients c = particle_pair_coefficients(mat);
  for (const double offset : {0.1, 0.5, 0.9}) {  // impact parameter / (2R)
    DYNAMIC_SECTION("impact parameter " << offset << " (2R)") {
      SimulationSettings s;
      s.time_step = 0.02 * rayleigh_step(mat);
      s.skin = 0.2 * radius;
      const double v = 1.0;
      const double b = offset * 2.0 * radius;
      // Start just outside contact along the line of approach.
      const double x_sep = std::sqrt(4.0 * radius * radius - b * b) + 3.0 * v * s.time_step;
      Particles p;
      p.add({-0.5 * x_sep, -0.5 * b, 0.0}, radius, mat.density);
      p.add({0.5 * x_sep, 0.5 * b, 0.0}, radius, mat.density);
      p.set_velocity(0, {0.5 * v, 0.0, 0.0});
      p.set_velocity(1, {-0.5 * v, 0.0, 0.0});
      p.set_omega(1, {0.0, 0.0, 300.0});  // some spin, so both branches enter vt
      Simulation sim(std::move(p), c, {}, s);
      const Particles& q = sim.particles();
      auto normal = [&] {
        const Vec3 d = q.position(0) - q.position(1);
        return (1.0 / norm(d)) * d;
      };
      auto touching = [&] { return norm(q.position(0) - q.position(1)) < q.radius[0] + q.radius[1]; };
      const CapRecord rec = record_coulomb_ratio(sim, mu, normal, touching);
      CAPTURE(offset, rec.worst_ratio, rec.contact_steps, rec.sliding_steps);
      REQUIRE(rec.contact_steps > 20);
      CHECK(rec.worst_ratio <= 1.0 + 1e-9);
      if (offset >= 0.5) CHECK(rec.sliding_steps > 0);
    }
  }
}

TEST_CASE("a sphere launched sliding without spin rolls at 5/7 of its speed", "[contact][friction][walls]") {
  const double mu = 0.3, v0 = 0.2;
  const ParticleMaterial mat = sand(0.5);
  const ContactCoefficients wc = particle_wall_coefficients(mat, rough_wall(mu));
  SimulationSettings s;
  s.time_step = 0.1 * rayleigh_step(mat);
  s.skin = 0.2 * radius;
  s.gravity = {0.0, 0.0, -gravity};

  // Start at the static Hertz overlap, mg = 4/3 E* sqrt(R) d^(3/2), so the
  // sphere does not bounce.
  const double m = mat.density * 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;
  const double d0 = std::pow(3.0 * m * gravity / (4.0 * wc.e_star * std::sqrt(radius)), 2.0 / 3.0);
  Particles p;
  p.add({0.0, 0.0, radius - d0}, radius, mat.density);
  p.set_velocity(0, {v0, 0.0, 0.0});
  Simulation sim(std::move(p), particle_pair_coefficients(mat), {floor_wall(wc)}, s);
  const Particles& q = sim.particles();

  // Sliding phase: the centre slows at mu g until v = w R at t = 2 v0 / (7 mu g).
  const double t_roll = 2.0 * v0 / (7.0 * mu * gravity);
  while (sim.time() < 0.5 * t_roll) sim.step();
  const double v_half = v0 - mu * gravity * sim.time();
  CAPTURE(q.vx[0], v_half);
  CHECK(q.vx[0] == Approx(v_half).epsilon(0.01));
  CHECK(q.z[0] < q.radius[0]);  // still in contact

  while (sim.time() < 2.0 * t_roll) sim.step();
  const double v_roll = q.vx[0];
  const double rim_speed = q.wy[0] * q.radius[0];
  CAPTURE(v_roll / v0, rim_speed / v0);
  CHECK(v_roll == Approx(5.0 / 7.0 * v0).epsilon(0.01));
  CHECK(rim_speed == Approx(v_roll).epsilon(0.01));  // rolling, not sliding
  CHECK(q.z[0] < q.radius[0]);
}
