#pragma once
// Hertz–Mindlin contact formulas as small pure functions (docs/design.md
// section 3; the model LIGGGHTS calls `hertz` with `tangential history`).
// Each takes numbers and returns numbers so a unit test can call it
// directly; contact_law.hpp composes them in a fixed order.
#include <cmath>
#include <numbers>

namespace triaxcal::engine::hertz {

// Effective radius 1/R* = 1/Ri + 1/Rj. A wall is Rj = infinity: R* = Ri.
constexpr double effective_radius(double ri, double rj) { return ri * rj / (ri + rj); }

// Effective mass 1/m* = 1/mi + 1/mj, from inverse masses (a wall: inv 0).
constexpr double effective_mass_from_inverse(double inv_mi, double inv_mj) {
  return 1.0 / (inv_mi + inv_mj);
}

// Effective Young's modulus 1/E* = (1 - nui²)/Ei + (1 - nuj²)/Ej.
constexpr double effective_young(double ei, double nui, double ej, double nuj) {
  return 1.0 / ((1.0 - nui * nui) / ei + (1.0 - nuj * nuj) / ej);
}

// Effective shear modulus 1/G* = 2(2 - nui)(1 + nui)/Ei + 2(2 - nuj)(1 + nuj)/Ej.
constexpr double effective_shear(double ei, double nui, double ej, double nuj) {
  return 1.0 / (2.0 * (2.0 - nui) * (1.0 + nui) / ei + 2.0 * (2.0 - nuj) * (1.0 + nuj) / ej);
}

// Damping ratio from restitution: beta = ln(e) / sqrt(ln²(e) + pi²); beta <= 0.
inline double damping_beta(double restitution) {
  const double l = std::log(restitution);
  return l / std::sqrt(l * l + std::numbers::pi * std::numbers::pi);
}

// Contact-radius factor sqrt(R* dn), shared by every stiffness below.
inline double contact_root(double r_eff, double overlap) { return std::sqrt(r_eff * overlap); }

// Sn = 2 E* sqrt(R* dn): the normal tangent stiffness.
constexpr double normal_modulus_sn(double e_star, double root) { return 2.0 * e_star * root; }

// St = 8 G* sqrt(R* dn): the tangential stiffness (= kt).
constexpr double tangential_stiffness(double g_star, double root) { return 8.0 * g_star * root; }

// kn = 4/3 E* sqrt(R* dn): secant stiffness, so kn dn = 4/3 E* sqrt(R*) dn^(3/2).
constexpr double normal_stiffness(double e_star, double root) { return (4.0 / 3.0) * e_star * root; }

// Viscous damping coefficient g = -2 sqrt(5/6) beta sqrt(S m*) (>= 0), used
// with S = Sn for the normal and S = St for the tangential direction.
inline double damping_coefficient(double beta, double stiffness_s, double m_eff) {
  return -2.0 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(stiffness_s * m_eff);
}

// Elastic energy stored in a Hertz contact: integral of kn dn d(dn)
// = 8/15 E* sqrt(R*) dn^(5/2).
inline double elastic_energy(double e_star, double r_eff, double overlap) {
  return (8.0 / 15.0) * e_star * std::sqrt(r_eff) * std::pow(overlap, 2.5);
}

// Duration of an elastic Hertz impact at normal approach speed v
// (Johnson, Contact Mechanics, section 11.4): t = 2.868 (m*² / (R* E*² v))^(1/5).
inline double elastic_contact_duration(double m_eff, double r_eff, double e_star, double v) {
  // Energy balance 1/2 m* v² = 8/15 E* sqrt(R*) dmax^(5/2) gives the maximum
  // overlap; the time to reach it is (dmax / v) * I with
  // I = integral_0^1 dx / sqrt(1 - x^(5/2)) = (2/5) B(2/5, 1/2) = 1.4716.
  const double integral = 0.4 * std::tgamma(0.4) * std::tgamma(0.5) / std::tgamma(0.9);
  const double delta_max = std::pow(15.0 * m_eff * v * v / (16.0 * e_star * std::sqrt(r_eff)), 0.4);
  return 2.0 * integral * delta_max / v;
}

// Rayleigh time step pi R sqrt(rho / G) / (0.1631 nu + 0.8766), G = E / (2(1 + nu)).
inline double rayleigh_time_step(double r_min, double density, double young, double poisson) {
  const double g = young / (2.0 * (1.0 + poisson));
  return std::numbers::pi * r_min * std::sqrt(density / g) / (0.1631 * poisson + 0.8766);
}

}  // namespace triaxcal::engine::hertz
