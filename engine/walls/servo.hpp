#pragma once
// Servo control of a wall to hold a target stress (docs/design.md section 4).
//
// The gain follows from the wall's contact stiffness: moving the wall by
// (F - F_target) / k would cancel the force error if the particles stayed
// put, so each step it moves a declared fraction `relaxation` of that
// (parameter boundary.servo_relaxation), never faster than `max_speed`
// (boundary.servo_max_speed_m_s). With no contacts (k = 0) the wall
// approaches the particles at max_speed.
//
// A wall that must keep moving (a dilating specimen pushes the lateral
// boundary out all through shear) would lag behind its target under
// proportional control alone, by an error that grows with its speed; an
// integral term (boundary.servo_integral_gain, the fraction of the error
// added to the integral each step) removes that lag. In steps, the loop is
// l² + r l + r g = 0, with damping ratio sqrt(r / g) / 2: g <= r / 2 keeps
// it at or above 0.7.
//
// The contacts' dashpots (Fn = kn dn - gn vn, contact_law.hpp) answer the
// wall's own speed at once: a wall moving at u towards the particles adds
// G u to the measured force, G = sum of gn over its contacts. Proportional
// control on that force feeds the wall's speed straight back into itself
// with the per-step gain r d, d = G / (k dt): with the particles held still
// the error obeys e[n+1] = (1 - r - r d) e[n] + r d e[n-1], which has a
// root at -1 once r (1 + 2 d) reaches 2, that is d = 9.5 at r = 0.1. Low
// restitution gets there (e = 0.1 gives d of about 12 at 100 kPa, E = 100
// MPa and 0.2 of the Rayleigh step, e = 0.2 about 9; d grows as the step
// shrinks): the wall chatters between +-max_speed every other step and
// hardly travels, so a loose specimen takes tens of times longer to
// consolidate, or never does. The proportional term therefore acts on the
// force less the wall's own dashpot part, F + G v (v the present speed away
// from the particles), whose loop is that of an undamped contact (root
// 1 - r) whatever the restitution; the integral keeps the measured force, so
// a wall moving steadily still holds its target. At rest (v = 0) the two
// forces are the same.
#include <algorithm>
#include <cmath>

namespace triaxcal::engine {

struct ServoSettings {
  double relaxation;     // r: fraction of the force error corrected per step
  double max_speed;      // [m/s]
  double integral_gain;  // g: fraction of the error integrated per step
};

// What a servo reads off its wall at the end of a step.
struct WallLoad {
  double force;      // sum of the contact normal forces, compressive positive [N]
  double stiffness;  // sum of the contact normal stiffnesses kn [N/m]
  double damping;    // sum of the contact normal damping coefficients gn [N s/m]
  double speed;      // present speed away from the particles [m/s]
};

// Speed of the wall away from the particles (negative: towards them).
// `integral` is the servo's accumulated error [N], updated in place.
inline double servo_speed(const WallLoad& load, double target_force, double dt, const ServoSettings& s,
                          double& integral) {
  if (load.stiffness <= 0.0) {
    integral = 0.0;  // out of contact: nothing to integrate
    return -s.max_speed;
  }
  const double error = load.force - target_force;
  const double own_dashpot = -load.damping * load.speed;  // the force the wall's own speed adds
  const double speed = s.relaxation * (error - own_dashpot + integral) / (load.stiffness * dt);
  const double clamped = std::clamp(speed, -s.max_speed, s.max_speed);
  // Integrate only while the speed is not clamped (no wind-up).
  if (clamped == speed) integral += s.integral_gain * error;
  return clamped;
}

}  // namespace triaxcal::engine
