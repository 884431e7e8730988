#pragma once
// The study runner (issue 4): turns a design into runs, runs what the
// database does not hold yet on N parallel workers (one simulation per
// worker), and stores each run as it finishes. The calling thread is the
// database's only writer; workers only simulate.
//
// Failure and interruption: a run that throws is stored as failed with its
// reason and the study goes on; when `cancelled` turns true no new run
// starts and the runs in flight are stopped and stored as interrupted. A
// process killed outright loses only its runs in flight (each run is
// stored in one transaction); the next start marks them interrupted and
// runs them again.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "results_db/results_db.hpp"
#include "study/cost_model.hpp"
#include "study/design.hpp"

namespace triaxcal::study {

struct RunnerProgress {
  int total = 0;      // runs of the design
  int stored = 0;     // done before this invocation
  int done = 0;       // finished now
  int failed = 0;
  int in_flight = 0;
  int remaining = 0;  // not started yet
  double eta_seconds = -1.0;  // < 0: unknown
};

struct RunnerOptions {
  int jobs = 1;                // parallel workers
  bool retry_failed = false;   // run stored failures again
  std::function<bool()> cancelled;
  std::function<void(const RunnerProgress&)> progress;
  std::string host;            // recorded with each run
};

struct RunnerReport {
  int total = 0, already_done = 0, done = 0, failed = 0, interrupted = 0, skipped_failed = 0;
  int packings_reused = 0;
  double wall_seconds = 0.0;
  double database_seconds = 0.0;  // time the writer spent in the database
};

// The plan of a design against a database, without running anything. The
// costs come from each run's protocol (study/cost_model.hpp); the database
// only says which runs and packings are stored.
struct StudyPlan {
  int total = 0;
  int stored_done = 0;
  int stored_failed = 0;
  int to_run = 0;
  int packings_cached = 0;   // runs whose prepared packing is stored already
  int packings_shared = 0;   // runs that can reuse a packing another run of the plan prepares
  std::vector<RunCost> runs;          // the runs to do, in plan order
  double particle_steps = 0.0;        // estimated cost of the runs to do
  double particle_steps_saved = 0.0;  // by the packing cache (the growth it skips)
};

StudyPlan plan_study(const Design& design, const results_db::ResultsDb& db, bool retry_failed = false);

// Runs on options.jobs threads of this process.
RunnerReport run_study(const Design& design, results_db::ResultsDb& db, const RunnerOptions& options);

class Executor;
// Runs on the given executor (threads, or MPI ranks); options.jobs is unused.
RunnerReport run_study(const Design& design, results_db::ResultsDb& db, const RunnerOptions& options,
                       Executor& executor);

// Runs an explicit list of runs for `study` (stored with upsert_study; each
// run attached to it at its `point`), skipping those already done: what a
// calibration asks for, point by point. Same storage, failure and
// interruption rules as run_study.
RunnerReport run_runs(const results_db::StudyRecord& study, const std::vector<RunSpec>& runs,
                      results_db::ResultsDb& db, const RunnerOptions& options, Executor& executor);

}  // namespace triaxcal::study
