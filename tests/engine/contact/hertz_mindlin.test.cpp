#include "engine/contact/hertz_mindlin.hpp"

#include <catch2/catch.hpp>

using namespace triaxcal::engine;

TEST_CASE("effective values combine as in docs/design.md section 3", "[contact]") {
  CHECK(hertz::effective_radius(1.0, 1.0) == Approx(0.5));
  CHECK(hertz::effective_radius(2.0, 1.0e300) == Approx(2.0));
  // Equal materials: E* = E / (2 (1 - nu²)), G* = E / (4 (2 - nu)(1 + nu)).
  const double e = 1e8, nu = 0.25;
  CHECK(hertz::effective_young(e, nu, e, nu) == Approx(e / (2.0 * (1.0 - nu * nu))));
  CHECK(hertz::effective_shear(e, nu, e, nu) == Approx(e / (4.0 * (2.0 - nu) * (1.0 + nu))));
}

TEST_CASE("damping ratio follows from restitution", "[contact]") {
  CHECK(hertz::damping_beta(1.0) == Approx(0.0).margin(1e-15));
  // ln(0.5) / sqrt(ln²(0.5) + pi²) = -0.21545...
  CHECK(hertz::damping_beta(0.5) == Approx(-0.2154537).epsilon(1e-6));
  CHECK(hertz::damping_beta(0.1) < hertz::damping_beta(0.9));
}

TEST_CASE("Hertz normal force is 4/3 E* sqrt(R*) dn^(3/2)", "[contact]") {
  const double e_star = 2e7, r = 1e-3, dn = 1e-6;
  const double kn = hertz::normal_stiffness(e_star, hertz::contact_root(r, dn));
  CHECK(kn * dn == Approx(4.0 / 3.0 * e_star * std::sqrt(r) * std::pow(dn, 1.5)));
  // Elastic energy is the integral of the force: dU/d(dn) = kn dn.
  const double h = 1e-10;
  const double du = (hertz::elastic_energy(e_star, r, dn + h) - hertz::elastic_energy(e_star, r, dn - h)) / (2 * h);
  CHECK(du == Approx(kn * dn).epsilon(1e-6));
}

TEST_CASE("Rayleigh time step of the LIGGGHTS benchmark material", "[contact]") {
  // r = 0.5 mm, rho = 2650, E = 1e8, nu = 0.25: G = 4e7 Pa.
  const double dt = hertz::rayleigh_time_step(0.5e-3, 2650.0, 1e8, 0.25);
  const double expect = 3.14159265358979 * 0.5e-3 * std::sqrt(2650.0 / 4e7) / (0.1631 * 0.25 + 0.8766);
  CHECK(dt == Approx(expect));
  CHECK(dt > 2e-6);  // the benchmark's dt is a fraction of it
}
