// Head-on impacts, two spheres and sphere on wall, through the whole
// engine (Simulation::step), checked against Hertz theory (docs/design.md
// section 3; Johnson, Contact Mechanics, section 11.4).
//
// Why the damped cases are checked against a reference integration and
// not against the elastic Hertz duration: with the restitution damping
// gn = -2 sqrt(5/6) beta sqrt(Sn m*) the contact lasts longer than the
// elastic impact, by +19.5 % at e = 0.3, +6.4 % at e = 0.6 and +1.1 % at
// e = 0.9 (measured with the reference below; the ratio is independent of
// the impact speed because gn scales like the Hertz stiffness). The
// elastic case (e = 1) is held to the Hertz formula at 1 %; the damped
// cases are held at 1 % to a fourth-order Runge-Kutta integration of the
// same ODE, m* x'' = -(4/3 E* sqrt(R* x)) x - gn(x) x', with a step of
// 1/20000 of the contact duration, written here from docs/design.md section 3 so that it
// shares no code with the engine's contact law.
#include <cmath>
#include <numbers>
#include <vector>

#include <catch2/catch.hpp>

#include "engine/contact/hertz_mindlin.hpp"
#include "engine/contact/materials.hpp"
#include "engine/sim/simulation.hpp"

using namespace triaxcal::engine;

namespace {

constexpr double radius = 1.0e-3;      // [m]
constexpr double impact_speed = 0.5;   // relative normal approach speed [m/s]
constexpr double steps_per_contact = 200.0;

ParticleMaterial sand(double restitution) {
  ParticleMaterial m;
  m.young_modulus = 1.0e8;
  m.poisson_ratio = 0.25;
  m.sliding_friction = 0.0;
  m.restitution = restitution;
  m.density = 2650.0;
  return m;
}

double sphere_mass(double r, double density) { return density * 4.0 / 3.0 * std::numbers::pi * r * r * r; }

struct Impact {
  double duration = 0.0;     // [s]
  double restitution = 0.0;  // separation speed after / approach speed before
};

// The same damped Hertz contact as a scalar ODE in the overlap x, from
// x = 0, x' = v until x returns to 0, by RK4 with a fine step. The end of
// the contact is found by linear interpolation inside the last step.
Impact reference_impact(double m_eff, double r_eff, double e_star, double restitution, double v) {
  const double l = std::log(restitution);
  const double beta = l / std::sqrt(l * l + std::numbers::pi * std::numbers::pi);
  auto accel = [&](double x, double xdot) {
    if (x <= 0.0) return 0.0;
    const double root = std::sqrt(r_eff * x);
    const double kn = 4.0 / 3.0 * e_star * root;
    const double sn = 2.0 * e_star * root;
    const double gn = -2.0 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(sn * m_eff);
    return -(kn * x + gn * xdot) / m_eff;
  };
  const double h = hertz::elastic_contact_duration(m_eff, r_eff, e_star, v) / 20000.0;
  double x = 0.0, u = v, t = 0.0;
  for (int guard = 0; guard < 10'000'000; ++guard) {
    const double k1x = u, k1u = accel(x, u);
    const double k2x = u + 0.5 * h * k1u, k2u = accel(x + 0.5 * h * k1x, u + 0.5 * h * k1u);
    const double k3x = u + 0.5 * h * k2u, k3u = accel(x + 0.5 * h * k2x, u + 0.5 * h * k2u);
    const double k4x = u + h * k3u, k4u = accel(x + h * k3x, u + h * k3u);
    const double xn = x + h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
    const double un = u + h / 6.0 * (k1u + 2.0 * k2u + 2.0 * k3u + k4u);
    if (xn <= 0.0 && t > 0.0) {
      const double f = x / (x - xn);
      return {t + f * h, -(u + f * (un - u)) / v};
    }
    x = xn;
    u = un;
    t += h;
  }
  FAIL("reference impact did not end");
  return {};
}

// Steps `sim` through one impact. `overlap` and `approach` read the
// current overlap and normal approach speed from the simulation. The
// contact's start and end times are interpolated linearly between the last
// step without overlap and the first with it (and back), so the measured
// duration is not quantised to whole steps.
template <class Overlap, class Approach>
Impact run_impact(Simulation& sim, Overlap overlap, Approach approach) {
  const double dt = sim.settings().time_step;
  const double v_before = approach();
  double prev = overlap();
  REQUIRE(prev < 0.0);
  double t_in = -1.0, t_out = -1.0;
  int after = 0;
  for (int s = 0; s < 100'000 && after < 5; ++s) {
    const double t_prev = sim.time();
    sim.step();
    const double now = overlap();
    if (prev <= 0.0 && now > 0.0) {
      REQUIRE(t_in < 0.0);  // one contact only
      t_in = t_prev + dt * (-prev) / (now - prev);
    }
    if (prev > 0.0 && now <= 0.0) t_out = t_prev + dt * prev / (prev - now);
    if (t_out >= 0.0) ++after;
    prev = now;
  }
  REQUIRE(t_in >= 0.0);
  REQUIRE(t_out > t_in);
  return {t_out - t_in, -approach() / v_before};
}

double pair_contact_duration(const ParticleMaterial& mat, double v) {
  const double m = sphere_mass(radius, mat.density);
  return hertz::elastic_contact_duration(0.5 * m, 0.5 * radius, particle_pair_coefficients(mat).e_star, v);
}

// dt = 0: 1/steps_per_contact of the elastic contact duration at speed v.
Impact two_sphere_impact(const ParticleMaterial& mat, double v, double dt = 0.0) {
  const ContactCoefficients c = particle_pair_coefficients(mat);
  SimulationSettings s;
  s.time_step = dt > 0.0 ? dt : pair_contact_duration(mat, v) / steps_per_contact;
  s.skin = 0.2 * radius;
  const double gap = 5.0 * v * s.time_step;  // contact starts after about 5 steps
  Particles p;
  p.add({-radius - 0.5 * gap, 0.0, 0.0}, radius, mat.density);
  p.add({radius + 0.5 * gap, 0.0, 0.0}, radius, mat.density);
  p.set_velocity(0, {0.5 * v, 0.0, 0.0});
  p.set_velocity(1, {-0.5 * v, 0.0, 0.0});
  Simulation sim(std::move(p), c, {}, s);
  const Particles& q = sim.particles();
  // Symmetric in the two particles, so the engine's storage order does not matter.
  auto overlap = [&] { return q.radius[0] + q.radius[1] - norm(q.position(0) - q.position(1)); };
  auto approach = [&] {
    const Vec3 d = q.position(0) - q.position(1);
    return -dot(q.velocity(0) - q.velocity(1), d) / norm(d);
  };
  return run_impact(sim, overlap, approach);
}

WallMaterial steel_like_wall() {
  // Stiffer than the sand and of another Poisson ratio, so the test sees
  // that the wall's own E and nu enter E*.
  WallMaterial w;
  w.young_modulus = 3.0e8;
  w.poisson_ratio = 0.3;
  w.friction = 0.0;
  return w;
}

Impact sphere_wall_impact(const ParticleMaterial& mat, const WallMaterial& wm, double v) {
  const ContactCoefficients c = particle_wall_coefficients(mat, wm);
  const double m = sphere_mass(radius, mat.density);
  const double t0 = hertz::elastic_contact_duration(m, radius, c.e_star, v);
  SimulationSettings s;
  s.time_step = t0 / steps_per_contact;
  s.skin = 0.2 * radius;
  Wall floor;
  floor.name = "floor";
  floor.geometry = PlaneGeometry{{0.0, 0.0, 0.0}, {0.0, 0.0, 1.0}};
  floor.coefficients = c;
  Particles p;
  p.add({0.0, 0.0, radius + 5.0 * v * s.time_step}, radius, mat.density);
  p.set_velocity(0, {0.0, 0.0, -v});
  Simulation sim(std::move(p), particle_pair_coefficients(mat), {floor}, s);
  const Particles& q = sim.particles();
  auto overlap = [&] { return q.radius[0] - q.z[0]; };
  auto approach = [&] { return -q.vz[0]; };
  return run_impact(sim, overlap, approach);
}

}  // namespace

TEST_CASE("the reference integration reproduces the elastic Hertz duration", "[contact][impact]") {
  const ParticleMaterial mat = sand(1.0);
  const double m = sphere_mass(radius, mat.density);
  const ContactCoefficients c = particle_pair_coefficients(mat);
  const Impact ref = reference_impact(0.5 * m, 0.5 * radius, c.e_star, 1.0, impact_speed);
  const double t0 = hertz::elastic_contact_duration(0.5 * m, 0.5 * radius, c.e_star, impact_speed);
  CHECK(ref.duration == Approx(t0).epsilon(1e-4));
  CHECK(ref.restitution == Approx(1.0).epsilon(1e-6));
}

TEST_CASE("two-sphere head-on impact: Hertz duration and set restitution", "[contact][impact]") {
  const ParticleMaterial elastic = sand(1.0);
  const double m = sphere_mass(radius, elastic.density);
  const double e_star = particle_pair_coefficients(elastic).e_star;
  const double t0 = hertz::elastic_contact_duration(0.5 * m, 0.5 * radius, e_star, impact_speed);

  SECTION("elastic (e = 1): duration of Hertz theory") {
    const Impact got = two_sphere_impact(elastic, impact_speed);
    CAPTURE(got.duration / t0, got.restitution);
    CHECK(got.duration == Approx(t0).epsilon(0.01));
    CHECK(got.restitution == Approx(1.0).epsilon(0.02));
  }

  for (const double e : {0.3, 0.6, 0.9}) {
    DYNAMIC_SECTION("damped, e = " << e) {
      const ParticleMaterial mat = sand(e);
      const Impact got = two_sphere_impact(mat, impact_speed);
      const Impact ref = reference_impact(0.5 * m, 0.5 * radius, e_star, e, impact_speed);
      CAPTURE(e, got.duration / t0, ref.duration / t0, got.duration / ref.duration, got.restitution,
              ref.restitution);
      CHECK(got.duration == Approx(ref.duration).epsilon(0.01));
      CHECK(got.restitution == Approx(e).epsilon(0.02));
    }
  }
}

TEST_CASE("restitution does not depend on the impact speed", "[contact][impact]") {
  // gn grows like sqrt(Sn) ~ dn^(1/4), which makes the Hertz restitution
  // speed-independent (the point of the sqrt(Sn m*) form). One time step
  // for all speeds (1/200 of the shortest contact), so that the runs are
  // not mere rescalings of each other.
  const double dt = pair_contact_duration(sand(0.6), 5.0) / steps_per_contact;
  for (const double v : {0.05, 0.5, 5.0}) {
    const Impact got = two_sphere_impact(sand(0.6), v, dt);
    CAPTURE(v, got.restitution);
    CHECK(got.restitution == Approx(0.6).epsilon(0.02));
  }
}

TEST_CASE("sphere-wall head-on impact: Hertz duration and set restitution", "[contact][impact][walls]") {
  const WallMaterial wall = steel_like_wall();
  const ParticleMaterial elastic = sand(1.0);
  const double m = sphere_mass(radius, elastic.density);
  const double e_star = particle_wall_coefficients(elastic, wall).e_star;
  const double t0 = hertz::elastic_contact_duration(m, radius, e_star, impact_speed);

  SECTION("elastic (e = 1): duration of Hertz theory") {
    const Impact got = sphere_wall_impact(elastic, wall, impact_speed);
    CAPTURE(got.duration / t0, got.restitution);
    CHECK(got.duration == Approx(t0).epsilon(0.01));
    CHECK(got.restitution == Approx(1.0).epsilon(0.02));
  }

  for (const double e : {0.3, 0.6, 0.9}) {
    DYNAMIC_SECTION("damped, e = " << e) {
      const Impact got = sphere_wall_impact(sand(e), wall, impact_speed);
      const Impact ref = reference_impact(m, radius, e_star, e, impact_speed);
      CAPTURE(e, got.duration / t0, ref.duration / t0, got.duration / ref.duration, got.restitution,
              ref.restitution);
      CHECK(got.duration == Approx(ref.duration).epsilon(0.01));
      CHECK(got.restitution == Approx(e).epsilon(0.02));
    }
  }
}
