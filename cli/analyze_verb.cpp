// `triaxcal analyze STUDY [--db FILE]` (issue 5): response surfaces, coupled
// effects, one-at-a-time sensitivities and Sobol indices of a stored study,
// stored in the database as artifacts (kind "surface") and printed per
// confining pressure. The analysis lives in study/analyze.cpp; this file
// only formats.
#include <filesystem>
#include <fmt/core.h>
#include <memory>
#include <string>

#include "cli/exit_status.hpp"
#include "cli/interrupt.hpp"
#include "cli/verbs.hpp"
#include "reports/tables.hpp"
#include "results_db/results_db.hpp"
#include "study/analyze.hpp"

namespace triaxcal::cli {
namespace {

struct AnalyzeOptions {
  std::string study;
  std::string db = "results.db";
};

void run_analyze(const AnalyzeOptions& o) {
  if (!std::filesystem::exists(o.db)) throw std::runtime_error(o.db + ": no such database");
  auto db = results_db::ResultsDb::open(o.db);
  const auto a = study::analyze_study(db, o.study);
  stop_if_interrupted("interrupted: no analysis stored");
  const int stored = study::store_analysis(db, a);
  fmt::print("study {} ({}): {} runs, {} done, {} failed, {} other\n", a.study, study::to_string(a.design.kind),
             a.runs_total, a.runs_done, a.runs_failed, a.runs_other);
  for (const auto& u : a.unfinished)
    if (u.status == results_db::RunStatus::failed)
      fmt::print("  failed {} (seed {}, {:g} kPa): {}\n", u.key.substr(0, 12), u.seed, u.pressure_kPa, u.error);
  for (const double p : a.design.confining_pressures_kPa) {
    fmt::print("\n== confining pressure {:g} kPa ==\n\nSurface quality\n{}", p, reports::to_text(reports::quality_table(a, p)));
    const auto coupling = reports::coupling_table(a, p);
    if (!coupling.rows.empty()) fmt::print("\nCoupled effects (coded units, 95 % CI)\n{}", reports::to_text(coupling));
    if (a.design.kind == study::DesignKind::oat)
      fmt::print("\nOne-at-a-time sensitivity ranking (S = d ln y / d ln x)\n{}",
                 reports::to_text(reports::sensitivity_table(a, p)));
  }
  fmt::print("\n{} surfaces stored in {} (artifacts of kind 'surface')\n", stored, o.db);
}

}  // namespace

void add_analyze_verb(CLI::App& app) {
  auto o = std::make_shared<AnalyzeOptions>();
  auto* cmd = app.add_subcommand("analyze", "Fit response surfaces, coupled effects and sensitivities of a stored study");
  cmd->add_option("study", o->study, "Study name (as stored by `triaxcal run`)")->required();
  cmd->add_option("--db", o->db, "Results database")->capture_default_str();
  cmd->callback([o] { run_analyze(*o); });
}

}  // namespace triaxcal::cli
