#include "reports/diagnosis_report.hpp"

#include <cmath>
#include <filesystem>
#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "reports/mismatch_figure.hpp"
#include "reports/plotter.hpp"
#include "study/calibration/calibration.hpp"
#include "study/diagnosis/catalog.hpp"

namespace triaxcal::reports {
namespace fs = std::filesystem;
using study::diagnosis::DiagnosisResult;

namespace {
std::string num(double v, const char* f = "{:.4f}") { return std::isfinite(v) ? fmt::format(fmt::runtime(f), v) : "-"; }

// Per-test misfit of a calibration's answer (fitted and held-out tests).
std::string misfit_of(const study::calibration::CalibrationResult& r, double p) {
  for (const auto& run : r.best_runs)
    if (run.ok && std::abs(run.curve.confining_pressure_kPa - p) < 1e-9 * p) return num(run.misfit.total);
  return "-";
}
}  // namespace

ReportResult write_diagnosis_report(const DiagnosisResult& r, const std::string& out_dir, const ReportOptions& options) {
  ReportResult out;
  fs::create_directories(fs::path(out_dir) / "tables");
  write_file_atomic((fs::path(out_dir) / "diagnosis.json").string(), study::diagnosis::diagnosis_json(r));
  write_file_atomic((fs::path(out_dir) / "tables" / "diagnosis_mismatch.csv").string(),
                    study::diagnosis::mismatch_table_csv(r.mismatch));
  write_file_atomic((fs::path(out_dir) / "tables" / "diagnosis_responses.csv").string(),
                    study::diagnosis::response_mismatch_csv(r.mismatch));
  out.tables = {"tables/diagnosis_mismatch.csv", "tables/diagnosis_responses.csv"};

  std::string md = "# Diagnosis: what the calibrated model leaves out\n\n";
  md += "**" + r.conclusion + "**\n\n";
  md += fmt::format("- missing physics: `{}`\n- RMSE (verified overall misfit) before: {}, after: {}{}\n"
                    "- replicate scatter (misfit between two packings of the base answer): {}\n- DEM runs used: {}{}\n\n",
                    r.missing_physics, num(r.rmse_before), num(r.rmse_after),
                    r.rmse_before > 0 && study::diagnosis::find_candidate(r.missing_physics) != nullptr
                        ? fmt::format(" ({:.0f} % lower)", 100.0 * (1.0 - r.rmse_after / r.rmse_before))
                        : "",
                    r.replicate_scatter >= 0 ? num(r.replicate_scatter) : "not measured", r.runs_used,
                    r.budget_exhausted ? " (the budget ran out before every leading candidate was modelled)" : "");

  if (const auto* c = study::diagnosis::find_candidate(r.missing_physics)) {
    md += "## The chosen physics\n\n" + c->meaning + "\n\nPredicted signature: " + c->signature + "\n\n";
    if (r.chosen) {
      md += "| parameter | calibrated value |\n|---|---|\n";
      for (std::size_t i = 0; i < r.chosen->best.size(); ++i)
        md += fmt::format("| `{}` | {:.5g} |\n", r.chosen->free[i].key, r.chosen->best[i]);
      md += "\n";
    }
  }

  md += "## Base calibration\n\n| parameter | value |\n|---|---|\n";
  for (std::size_t i = 0; i < r.base.best.size(); ++i)
    md += fmt::format("| `{}` | {:.5g} |\n", r.base.free[i].key, r.base.best[i]);
  md += fmt::format("\nStopped: {}; {} runs.\n\n", r.base.stop_reason, r.base.runs_used);

  md += "## Fit before and after, per test\n\n| sigma3 (kPa) | misfit before | misfit after |\n|---|---|---|\n";
  for (const auto& tc : r.curves)
    md += fmt::format("| {:g} | {} | {} |\n", tc.confining_pressure_kPa, misfit_of(r.base, tc.confining_pressure_kPa),
                      r.chosen ? misfit_of(*r.chosen, tc.confining_pressure_kPa) : "-");
  md += "\n";

  Plotter plotter(fs::path(out_dir) / "figures", options.gnuplot);
  std::string why;
  if (options.figures) {
    std::vector<OverlayTest> tests;
    for (const auto& tc : r.curves) {
      OverlayTest t;
      t.confining_pressure_kPa = tc.confining_pressure_kPa;
      t.curves.push_back({"recorded", tc.recorded});
      t.curves.push_back({"before", tc.before});
      if (tc.has_after) t.curves.push_back({"after", tc.after});
      tests.push_back(t);
    }
    const auto figs = draw_overlay_figure(plotter, tests, "diagnosis_fit", why);
    if (figs.empty()) out.notes.push_back("fit figures: " + why);
    for (const auto& f : figs) {
      md += md_figure(f);
      out.figures.push_back("figures/" + f.stem + ".svg");
    }
  }

  md += "## Mismatch map of the base answer\n\nWhere the calibrated base model and the recordings differ, by test, "
        "curve and strain range; a cell is significant when its bias or RMSE exceeds twice the combined replicate "
        "scatter and recording noise.\n\n";
  md += study::diagnosis::mismatch_table_markdown(r.mismatch) + "\n";
  if (options.figures) {
    if (const auto f = draw_mismatch_figure(plotter, r.mismatch, "diagnosis_mismatch", why)) {
      md += md_figure(*f);
      out.figures.push_back("figures/" + f->stem + ".svg");
    } else {
      out.notes.push_back("mismatch figure: " + why);
    }
  }

  md += "## Ranking of the candidates\n\nscore: the share of the mismatch the base parameters cannot absorb that the "
        "candidate's signature explains (probe runs at the base answer).\n\n"
        "| candidate | score | re-calibrated misfit | AIC change | evidence |\n|---|---|---|---|---|\n";
  for (const auto& c : r.ranking)
    md += fmt::format("| `{}` | {:.3f} | {} | {} | {} |\n", c.name, c.score, c.recalibrated ? num(c.misfit_after) : "-",
                      c.recalibrated ? num(c.aic_change, "{:+.1f}") : "-", c.evidence);
  md += "\n";
  if (!r.notes.empty()) {
    md += "## Notes\n\n";
    for (const auto& n : r.notes) md += "- " + n + "\n";
    md += "\n";
  }
  out.index_path = (fs::path(out_dir) / "index.md").string();
  write_file_atomic(out.index_path, md);
  return out;
}

std::string diagnosis_section(const results_db::ResultsDb& db, const std::string& study) {
  const auto text = db.find_artifact(study, "diagnosis", "result");
  if (!text) return {};
  const auto j = nlohmann::json::parse(*text);
  const auto d = [](const nlohmann::json& v) { return v.is_number() ? fmt::format("{:.4f}", v.get<double>()) : std::string("-"); };
  std::string md = "**" + j.value("conclusion", std::string()) + "**\n\n";
  md += fmt::format("- missing physics: `{}`\n- RMSE before {}, after {}; {} DEM runs\n\n",
                    j.value("missing_physics", std::string("none")), d(j["rmse_before"]), d(j["rmse_after"]),
                    j.value("runs_used", 0));
  md += "| candidate | score | evidence |\n|---|---|---|\n";
  for (const auto& c : j["ranking"])
    md += fmt::format("| `{}` | {} | {} |\n", c.value("name", std::string()), d(c["score"]), c.value("evidence", std::string()));
  md += "\nSignificant mismatch cells of the base answer:\n\n| sigma3 (kPa) | curve | range | bias |\n|---|---|---|---|\n";
  for (const auto& c : j["mismatch"]["cells"])
    if (c.value("significant", false))
      md += fmt::format("| {:g} | {} | {} | {} |\n", c.value("confining_pressure_kPa", 0.0), c.value("curve", std::string()),
                        c.value("range", std::string()), d(c["bias"]));
  return md + "\n(`triaxcal diagnose --out DIR` writes the full report with figures.)\n\n";
}

}  // namespace triaxcal::reports
