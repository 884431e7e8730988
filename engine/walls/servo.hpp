#pragma once
// Servo control of a wall to hold a target stress (DESIGN.md section 4).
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
#include <algorithm>
#include <cmath>

namespace triaxcal::engine {

struct ServoSettings {
  double relaxation;     // r: fraction of the force error corrected per step
  double max_speed;      // [m/s]
  double integral_gain;  // g: fraction of the error integrated per step
};

// Speed of the wall away from the particles (negative: towards them).
// `integral` is the servo's accumulated error [N], updated in place.
inline double servo_speed(double measured_force, double target_force, double stiffness, double dt,
                          const ServoSettings& s, double& integral) {
  if (stiffness <= 0.0) {
    integral = 0.0;  // out of contact: nothing to integrate
    return -s.max_speed;
  }
  const double error = measured_force - target_force;
  const double speed = s.relaxation * (error + integral) / (stiffness * dt);
  const double clamped = std::clamp(speed, -s.max_speed, s.max_speed);
  // Integrate only while the speed is not clamped (no wind-up).
  if (clamped == speed) integral += s.integral_gain * error;
  return clamped;
}

}  // namespace triaxcal::engine
