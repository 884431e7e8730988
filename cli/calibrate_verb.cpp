// `triaxcal calibrate DESIGN.toml [--db FILE] [--out DIR] [--jobs N] [--mode surrogate|direct] [--dry-run]`:
// calibrate the free parameters of a design's [calibration] section against
// its recordings, verifying with DEM runs stored in the results database.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <fmt/core.h>
#include <thread>
#include <unistd.h>

#include "cli/exit_status.hpp"
#include "cli/interrupt.hpp"
#include "cli/porosity_limits.hpp"
#include "cli/verbs.hpp"
#include "engine/core/errors.hpp"
#include "engine/protocol/triaxial_test.hpp"
#include "reports/calibration_report.hpp"
#include "reports/report.hpp"
#include "study/calibration/calibration.hpp"
#include "study/calibration/calibration_plan.hpp"
#include "study/calibration/db_evaluator.hpp"
#include "study/calibration/run_cost.hpp"
#include "study/design.hpp"
#include "study/plan_text.hpp"
#include "study/throughput_cache.hpp"

namespace triaxcal::cli {
namespace {

constexpr const char* kInterruptedMessage =
    "interrupted: the runs finished so far are stored, no calibration written; run again to go on from them";

struct CalibrateArgs {
  std::string design;
  std::string db = "results.db";
  std::string out;
  std::string mode;
  int jobs = 0;
  int budget = 0;
  std::vector<double> holdout_kPa;  // replaces calibration.holdout_kPa when given
  bool dry_run = false;
  bool measure_throughput = false;
  std::vector<std::string> evaluate;  // key=value of every free parameter: misfit of that point only
};

// --evaluate: the verified misfit of one given point, per test, as JSON.
void evaluate_point(const CalibrateArgs& a, const study::Design& design, const study::calibration::CalibrationSpec& spec,
                    study::calibration::DbEvaluator& evaluator) {
  std::vector<double> values(spec.free.size(), std::numeric_limits<double>::quiet_NaN());
  for (const auto& kv : a.evaluate) {
    const auto eq = kv.find('=');
    const std::string key = kv.substr(0, eq);
    const auto it = std::find_if(spec.free.begin(), spec.free.end(), [&](const auto& f) { return f.key == key; });
    if (eq == std::string::npos || it == spec.free.end())
      throw engine::InputError("--evaluate " + kv + ": give KEY=VALUE for a free parameter of the design");
    values[static_cast<std::size_t>(it - spec.free.begin())] = std::stod(kv.substr(eq + 1));
  }
  for (std::size_t i = 0; i < values.size(); ++i)
    if (!std::isfinite(values[i])) throw engine::InputError("--evaluate: no value for " + spec.free[i].key);
  std::vector<int> targets;
  for (std::size_t t = 0; t < spec.targets.size(); ++t) targets.push_back(static_cast<int>(t));
  const auto e = evaluator.evaluate({values}, targets, design.seeds, "evaluate", study::calibration::Fidelity::high).front();
  std::vector<study::calibration::TestMisfit> fitted;
  nlohmann::json j;
  j["parameters"] = nlohmann::json::object();
  for (std::size_t i = 0; i < values.size(); ++i) j["parameters"][spec.free[i].key] = values[i];
  j["per_test"] = nlohmann::json::array();
  for (const auto& r : e.runs) {
    const auto& t = spec.targets[static_cast<std::size_t>(r.target)];
    if (r.ok && !t.held_out) fitted.push_back(r.misfit);
    j["per_test"].push_back({{"confining_pressure_kPa", t.confining_pressure_kPa}, {"seed", r.seed}, {"ok", r.ok},
                             {"error", r.error}, {"total", r.ok ? nlohmann::json(r.misfit.total) : nlohmann::json()},
                             {"q", r.ok ? nlohmann::json(r.misfit.q) : nlohmann::json()},
                             {"volumetric", r.ok ? nlohmann::json(r.misfit.volumetric) : nlohmann::json()}});
  }
  j["misfit"] = fitted.empty() ? nlohmann::json() : nlohmann::json(study::calibration::overall_misfit(fitted));
  j["runs_used"] = e.new_runs;
  stop_if_interrupted(kInterruptedMessage);
  fmt::print("{}\n", j.dump(2));
}

// The calibration's cost before it starts: its budget of runs at the
// engine throughput measured on this machine (study/calibration/calibration_plan.hpp).
// A signal during the throughput's first measurement stops the verb like
// one during its runs (nothing has run yet).
std::string plan_text(const CalibrateArgs& a, const study::Design& design,
                      const study::calibration::CalibrationSpec& spec, const results_db::ResultsDb& db, int jobs) {
  const auto plan = study::calibration::plan_calibration(design, spec, db);
  try {
    const auto throughput = study::throughput_for_this_build(study::default_throughput_cache_file(),
                                                             a.measure_throughput, [] { return interrupted(); });
    return study::calibration::calibration_plan_text(design, spec, plan, throughput, jobs);
  } catch (const engine::RunCancelled&) {
    stop_if_interrupted(kInterruptedMessage);
    throw;
  }
}

void run(const CalibrateArgs& a) {
  const study::Design design = study::read_design_file(a.design);
  if (design.kind != study::DesignKind::calibrate && design.kind != study::DesignKind::diagnose)
    throw engine::InputError(a.design + ": study.kind is \"" + study::to_string(design.kind) +
                             "\"; `triaxcal calibrate` needs kind = \"calibrate\" (use `triaxcal run` for studies)");
  auto spec = study::calibration::read_calibration_spec(design);
  if (a.mode == "direct") spec.mode = study::calibration::Mode::direct;
  if (a.mode == "surrogate") spec.mode = study::calibration::Mode::surrogate;
  if (a.budget > 0) spec.budget_runs = a.budget;
  if (!a.holdout_kPa.empty()) study::calibration::hold_out_pressures(spec, a.holdout_kPa);
  // The command line's overrides are checked as the design's keys are.
  if (spec.mode == study::calibration::Mode::direct && spec.low_fidelity_particles > 0)
    throw engine::InputError("--mode direct: the design's calibration.low_fidelity_particles needs the surrogate mode");
  {
    int fitted = 0;
    for (const auto& t : spec.targets) fitted += t.held_out ? 0 : 1;
    const int per_point = fitted * static_cast<int>(design.seeds.size());
    if (spec.budget_runs < per_point)
      throw engine::InputError(fmt::format("a budget of {} runs is less than one point's {} runs ({} fitted tests x {} "
                                           "seeds)",
                                           spec.budget_runs, per_point, fitted, design.seeds.size()));
  }
  // A held-out calibration is stored as its own study, so that it never
  // replaces the design's own calibration (what `triaxcal report` and the
  // diagnosis read).
  std::string study_name = design.name;
  if (!a.holdout_kPa.empty()) {
    study_name += "-holdout";
    for (double p : a.holdout_kPa) study_name += fmt::format("-{:g}kPa", p);
  }
  const int jobs = a.jobs > 0 ? a.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));

  if (a.dry_run) {
    // A plan needs no database: without one, nothing is stored yet. It
    // simulates nothing: porosity limits not cached stay assumed, and the
    // plan counts what measuring them costs.
    auto db = std::filesystem::exists(a.db) ? results_db::ResultsDb::open(a.db, true)
                                            : results_db::ResultsDb::open(":memory:");
    study::calibration::PorosityLimitsOptions cached_only;
    cached_only.simulate = false;
    study::calibration::measure_porosity_limits(design, spec, db, cached_only);
    for (const auto& w : spec.warnings) fmt::print(stderr, "triaxcal: warning: {}\n", w);
    fmt::print("{}", plan_text(a, design, spec, db, jobs));
    fmt::print(stderr, "{}", study::machine_load_note(jobs));
    return;
  }
  auto db = results_db::ResultsDb::open(a.db);
  install_interrupt_handler();
  measure_porosity_limits(design, spec, db, jobs, kInterruptedMessage);
  for (const auto& w : spec.warnings) fmt::print(stderr, "triaxcal: warning: {}\n", w);
  study::RunnerOptions options;
  options.cancelled = [] { return interrupted(); };
  char host[256] = {};
  if (gethostname(host, sizeof host - 1) == 0) options.host = host;
  study::ThreadExecutor executor(jobs);
  study::calibration::DbEvaluator evaluator(design, spec, db, executor, options, study_name);

  if (!a.evaluate.empty()) {
    evaluate_point(a, design, spec, evaluator);
    return;
  }
  fmt::print(stderr, "{}{}", plan_text(a, design, spec, db, jobs), study::machine_load_note(jobs));
  for (const auto& t : spec.targets)
    fmt::print(stderr, "test {:g} kPa{}: {} ({})\n", t.confining_pressure_kPa, t.held_out ? " (held out)" : "",
               t.source, t.porosity_note);
  study::calibration::CalibrateOptions copts;
  copts.cancelled = [] { return interrupted(); };
  copts.log = [](const std::string& line) { fmt::print(stderr, "{}\n", line); };
  copts.final_axial_strain = design.base.final_axial_strain;
  copts.run_particle_steps = study::calibration::run_particle_steps_model(design, spec);
  const auto result = study::calibration::calibrate(spec, design.seeds, evaluator, copts);
  // An interrupted calibration has no answer: nothing is stored or written
  // but the runs themselves, so running again goes on from them.
  stop_if_interrupted(kInterruptedMessage);
  const std::string json = study::calibration::result_json(spec, result);
  db.store_artifact(study_name, "calibration", "result", json);

  fmt::print("calibration {} ({} mode): {}\n", study_name, study::calibration::to_string(spec.mode),
             result.stop_reason);
  for (std::size_t i = 0; i < result.best.size(); ++i)
    fmt::print("  {} = {:.5g}\n", result.free[i].key, result.best[i]);
  fmt::print("  verified misfit {:.4f}; {} DEM runs used ({} reused), budget {}{}\n", result.best_misfit,
             result.runs_used, result.runs_reused, spec.budget_runs,
             result.budget_exhausted ? " (exhausted)" : "");
  fmt::print("  particle-timesteps used (estimated) {:.4g}{}\n", result.particle_steps_used,
             spec.budget_particle_steps ? fmt::format(" of a budget of {:.4g}", *spec.budget_particle_steps) : "");
  for (const auto& x : result.bound_extensions)
    fmt::print("  bound widened: {} {} {:.5g} -> {:.5g}{}\n", x.key, x.side, x.old_bound, x.new_bound,
               x.at_limit ? " (at its limit)" : "");
  if (!result.on_bound.empty()) {
    std::string keys;
    for (const auto& k : result.on_bound) keys += (keys.empty() ? "" : ", ") + k;
    fmt::print("  on a bound: {}\n", keys);
  }
  if (result.replicate_scatter >= 0.0)
    fmt::print("  replicate scatter (misfit between seeds at the answer) {:.4f}\n", result.replicate_scatter);
  if (result.holdout_misfit) fmt::print("  held-out misfit {:.4f}\n", *result.holdout_misfit);
  for (std::size_t i = 0; i < result.valley.lower.size(); ++i)
    fmt::print("  valley {}: [{:.4g}, {:.4g}]{}\n", result.free[i].key, result.valley.lower[i], result.valley.upper[i],
               result.valley.identified[i] ? "" : " (not identified)");
  for (const auto& c : result.valley.combinations) fmt::print("  valley: {}\n", c);
  for (const auto& n : result.notes) fmt::print("  note: {}\n", n);
  if (!a.out.empty()) {
    std::filesystem::create_directories(a.out);
    reports::write_file_atomic((std::filesystem::path(a.out) / "calibration.json").string(), json);
    const auto rep = reports::write_calibration_report(db, study_name, a.out);
    fmt::print("report: {}\n", rep.index_path);
    for (const auto& n : rep.notes) fmt::print("  note: {}\n", n);
  }
  stop_if_interrupted(kInterruptedMessage);
  if (result.best.empty())
    throw ExitWith(kExitRunFailed, result.low_fidelity_runs > 0
                                       ? "no DEM run on the design's specimens succeeded: no calibration"
                                       : "no DEM run succeeded: no calibration");
}

}  // namespace

void add_calibrate_verb(CLI::App& app) {
  auto args = std::make_shared<CalibrateArgs>();
  auto* verb = app.add_subcommand("calibrate", "calibrate a design's free parameters against its recordings");
  verb->add_option("design", args->design, "calibration design file (TOML, kind = \"calibrate\")")
      ->required()
      ->check(CLI::ExistingFile);
  verb->add_option("--db", args->db, "results database (created when missing)");
  verb->add_option("--out", args->out, "folder for calibration.json and the report");
  verb->add_option("--jobs", args->jobs, "parallel runs (default: all cores)")->check(CLI::Range(1, 4096));
  verb->add_option("--mode", args->mode, "surrogate (default) or direct (NLopt drives DEM runs)")
      ->check(CLI::IsMember({"surrogate", "direct"}));
  verb->add_option("--budget", args->budget, "override calibration.budget_runs")->check(CLI::Range(1, 1000000));
  verb->add_option("--holdout", args->holdout_kPa,
                   "override calibration.holdout_kPa: fit the other tests and predict these (kPa, comma-separated)")
      ->delimiter(',');
  verb->add_flag("--dry-run", args->dry_run,
                 "print the plan and its cost, run nothing: at most budget_runs x the cost of a run, in"
                 " particle-timesteps and wall time, from the protocol and the engine's throughput measured on this"
                 " machine (once per build)");
  verb->add_flag("--measure-throughput", args->measure_throughput,
                 "measure the engine's throughput again rather than use the figure cached for this build");
  verb->add_option("--evaluate", args->evaluate,
                   "only evaluate this point (KEY=VALUE for each free parameter): its misfit per test, as JSON")
      ->delimiter(',');
  verb->callback([args] { run(*args); });
}

}  // namespace triaxcal::cli
