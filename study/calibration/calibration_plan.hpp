#pragma once
// The cost of a calibration before it starts (`triaxcal calibrate
// --dry-run`, and the plan printed as a calibration begins): its budget of
// DEM runs times the cost of a run, each run's cost from its protocol
// (study/cost_model.hpp) at the centre of the free parameters' bounds. The
// calibration may stop sooner (no progress, or converged): this is the most
// it costs.
#include <optional>
#include <string>
#include <vector>

#include "results_db/results_db.hpp"
#include "study/calibration/calibration.hpp"
#include "study/cost_model.hpp"
#include "study/throughput_cache.hpp"

namespace triaxcal::study::calibration {

struct CalibrationPlan {
  int budget_runs = 0;
  // A point's runs (every fitted test at every seed) run together, and
  // the search goes a point at a time: at most this many runs at once.
  int runs_per_point = 0;
  std::vector<double> centre;   // free values at the centre of their bounds (key units, spec.free order)
  // The budget's runs: the fitted tests in turn at the centre; a run grows
  // its packing unless the database holds it or an earlier run prepared it.
  std::vector<RunCost> runs;
  int packings_prepared = 0;
  bool packing_follows_free = false;  // a free parameter changes the prepared specimen
  // One run with its growth, over the corners of the free bounds (the
  // cheapest and dearest run the search may ask for).
  double run_particle_steps_min = 0.0, run_particle_steps_max = 0.0;
  double particle_steps = 0.0;  // of the budget's runs
};

CalibrationPlan plan_calibration(const Design& design, const CalibrationSpec& spec, const results_db::ResultsDb& db);

// Wall seconds of the plan on `workers` workers, a point's runs at a time.
double calibration_wall_seconds(const CalibrationPlan& plan, const EngineThroughput& throughput, int workers);

// The plan as text (study/plan_text.hpp: the same per-run lines and the
// machine-readable last line).
std::string calibration_plan_text(const Design& design, const CalibrationSpec& spec, const CalibrationPlan& plan,
                                  const std::optional<ThroughputSource>& throughput, int workers);

}  // namespace triaxcal::study::calibration
