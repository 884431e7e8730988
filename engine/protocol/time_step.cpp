#include "engine/protocol/time_step.hpp"

#include <algorithm>
#include <cmath>

#include "engine/contact/hertz_mindlin.hpp"

namespace triaxcal::engine {
namespace {

// The restitution at which run.timestep_fraction keeps its margin to the
// stability limit unchanged: its default 0.2 was set, and is stable, at the
// default restitution 0.5 (loose 500-sphere cylinders consolidate in 1 200-
// 1 700 steps at 0.2 and 0.25, slow down at 0.3).
constexpr double kTimeStepReferenceRestitution = 0.5;

// Damping ratio of the fastest strongly damped mode: a contact's tangential
// sliding, which moves the contact point through the particles' rotation as
// well as their translation. A tangential force f changes the contact
// point's velocity at f (1/m* + 2.5/m*) for solid spheres (r²/I = 2.5/m
// each), an effective mass m*/3.5, while the tangential dashpot is
// gt = 2 sqrt(5/6) |beta| sqrt(kt m*) (hertz::damping_coefficient); so
// zeta = gt / (2 sqrt(kt m*/3.5)) = sqrt(35/12) |beta|.
double tangential_damping_ratio(double restitution) {
  return std::sqrt(35.0 / 12.0) * std::abs(hertz::damping_beta(restitution));
}

// Central-difference (velocity Verlet) stability limit of a mode with
// damping ratio zeta, relative to the undamped limit 2 / omega:
// sqrt(1 + zeta²) - zeta.
double damped_stability_factor(double zeta) { return std::sqrt(1.0 + zeta * zeta) - zeta; }

}  // namespace

// Scaling the step by the damped limit relative to that at the reference
// restitution keeps the margin the fraction has there. Measured: the
// fraction at which consolidation of loose 500-sphere cylinders (8 rings,
// platen friction 0.6) starts to fail follows 0.35 x damped_stability_factor
// within 5 % from e = 0.05 to 0.5 (0.13, 0.14, 0.17, 0.20, between 0.25 and
// 0.3); beyond it, kinetic energy grows in the particles' rotations, a
// specimen at e = 0.1 flowed instead of consolidating. Above the reference
// the step stays at the fraction (never longer than the elastic estimate).
double damped_time_step_factor(double restitution) {
  const double reference = damped_stability_factor(tangential_damping_ratio(kTimeStepReferenceRestitution));
  return std::min(1.0, damped_stability_factor(tangential_damping_ratio(restitution)) / reference);
}

double run_time_step(const TriaxialSpec& spec, double r_min) {
  const ParticleMaterial& m = spec.material;
  return spec.timestep_fraction * damped_time_step_factor(m.restitution) *
         hertz::rayleigh_time_step(r_min, m.density, m.young_modulus, m.poisson_ratio);
}

}  // namespace triaxcal::engine
