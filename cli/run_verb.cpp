// `triaxcal run DESIGN.toml [--db FILE] [--jobs N] [--dry-run]`: run a
// study, storing every run in the results database; a rerun runs only
// what is missing.
#include <filesystem>
#include <fmt/core.h>
#include <thread>
#include <unistd.h>

#include "cli/exit_status.hpp"
#include "cli/interrupt.hpp"
#include "cli/progress.hpp"
#include "cli/verbs.hpp"
#include "study/design.hpp"
#include "study/mpi_executor.hpp"
#include "study/plan_text.hpp"
#include "study/runner.hpp"
#include "study/throughput_cache.hpp"

namespace triaxcal::cli {
namespace {

struct RunArgs {
  std::string design;
  std::string db = "results.db";
  int jobs = 0;
  bool dry_run = false;
  bool retry_failed = false;
  bool measure_throughput = false;
};

std::string hostname() {
  char buf[256] = {};
  if (gethostname(buf, sizeof buf - 1) != 0) return "unknown";
  return buf;
}

// Under mpirun: rank 0 runs the study on the other ranks; workers serve.
void run_under_mpi(const RunArgs& a, const study::Design& design) {
  study::MpiSession mpi;
  if (mpi.rank() != 0) {
    install_interrupt_handler();
    study::run_mpi_worker(mpi);
    return;
  }
  auto db = results_db::ResultsDb::open(a.db);
  install_interrupt_handler();
  study::RunnerOptions options;
  options.retry_failed = a.retry_failed;
  options.host = hostname();
  options.cancelled = [] { return interrupted(); };
  ProgressLine bar;
  options.progress = [&](const study::RunnerProgress& p) {
    const int todo = p.total - p.stored;
    bar.update(design.name, todo > 0 ? static_cast<double>(p.done + p.failed) / todo : 1.0,
               fmt::format("{} done, {} failed, {} running on {} ranks", p.done + p.stored, p.failed, p.in_flight,
                           mpi.size() - 1));
  };
  study::RunnerReport r;
  {
    study::MpiExecutor executor(mpi);
    r = study::run_study(design, db, options, executor);
  }
  bar.finish();
  fmt::print("study {} on {} MPI workers: {} runs, {} were stored, {} done now, {} failed, {} interrupted\n",
             design.name, mpi.size() - 1, r.total, r.already_done, r.done, r.failed, r.interrupted);
}

void run(const RunArgs& a) {
  const study::Design design = study::read_design_file(a.design);
  if (!a.dry_run && study::launched_by_mpirun()) {
    run_under_mpi(a, design);
    return;
  }
  const int jobs = a.jobs > 0 ? a.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (a.dry_run) {
    // A plan needs no database: without one, nothing is stored yet.
    auto db = std::filesystem::exists(a.db) ? results_db::ResultsDb::open(a.db, true)
                                            : results_db::ResultsDb::open(":memory:");
    const auto plan = study::plan_study(design, db, a.retry_failed);
    const auto throughput =
        study::throughput_for_this_build(study::default_throughput_cache_file(), a.measure_throughput);
    fmt::print("{}", study::study_plan_text(design, plan, throughput, jobs));
    fmt::print(stderr, "{}", study::machine_load_note(jobs));
    return;
  }
  auto db = results_db::ResultsDb::open(a.db);
  install_interrupt_handler();
  ProgressLine bar;
  study::RunnerOptions options;
  options.jobs = jobs;
  options.retry_failed = a.retry_failed;
  options.host = hostname();
  options.cancelled = [] { return interrupted(); };
  options.progress = [&](const study::RunnerProgress& p) {
    const int todo = p.total - p.stored;
    const double fraction = todo > 0 ? static_cast<double>(p.done + p.failed) / todo : 1.0;
    bar.update(design.name, fraction,
               fmt::format("{} done, {} failed, {} running, {} to go, ETA {}", p.done + p.stored, p.failed,
                           p.in_flight, p.remaining, study::duration_text(p.eta_seconds)));
  };
  const study::RunnerReport r = study::run_study(design, db, options);
  bar.finish();
  fmt::print("study {}: {} runs, {} were stored, {} done now, {} failed, {} interrupted{} in {}\n", design.name,
             r.total, r.already_done, r.done, r.failed, r.interrupted,
             r.skipped_failed ? fmt::format(", {} stored failures skipped (--retry-failed)", r.skipped_failed) : "",
             study::duration_text(r.wall_seconds));
  fmt::print("database {}: {:.2f} % of the wall time in the database\n", a.db,
             r.wall_seconds > 0 ? 100.0 * r.database_seconds / r.wall_seconds : 0.0);
  stop_if_interrupted("interrupted: finished runs are stored; run the design again to complete it");
  if (r.failed > 0 || r.skipped_failed > 0)
    throw ExitWith(kExitRunFailed, fmt::format("{} runs failed: see `triaxcal query --runs {}`", r.failed + r.skipped_failed,
                                               design.name));
}

}  // namespace

void add_run_verb(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  auto* verb = app.add_subcommand("run", "run a study design, storing every run in the results database");
  verb->add_option("design", args->design, "design file (TOML)")->required()->check(CLI::ExistingFile);
  verb->add_option("--db", args->db, "results database (created when missing)");
  verb->add_option("--jobs", args->jobs, "parallel runs (default: all cores)")->check(CLI::Range(1, 4096));
  verb->add_flag("--dry-run", args->dry_run,
                 "print the plan and its cost, run nothing: particle-timesteps and wall time per run and in total,"
                 " from the protocol (time step, strain rate and final strain, growth and consolidation) and the"
                 " engine's throughput measured on this machine (once per build); at a fixed inertial number a"
                 " test's steps grow as sqrt(E / p)");
  verb->add_flag("--measure-throughput", args->measure_throughput,
                 "with --dry-run: measure the engine's throughput again rather than use the figure cached for this"
                 " build");
  verb->add_flag("--retry-failed", args->retry_failed, "run stored failures again");
  verb->callback([args] { run(*args); });
}

}  // namespace triaxcal::cli
