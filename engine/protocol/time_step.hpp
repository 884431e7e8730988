#pragma once
// The time step of a run: run.timestep_fraction of the Rayleigh time step
// of the smallest particle, shortened at low restitution, where the
// contacts' dashpots, not their springs, set the stability limit.
#include "engine/protocol/triaxial_spec.hpp"

namespace triaxcal::engine {

// Factor (<= 1) on the Rayleigh-based time step for a restitution e; 1 at
// e >= kTimeStepReferenceRestitution (time_step.cpp gives the derivation).
double damped_time_step_factor(double restitution);

// The time step [s] for a spec whose smallest particle has radius r_min [m].
double run_time_step(const TriaxialSpec& spec, double r_min);

}  // namespace triaxcal::engine
