#pragma once
// The text of a plan's cost (`triaxcal run --dry-run`, and the calibration
// plan): particle-timesteps and wall time per kind of run and in total,
// with where the figures come from (docs/design.md section 7, "Cost of a
// plan"). The last line is machine-readable:
//   estimate runs=N particle_steps=X wall_s=Y workers=J
#include <optional>
#include <string>
#include <vector>

#include "study/cost_model.hpp"
#include "study/design.hpp"
#include "study/runner.hpp"
#include "study/throughput_cache.hpp"

namespace triaxcal::study {

// "0.19 s", "42 s", "3.5 min", "2.1 h"; "unknown" for a negative time.
std::string duration_text(double seconds);

// One line per kind of run (runs of equal steps and particles), at most
// `max_lines`, each starting with `indent`: its runs, particles, steps of
// each phase, particle-timesteps and (with a throughput) wall time each,
// the time step and the inertial number.
std::string run_cost_lines(const std::vector<RunCost>& runs, const std::optional<EngineThroughput>& throughput,
                           const std::string& indent, std::size_t max_lines = 8);

// How the steps are estimated, and the sqrt(E / p) rule, in two lines.
std::string cost_rule_text(const std::string& indent);

// Where the throughput comes from: its figures, the build, when it was
// measured and the cache file.
std::string throughput_text(const ThroughputSource& source, const std::string& indent);

// A note that the wall times will run longer, when the machine's load
// average and the plan's workers exceed its cores (the estimate assumes a
// free core per worker); "" otherwise.
std::string machine_load_text(double load_average, unsigned cores, int workers);
// The same for this machine now (its 1-minute load average and cores).
std::string machine_load_note(int workers);

// The machine-readable last line.
std::string estimate_line(int runs, double particle_steps, std::optional<double> wall_seconds, int workers);

// The whole plan of a study on `workers` workers; without a throughput the
// wall time is left unknown.
std::string study_plan_text(const Design& design, const StudyPlan& plan,
                            const std::optional<ThroughputSource>& throughput, int workers);

}  // namespace triaxcal::study
