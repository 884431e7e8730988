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
#include "study/runner.hpp"

namespace triaxcal::cli {
namespace {

struct RunArgs {
  std::string design;
  std::string db = "results.db";
  int jobs = 0;
  bool dry_run = false;
  bool retry_failed = false;
};

std::string hostname() {
  char buf[256] = {};
  if (gethostname(buf, sizeof buf - 1) != 0) return "unknown";
  return buf;
}

std::string duration_text(double s) {
  if (s < 0) return "unknown";
  if (s < 90) return fmt::format("{:.0f} s", s);
  if (s < 5400) return fmt::format("{:.1f} min", s / 60);
  return fmt::format("{:.1f} h", s / 3600);
}

void print_plan(const study::Design& d, const study::StudyPlan& p, int jobs) {
  fmt::print("study {} ({}): {} runs = {} points x {} pressures x {} seeds\n", d.name, study::to_string(d.kind),
             p.total, p.total / std::max<std::size_t>(1, d.confining_pressures_kPa.size() * d.seeds.size()),
             d.confining_pressures_kPa.size(), d.seeds.size());
  fmt::print("  stored: {} done, {} failed; to run: {}\n", p.stored_done, p.stored_failed, p.to_run);
  fmt::print("  packing cache: {} runs reuse a stored specimen, {} share one prepared in this plan\n",
             p.packings_cached, p.packings_shared);
  fmt::print("  estimated cost: {:.3g} particle-timesteps (the cache saves {:.3g})\n", p.particle_steps,
             p.particle_steps_saved);
  if (p.measured_throughput)
    fmt::print("  estimated wall time: {} on {} workers (measured {:.3g} particle-timesteps/s per run)\n",
               duration_text(p.particle_steps / *p.measured_throughput / jobs), jobs, *p.measured_throughput);
  else
    fmt::print("  estimated wall time: unknown until runs are stored (no measured throughput yet)\n");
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
    print_plan(design, study::plan_study(design, db, a.retry_failed), jobs);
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
                           p.in_flight, p.remaining, duration_text(p.eta_seconds)));
  };
  const study::RunnerReport r = study::run_study(design, db, options);
  bar.finish();
  fmt::print("study {}: {} runs, {} were stored, {} done now, {} failed, {} interrupted{} in {}\n", design.name,
             r.total, r.already_done, r.done, r.failed, r.interrupted,
             r.skipped_failed ? fmt::format(", {} stored failures skipped (--retry-failed)", r.skipped_failed) : "",
             duration_text(r.wall_seconds));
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
  verb->add_flag("--dry-run", args->dry_run, "print the plan and its cost; run nothing");
  verb->add_flag("--retry-failed", args->retry_failed, "run stored failures again");
  verb->callback([args] { run(*args); });
}

}  // namespace triaxcal::cli
