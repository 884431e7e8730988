// The epsd2 rolling stiffness, both ways material.rolling_stiffness offers
// (DESIGN.md section 3 and bench/peers): two spheres of R = 1 mm overlapping
// by 10 um roll on each other without slip (omega_i = -omega_j), so there is
// no tangential force and the torque is the rolling moment alone, growing by
// kr * 2 w dt a step. bench/peers/epsd2_probe.liggghts runs the same
// contact in the installed LIGGGHTS 3.8: after 100 steps of 1 us at
// w = 1 rad/s it prints a torque of -3.23248814257e-07 N m on sphere i, i.e.
// kr = kt R*² (1.616e-3 N m/rad), not 2.25 kn mu_r² R*² (2.83e-5 N m/rad).
#include <catch2/catch.hpp>

#include "engine/contact/contact_law.hpp"
#include "engine/contact/materials.hpp"

using namespace triaxcal::engine;

namespace {

double torque_after(RollingStiffness stiffness, int steps) {
  ParticleMaterial m;  // E 1e8, nu 0.25, e 0.5, mu 0.5
  m.rolling_friction = 0.1;
  m.rolling_model = RollingModel::epsd2;
  m.rolling_stiffness = stiffness;
  const ContactCoefficients c = particle_pair_coefficients(m);
  const double r = 1.0e-3, overlap = 1.0e-5, dt = 1.0e-6;
  const double mass = 2650.0 * 4.18879 * r * r * r;
  ContactInput in{{-1.0, 0.0, 0.0}, overlap, 0.5 * r, 0.5 * mass, r, r, {0, 0, 0}, {0, 0, 1.0}, {0, 0, -1.0}};
  ContactHistory h;
  ContactResult out{};
  for (int s = 0; s < steps; ++s) out = compute_contact(c, in, h, dt);
  CHECK(norm(out.force - out.normal_force * in.normal) < 1e-12 * out.normal_force);  // no tangential force
  return out.torque_i.z;
}

}  // namespace

TEST_CASE("epsd2 rolling stiffness: ai2011 and the LIGGGHTS 3.8 variant", "[contact][rolling]") {
  const double root = hertz::contact_root(0.5e-3, 1.0e-5);
  const ParticleMaterial m;
  const ContactCoefficients c = particle_pair_coefficients(m);
  const double kn = hertz::normal_stiffness(c.e_star, root), kt = hertz::tangential_stiffness(c.g_star, root);
  const double rotation = 100 * 2.0 * 1.0e-6;  // relative rolling angle after 100 steps [rad]

  SECTION("ai2011 (default): kr = 2.25 kn mu_r^2 R*^2") {
    CHECK(torque_after(RollingStiffness::ai2011, 100) ==
          Approx(-2.25 * kn * 0.01 * 0.25e-6 * rotation).epsilon(1e-9));
  }
  SECTION("liggghts: kr = kt R*^2, as the installed LIGGGHTS measures") {
    const double t = torque_after(RollingStiffness::liggghts, 100);
    CHECK(t == Approx(-kt * 0.25e-6 * rotation).epsilon(1e-9));
    CHECK(t == Approx(-3.23248814257e-07).epsilon(1e-6));
  }
  SECTION("both are capped at mu_r R* |Fn|") {
    const double cap = 0.1 * 0.5e-3 * kn * 1.0e-5;
    CHECK(torque_after(RollingStiffness::liggghts, 2000) == Approx(-cap).epsilon(1e-9));
  }
  SECTION("the default is DESIGN.md's") {
    CHECK(ParticleMaterial::from_table_defaults().rolling_stiffness == RollingStiffness::ai2011);
    CHECK(rolling_stiffness_from_name(rolling_stiffness_name(RollingStiffness::liggghts)) ==
          RollingStiffness::liggghts);
    CHECK_THROWS(rolling_stiffness_from_name("linear"));
  }
}
