#pragma once
// Servo control of a wall to hold a target stress (DESIGN.md section 4).
//
// The gain follows from the wall's contact stiffness: moving the wall by
// (F - F_target) / k would cancel the force error if the particles stayed
// put, so each step it moves a declared fraction `relaxation` of that
// (parameter boundary.servo_relaxation), never faster than `max_speed`
// (boundary.servo_max_speed_m_s). With no contacts (k = 0) the wall
// approaches the particles at max_speed.
#include <algorithm>
#include <cmath>

namespace triaxcal::engine {

struct ServoSettings {
  double relaxation;  // fraction of the force error corrected per step
  double max_speed;   // [m/s]
};

// Speed of the wall away from the particles (negative: towards them).
inline double servo_speed(double measured_force, double target_force, double stiffness, double dt,
                          const ServoSettings& s) {
  if (stiffness <= 0.0) return -s.max_speed;
  const double speed = s.relaxation * (measured_force - target_force) / (stiffness * dt);
  return std::clamp(speed, -s.max_speed, s.max_speed);
}

}  // namespace triaxcal::engine
