#pragma once
// Rolling-resistance formulas (docs/design.md section 3) as pure functions.
#include "engine/core/vec3.hpp"

namespace triaxcal::engine::rolling {

// epsd2 rolling stiffness kr = 2.25 kn mu_r² R*² (Iwashita & Oda 1998;
// Ai et al. 2011, Powder Technol. 206, eq. 11 with the Hertz kn).
constexpr double epsd2_stiffness(double kn, double mu_r, double r_eff) {
  return 2.25 * kn * mu_r * mu_r * r_eff * r_eff;
}

// The epsd2 rolling stiffness LIGGGHTS 3.8 computes, kr = kt R*² with kt the
// Mindlin tangential stiffness (rolling_model_epsd2.h: `kr = kt*reff*reff`;
// its epsd2 page defines k_r from k_t too: the 2.25 kn mu_r² R*² of Ai et
// al. is its `epsd` model, which the epsd2 of docs/design.md section 3 takes without the
// dashpot). Independent of mu_r; 57 times epsd2_stiffness at nu = 0.25 and
// mu_r = 0.1 (bench/peers/epsd2_probe.liggghts measures it).
constexpr double liggghts_epsd2_stiffness(double kt, double r_eff) { return kt * r_eff * r_eff; }

// The stiffness chosen by two weights, without a branch (the pair kernel is
// vectorised): (1, 0) gives epsd2_stiffness exactly, (0, 1) gives
// liggghts_epsd2_stiffness exactly (x * 1 + 0 * y == x for finite y).
constexpr double weighted_epsd2_stiffness(double kn, double kt, double mu_r, double r_eff, double w_ai,
                                          double w_liggghts) {
  return w_ai * epsd2_stiffness(kn, mu_r, r_eff) + w_liggghts * liggghts_epsd2_stiffness(kt, r_eff);
}

// Limit moment of both rolling models: mu_r R* |Fn|.
inline double limit_moment(double mu_r, double r_eff, double normal_force) {
  return mu_r * r_eff * std::abs(normal_force);
}

// The tangential part of the relative rotation rate w_i - w_j: the normal
// part is twisting, which neither model resists.
constexpr Vec3 rolling_rate(const Vec3& wi, const Vec3& wj, const Vec3& n) {
  const Vec3 w = wi - wj;
  return w - dot(w, n) * n;
}

// epsd2: the spring moment accumulates Mr += -kr dtheta_r with
// dtheta_r = w_r dt, then is capped at the limit moment (plastic rolling).
// `moment` is the contact's history (the moment on particle i), already in
// the current tangent plane; it is updated in place.
inline Vec3 epsd2_moment(Vec3& moment, const Vec3& w_roll, double kr, double dt, double limit) {
  moment -= (kr * dt) * w_roll;
  const double mag = norm(moment);
  if (mag > limit) moment *= limit / mag;
  return moment;
}

// cdt: a constant moment of the limit size opposing the rolling rate.
inline Vec3 cdt_moment(const Vec3& w_roll, double limit) {
  const double mag = norm(w_roll);
  if (mag <= 0.0) return {};
  return (-limit / mag) * w_roll;
}

}  // namespace triaxcal::engine::rolling
