#pragma once
// The cost of a run, from its protocol alone (docs/design.md section 7,
// "Cost of a plan"): the engine's time step, the steps of each phase, the
// particle-timesteps they make, and the wall time they take at a measured
// engine throughput. Nothing here reads stored runs.
//
//   dt          = run.timestep_fraction x Rayleigh step of the smallest particle
//                 (docs/design.md section 3; shortened below restitution 0.5,
//                 engine/protocol/time_step.hpp), from the same diameters the
//                 specimen generator draws
//   growth      = run.growth_steps (0 when the packing is stored or shared)
//   consol.     = kTypicalConsolidationWindows x the consolidation window
//   shear       = ceil(test.final_axial_strain / (test.axial_strain_rate_per_s x dt))
//
// At a fixed inertial number I = rate d50 sqrt(rho / p) the shear steps grow
// as sqrt(E / p), whatever the particles' size and density.
#include <cstdint>
#include <vector>

#include "engine/protocol/triaxial_spec.hpp"

namespace triaxcal::study {

// Typical number of consolidation windows of a run, both consolidation
// passes together (docs/design.md section 4, step 3: each pass ends after
// two windows in a row within run.consolidation_tolerance, so 4 is the
// least possible). The median that `bash bench/cost_estimate.sh
// --consolidation` measured over its 24 specimens (50-400 kPa, E 50-300
// MPa, 500 and 1,500 spheres) with engine 0.2.0: 20.5, from 14 to 52
// (bench/README.md, section "Cost estimate"). Measure again and update it
// when the servo or the consolidation criteria change.
inline constexpr double kTypicalConsolidationWindows = 20.5;

// Engine throughput on this machine, particle-timesteps per second of one
// thread: growth (few contacts, the radii changing) and the dense phases
// (consolidation and shear), each with and without rolling resistance (the
// rolling law's extra work per contact). Measured by
// study/throughput_probe.hpp.
struct EngineThroughput {
  double growth = 0.0;
  double dense = 0.0;
  double growth_rolling = 0.0;
  double dense_rolling = 0.0;
};

// The estimated steps of one run.
struct RunCost {
  double time_step_s = 0.0;
  std::int64_t particles = 0;
  std::uint64_t growth_steps = 0;         // 0: the packing is stored or prepared by another run
  std::uint64_t consolidation_steps = 0;  // typical
  std::uint64_t shear_steps = 0;          // exact: what the engine will run
  bool rolling_resistance = false;        // material.rolling_model != none and rolling_friction > 0
  double inertial_number = 0.0;           // I = rate d50 sqrt(rho / sigma3), at the start of shear

  [[nodiscard]] std::uint64_t steps() const { return growth_steps + consolidation_steps + shear_steps; }
  [[nodiscard]] double particle_steps() const {
    return static_cast<double>(particles) * static_cast<double>(steps());
  }
  [[nodiscard]] double growth_particle_steps() const {
    return static_cast<double>(particles) * static_cast<double>(growth_steps);
  }
};

// The time step the engine will use for this spec [s]: engine::run_time_step
// at the smallest of the diameters drawn for its seed, scaled as the
// specimen generator scales them. Throws engine::InputError for an unusable
// grading curve.
double engine_time_step(const engine::TriaxialSpec& spec);

// Steps of the shear phase at time step dt, rounded up as the engine rounds
// them (its last step reaches the final strain).
std::uint64_t shear_steps(const engine::TriaxialSpec& spec, double dt);

// Steps of one consolidation window: ten servo time constants
// (1 / boundary.servo_relaxation steps each), at least 50 steps
// (docs/design.md section 4, step 3).
std::uint64_t consolidation_window_steps(const engine::TriaxialSpec& spec);

// kTypicalConsolidationWindows windows, within what run.max_preparation_steps
// leaves after the growth.
std::uint64_t typical_consolidation_steps(const engine::TriaxialSpec& spec);

// The run's cost; `grows_packing` false when its packing is stored or
// prepared by another run of the plan.
RunCost estimate_run_cost(const engine::TriaxialSpec& spec, bool grows_packing);

// Wall seconds of one run on one thread at the given throughput.
double run_seconds(const RunCost& cost, const EngineThroughput& throughput);

// Wall seconds of runs on `workers` workers taking them in order, each run
// going to the first worker free (the runner's way), one core per worker.
double makespan_seconds(const std::vector<double>& run_seconds, int workers);

}  // namespace triaxcal::study
