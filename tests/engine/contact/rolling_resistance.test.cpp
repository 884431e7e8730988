// Rolling resistance through the whole engine: a solid sphere rolling on a
// plane under gravity (docs/design.md section 3).
//
// With a constant rolling moment M = mu_r R |Fn| = mu_r R m g opposing the
// rotation and friction keeping the sphere rolling (v = w R), the
// equations m a = Ft and I w' = -M - R Ft with I = 2/5 m R² give
// a = -M / (R m (1 + 2/5)) = -5/7 mu_r g, so a sphere rolling at v0 stops
// after s = v0² / (2 * 5/7 * mu_r g). `cdt` applies that moment whenever
// the sphere rolls; `epsd2` reaches it once its spring is loaded, so it
// never exceeds it and stops no later.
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
constexpr double mu_r = 0.1;
constexpr double v0 = 0.05;        // [m/s]

struct RollingSetup {
  ParticleMaterial mat;
  ContactCoefficients wall_contact;
  double mass;
};

RollingSetup setup(RollingModel model) {
  RollingSetup r;
  r.mat.young_modulus = 1.0e8;
  r.mat.poisson_ratio = 0.25;
  r.mat.sliding_friction = 0.5;
  r.mat.rolling_friction = mu_r;
  r.mat.rolling_model = model;
  r.mat.restitution = 0.5;
  r.mat.density = 2650.0;
  WallMaterial w;
  w.young_modulus = 1.0e8;
  w.poisson_ratio = 0.25;
  w.friction = 0.5;
  w.rolling_friction = mu_r;
  r.wall_contact = particle_wall_coefficients(r.mat, w);
  r.mass = r.mat.density * 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;
  return r;
}

// A sphere rolling (v = w R) along +x on the plane z = 0, started at the
// static Hertz overlap so that it does not bounce.
Simulation rolling_sphere(const RollingSetup& r) {
  SimulationSettings s;
  s.time_step = 0.1 * hertz::rayleigh_time_step(radius, r.mat.density, r.mat.young_modulus, r.mat.poisson_ratio);
  s.skin = 0.2 * radius;
  s.gravity = {0.0, 0.0, -gravity};
  Wall floor;
  floor.name = "floor";
  floor.geometry = PlaneGeometry{{0.0, 0.0, 0.0}, {0.0, 0.0, 1.0}};
  floor.coefficients = r.wall_contact;
  const double d0 =
      std::pow(3.0 * r.mass * gravity / (4.0 * r.wall_contact.e_star * std::sqrt(radius)), 2.0 / 3.0);
  Particles p;
  p.add({0.0, 0.0, radius - d0}, radius, r.mat.density);
  p.set_velocity(0, {v0, 0.0, 0.0});
  p.set_omega(0, {0.0, v0 / radius, 0.0});
  return Simulation(std::move(p), particle_pair_coefficients(r.mat), {floor}, s);
}

}  // namespace

TEST_CASE("cdt: a rolling sphere decelerates at 5/7 mu_r g", "[contact][rolling]") {
  const RollingSetup r = setup(RollingModel::cdt);
  REQUIRE(r.wall_contact.rolling == RollingModel::cdt);
  Simulation sim = rolling_sphere(r);
  const Particles& q = sim.particles();
  const double a_theory = 5.0 / 7.0 * mu_r * gravity;
  const double t_stop = v0 / a_theory;

  // Least-squares slope of v(t) over the middle of the rolling phase.
  double st = 0, sv = 0, stt = 0, stv = 0;
  long count = 0;
  bool always_touching = true;
  while (sim.time() < 0.9 * t_stop) {
    sim.step();
    always_touching = always_touching && q.z[0] < q.radius[0];
    if (sim.time() < 0.1 * t_stop) continue;
    const double t = sim.time(), v = q.vx[0];
    st += t; sv += v; stt += t * t; stv += t * v;
    ++count;
  }
  const double slope = (count * stv - st * sv) / (count * stt - st * st);
  CAPTURE(-slope, a_theory, -slope / a_theory, q.vx[0], q.wy[0] * q.radius[0]);
  CHECK(always_touching);
  CHECK(-slope == Approx(a_theory).epsilon(0.02));
  CHECK(q.wy[0] * q.radius[0] == Approx(q.vx[0]).epsilon(0.01));  // still rolling, not sliding
}

TEST_CASE("epsd2: rolling moment capped at mu_r R* |Fn|, sphere stops within the analytic distance",
          "[contact][rolling]") {
  const RollingSetup r = setup(RollingModel::epsd2);
  REQUIRE(r.wall_contact.rolling == RollingModel::epsd2);
  Simulation sim = rolling_sphere(r);
  const Particles& q = sim.particles();
  const double a_theory = 5.0 / 7.0 * mu_r * gravity;
  const double t_stop = v0 / a_theory;
  const double s_theory = v0 * v0 / (2.0 * a_theory);
  const Vec3 n{0.0, 0.0, 1.0};
  const Vec3 weight{0.0, 0.0, -r.mass * gravity};
  const double x_start = q.x[0];

  // The rolling moment, recovered from the particle's force and torque:
  // the contact force is F - m g; its tangential part Ft acts at -R n and
  // contributes -R n x Ft to the torque; the rest is the rolling moment.
  double worst_ratio = 0.0, reach = 0.0;
  long at_limit = 0;
  double rest_lo = INFINITY, rest_hi = -INFINITY, rest_speed = 0.0;
  bool always_touching = true;
  while (sim.time() < 1.5 * t_stop) {
    sim.step();
    always_touching = always_touching && q.z[0] < q.radius[0];
    const Vec3 fc = Vec3{q.fx[0], q.fy[0], q.fz[0]} - weight;
    const double fn = dot(fc, n);
    const Vec3 ft = fc - fn * n;
    const Vec3 roll = Vec3{q.tx[0], q.ty[0], q.tz[0]} + q.radius[0] * cross(n, ft);
    const double ratio = norm(roll) / rolling::limit_moment(mu_r, q.radius[0], fn);
    worst_ratio = std::max(worst_ratio, ratio);
    at_limit += ratio > 0.999;
    reach = std::max(reach, q.x[0] - x_start);
    if (sim.time() > 1.2 * t_stop) {
      rest_lo = std::min(rest_lo, q.x[0]);
      rest_hi = std::max(rest_hi, q.x[0]);
      rest_speed = std::max(rest_speed, std::abs(q.vx[0]));
    }
  }
  CAPTURE(worst_ratio, at_limit, reach, s_theory, reach / s_theory, rest_hi - rest_lo, rest_speed);
  CHECK(always_touching);
  CHECK(worst_ratio <= 1.0 + 1e-9);
  CHECK(at_limit > 1000);  // plastic rolling most of the way: the cap is exercised
  // Stops no further than the constant-moment distance (the spring's
  // elastic travel, about dn / (2.25 mu_r) ~ 1e-6 m, is far below 0.5 %)...
  CHECK(reach <= s_theory * 1.005);
  // ...and not much earlier either: at the limit epsd2 is the constant moment.
  CHECK(reach >= s_theory * 0.98);
  // Then at rest, up to the elastic rocking of the undamped spring (epsd2
  // has no rolling damping): released from its limit moment, the spring
  // swings the centre by +-R theta_lim, theta_lim = mu_r R m g / kr, i.e.
  // +-dn / (2.25 mu_r) with kn dn = m g, at a peak speed from
  // M²/(2 kr) = 1/2 (7/5 m R²) w², i.e. v = sqrt(g dn) / (1.5 sqrt(7/5)).
  const double dn = std::pow(3.0 * r.mass * gravity / (4.0 * r.wall_contact.e_star * std::sqrt(radius)), 2.0 / 3.0);
  const double swing = 2.0 * dn / (2.25 * mu_r);
  const double rock_speed = std::sqrt(gravity * dn) / (1.5 * std::sqrt(1.4));
  CAPTURE(swing, rock_speed);
  CHECK(rest_hi - rest_lo <= 1.1 * swing);
  CHECK(rest_speed <= 1.1 * rock_speed);
}
