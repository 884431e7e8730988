#pragma once
// The cost of a calibration before it starts (`triaxcal calibrate
// --dry-run`, and the plan printed as a calibration begins): its budget of
// DEM runs times the cost of a run, each run's cost from its protocol
// (study/cost_model.hpp) at the centre of the free parameters' bounds. The
// calibration may stop sooner (no progress, or converged): this is the most
// it costs. With a budget in particle-timesteps as well, the plan says which
// of the two binds and keeps the runs the binding one pays for at the
// centre. And what each bound costs: a run at each free parameter's lower
// bound, centre and upper bound (the others at the centre), and at the
// limit extend_bounds may widen it to; a stiffer E costs more, the shear
// steps growing as sqrt(E / p) (docs/design.md section 7, "Cost of a plan").
// Before the search, measuring the spheres' porosity limits
// (porosity_limits.hpp) costs a preparation per limit not cached yet: the
// plan counts it in its total, outside the budgets.
#include <optional>
#include <string>
#include <vector>

#include "results_db/results_db.hpp"
#include "study/calibration/calibration.hpp"
#include "study/cost_model.hpp"
#include "study/throughput_cache.hpp"

namespace triaxcal::study::calibration {

// A run's particle-timesteps (with its growth) as one free parameter moves
// over its bounds, the others at the centre.
struct BoundCost {
  std::string key;
  double lower = 0.0, upper = 0.0;  // the bounds (key units)
  double at_lower = 0.0, at_centre = 0.0, at_upper = 0.0;
  // Where extend_bounds may take the upper bound (bound_extension.hpp), and
  // a run there; absent when the upper bound is at its limit.
  std::optional<double> upper_limit;
  double at_upper_limit = 0.0;
};

struct CalibrationPlan {
  int budget_runs = 0;                           // runs the plan holds (the binding budget's)
  int budget_runs_given = 0;                     // calibration.budget_runs
  std::optional<double> budget_particle_steps;   // calibration.budget_particle_steps
  bool particle_steps_bind = false;              // the particle-step budget pays for fewer runs
  // A point's runs (every fitted test at every seed) run together, and
  // the search goes a point at a time: at most this many runs at once.
  int runs_per_point = 0;
  std::vector<double> centre;   // free values at the centre of their bounds (key units, spec.free order)
  // The budget's runs: the fitted tests in turn at the centre; a run grows
  // its packing unless the database holds it or an earlier run prepared it.
  std::vector<RunCost> runs;
  int low_fidelity_runs = 0;  // of them, the first on the small specimens (multi-fidelity)
  int packings_prepared = 0;
  bool packing_follows_free = false;  // a free parameter changes the prepared specimen
  // One run with its growth, over the corners of the free bounds (the
  // cheapest and dearest run the search may ask for).
  double run_particle_steps_min = 0.0, run_particle_steps_max = 0.0;
  double particle_steps = 0.0;  // of the budget's runs
  std::vector<BoundCost> bound_costs;  // for the free parameters that change a run's cost
  // Measuring the spheres' porosity limits before the search
  // (porosity_limits.hpp): the states the database does not hold yet, each
  // a growth and a consolidation; outside the budgets, inside the total.
  int porosity_limit_states = 0;         // the measurement needs (0: none needed)
  int porosity_limit_states_cached = 0;  // of them, stored already
  std::vector<RunCost> porosity_limit_runs;
  double porosity_limit_particle_steps = 0.0;
};

CalibrationPlan plan_calibration(const Design& design, const CalibrationSpec& spec, const results_db::ResultsDb& db);

// Wall seconds of the plan on `workers` workers, a point's runs at a time.
double calibration_wall_seconds(const CalibrationPlan& plan, const EngineThroughput& throughput, int workers);

// The plan as text (study/plan_text.hpp: the same per-run lines and the
// machine-readable last line).
std::string calibration_plan_text(const Design& design, const CalibrationSpec& spec, const CalibrationPlan& plan,
                                  const std::optional<ThroughputSource>& throughput, int workers);

}  // namespace triaxcal::study::calibration
