#include "study/runner.hpp"

#include "study/executor.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <thread>

#include "engine/io/packing_io.hpp"
#include "engine/protocol/triaxial_test.hpp"
#include "engine/version.hpp"
#include "study/run_outcome.hpp"
#include "study/spec_file.hpp"

namespace triaxcal::study {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

results_db::RunRecord record_of(const RunSpec& run) {
  results_db::RunRecord r;
  r.key = run.key;
  r.status = results_db::RunStatus::pending;
  nlohmann::json values = nlohmann::json::object();
  for (const auto& [k, v] : run.values) values[k] = v;
  r.parameters_json = values.dump();
  r.seed = run.seed;
  r.confining_pressure_kPa = run.confining_pressure_kPa;
  r.spec_text = canonical_spec_text(run.spec);
  r.engine_version = engine::kEngineVersion;
  return r;
}

bool needs_run(const std::optional<results_db::RunRecord>& stored, bool retry_failed) {
  if (!stored) return true;
  if (stored->status == results_db::RunStatus::done) return false;
  if (stored->status == results_db::RunStatus::failed) return retry_failed;
  return true;  // pending, running (stale), interrupted
}

}  // namespace

StudyPlan plan_study(const Design& design, const results_db::ResultsDb& db, bool retry_failed) {
  StudyPlan plan;
  const auto runs = expand_runs(design);
  plan.total = static_cast<int>(runs.size());
  std::set<std::string> packings_planned;
  for (const auto& run : runs) {
    const auto stored = db.find_run(run.key);
    if (stored && stored->status == results_db::RunStatus::done) ++plan.stored_done;
    if (stored && stored->status == results_db::RunStatus::failed) ++plan.stored_failed;
    if (!needs_run(stored, retry_failed)) continue;
    ++plan.to_run;
    const std::string pk = packing_key(run.spec);
    bool grows = true;
    if (db.find_packing(pk)) {
      ++plan.packings_cached;
      grows = false;
    } else if (!packings_planned.insert(pk).second) {
      ++plan.packings_shared;
      grows = false;
    }
    const RunCost cost = estimate_run_cost(run.spec, grows);
    plan.particle_steps += cost.particle_steps();
    if (!grows) plan.particle_steps_saved += static_cast<double>(cost.particles) * run.spec.growth_steps;
    plan.runs.push_back(cost);
  }
  return plan;
}

RunnerReport run_study(const Design& design, results_db::ResultsDb& db, const RunnerOptions& options) {
  ThreadExecutor threads(std::max(1, options.jobs));
  return run_study(design, db, options, threads);
}

RunnerReport run_study(const Design& design, results_db::ResultsDb& db, const RunnerOptions& options,
                       Executor& executor) {
  return run_runs({design.name, to_string(design.kind), design.text, design.path}, expand_runs(design), db, options,
                  executor);
}

RunnerReport run_runs(const results_db::StudyRecord& study, const std::vector<RunSpec>& all_runs,
                      results_db::ResultsDb& db, const RunnerOptions& options, Executor& executor) {
  const auto t_start = Clock::now();
  RunnerReport report;
  double db_seconds = 0.0;
  const auto timed_db = [&](auto&& fn) {
    const auto t = Clock::now();
    fn();
    db_seconds += seconds_since(t);
  };

  // A run asked for twice (two points that round onto one) runs once.
  std::vector<RunSpec> runs;
  std::set<std::string> seen;
  for (const auto& run : all_runs)
    if (seen.insert(run.key).second) runs.push_back(run);
  report.total = static_cast<int>(runs.size());
  std::deque<Job> todo;
  timed_db([&] {
    db.recover_stale_runs();
    db.upsert_study(study);
    for (const auto& run : runs) {
      db.attach_run(study.name, run.point, record_of(run));
      const auto stored = db.find_run(run.key);
      if (stored && stored->status == results_db::RunStatus::done) {
        ++report.already_done;
        continue;
      }
      if (stored && stored->status == results_db::RunStatus::failed && !options.retry_failed) {
        ++report.skipped_failed;
        continue;
      }
      todo.push_back({run, std::nullopt});
    }
  });

  const int jobs = std::max(1, executor.capacity());
  std::set<std::string> packings_in_progress;
  std::vector<double> durations;
  const auto cancelled = [&] { return options.cancelled && options.cancelled(); };

  const auto progress = [&] {
    if (!options.progress) return;
    RunnerProgress p;
    p.total = report.total;
    p.stored = report.already_done;
    p.done = report.done;
    p.failed = report.failed;
    p.in_flight = executor.in_flight();
    p.remaining = static_cast<int>(todo.size());
    if (!durations.empty()) {
      double mean = 0.0;
      for (double d : durations) mean += d;
      mean /= static_cast<double>(durations.size());
      p.eta_seconds = mean * (p.remaining + 0.5 * p.in_flight) / jobs;
    }
    options.progress(p);
  };

  progress();
  while (!todo.empty() || executor.in_flight() > 0) {
    // Launch while there is room, unless stopping.
    while (!cancelled() && !todo.empty() && executor.in_flight() < jobs) {
      // Prefer a run whose packing is not being prepared by a run in flight:
      // it can then reuse the stored packing when that run finishes.
      auto pick = todo.begin();
      for (auto it = todo.begin(); it != todo.end(); ++it)
        if (!packings_in_progress.count(packing_key(it->run.spec))) {
          pick = it;
          break;
        }
      Job job = std::move(*pick);
      todo.erase(pick);
      const std::string pk = packing_key(job.run.spec);
      timed_db([&] {
        if (const auto text = db.find_packing(pk)) {
          job.packing = engine::parse_packing(*text, "packing cache " + pk);
          ++report.packings_reused;
        }
        db.mark_running(job.run.key, options.host);
      });
      if (!job.packing) packings_in_progress.insert(pk);
      executor.launch(std::move(job), cancelled);
      progress();
    }
    if (executor.in_flight() == 0) break;  // cancelled with nothing in flight

    // Wait for runs to finish (or poll the cancel flag now and then).
    for (auto& f : executor.wait(std::chrono::milliseconds(200))) {
      packings_in_progress.erase(f.packing_key);
      timed_db([&] {
        if (f.ok) {
          db.store_result(f.key, f.outcome);
          ++report.done;
          durations.push_back(f.seconds);
        } else if (f.interrupted) {
          db.store_failure(f.key, results_db::RunStatus::interrupted, f.error, f.seconds);
          ++report.interrupted;
        } else {
          db.store_failure(f.key, results_db::RunStatus::failed, f.error, f.seconds);
          ++report.failed;
        }
        if (f.prepared && !db.find_packing(f.packing_key))
          db.store_packing(f.packing_key, static_cast<std::int64_t>(f.prepared->spheres.size()),
                           engine::format_packing(*f.prepared));
      });
      progress();
    }
  }
  report.wall_seconds = seconds_since(t_start);
  report.database_seconds = db_seconds;
  return report;
}

}  // namespace triaxcal::study
