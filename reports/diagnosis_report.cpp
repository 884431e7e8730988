#include "reports/diagnosis_report.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fmt/core.h>
#include <stdexcept>

#include "reports/diagnosis_tables.hpp"
#include "reports/inline_markup.hpp"
#include "reports/mismatch_figure.hpp"
#include "reports/plotter.hpp"
#include "reports/render.hpp"
#include "study/calibration/calibration.hpp"
#include "study/diagnosis/catalog.hpp"
#include "study/diagnosis/diagnosis_artifact.hpp"

namespace triaxcal::reports {
namespace fs = std::filesystem;
using study::diagnosis::DiagnosisResult;

namespace {
std::string num(double v, const char* f = "{:.4f}") { return std::isfinite(v) ? fmt::format(fmt::runtime(f), v) : "-"; }

std::string joined(const std::vector<std::string>& items) {
  std::string s;
  for (const auto& c : items) s += (s.empty() ? "" : "; ") + c;
  return s;
}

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

  Document doc{"Diagnosis: what the calibrated model leaves out", {}};
  doc.body.paragraph("**" + plain_text(r.conclusion) + "**");
  doc.body.bullets(
      {"missing physics: `" + r.missing_physics + "`",
       fmt::format("misfit (mean over the {} replicate packings) before: {}, after: {}{}", r.replicate_seeds,
                   num(r.rmse_before), num(r.rmse_after),
                   r.rmse_before > 0 && study::diagnosis::find_candidate(r.missing_physics) != nullptr
                       ? fmt::format(" ({:.0f} % lower)", 100.0 * (1.0 - r.rmse_after / r.rmse_before))
                       : ""),
       "packing quantile (the misfit a model that lacks nothing may reach): " +
           (r.packing_quantile > 0 ? fmt::format("{} (scatter between two packings of the base answer {})",
                                                 num(r.packing_quantile), num(r.packing_scatter))
                                   : std::string("not measured")),
       "the base calibration's own replicate scatter: " +
           (r.replicate_scatter >= 0 ? num(r.replicate_scatter) : std::string("not measured")),
       fmt::format("DEM runs used: {}{}", r.runs_used,
                   r.budget_exhausted ? " (the budget ran out before every leading candidate was modelled)" : "")});

  const auto parameter_table = [](const std::string& id, const std::string& header,
                                  const study::calibration::CalibrationResult& c) {
    Table t{id, "", {"parameter", header}, {}, {false, true}};
    for (std::size_t i = 0; i < c.best.size(); ++i) t.rows.push_back({c.free[i].key, fmt::format("{:.5g}", c.best[i])});
    return t;
  };
  if (const auto* c = study::diagnosis::find_candidate(r.missing_physics)) {
    Section& s = doc.body.subsection("The chosen physics");
    s.paragraph(plain_text(c->meaning));
    s.paragraph("Predicted signature: " + plain_text(c->signature));
    if (r.chosen) s.table(parameter_table("diagnosis_chosen", "calibrated value", *r.chosen), false);
  }

  if (r.best_partial_calibration) {
    // An unexplained answer still says how far the best candidate got: its
    // fitted values here, its curves beside the base answer's below, and
    // the rules it failed and the cells its own map keeps significant
    // (r.remaining_mismatch falls back on the base's cells when it keeps
    // none, decision_rules.hpp).
    Section& s = doc.body.subsection("The best partial explanation (not named)");
    const auto it = std::find_if(r.ranking.begin(), r.ranking.end(),
                                 [&](const auto& c) { return c.name == r.best_partial; });
    const auto* rc = it == r.ranking.end() ? nullptr : &*it;
    s.paragraph(fmt::format("{}, modelled, lowers the misfit by {}{}, but is not named{}.", r.best_partial,
                            num(r.best_partial_gain),
                            rc && rc->misfit_after >= 0 ? " to " + num(rc->misfit_after) : std::string(),
                            rc && rc->verdict && !rc->verdict->failed.empty()
                                ? ": " + plain_text(joined(rc->verdict->failed))
                                : std::string()));
    if (rc && rc->measured) {
      auto cells = rc->measured->remaining_cells;
      cells.insert(cells.end(), rc->measured->new_cells.begin(), rc->measured->new_cells.end());
      s.paragraph("Cells significant with it modelled, where its signature is largest or new: " +
                  (cells.empty() ? std::string("none") : plain_text(joined(cells))) + ".");
    }
    s.table(parameter_table("diagnosis_best_partial", "calibrated value", *r.best_partial_calibration), false);
  }

  {
    Section& s = doc.body.subsection("Base calibration");
    s.table(parameter_table("diagnosis_base", "value", r.base), false);
    s.paragraph(fmt::format("Stopped: {}; {} runs.", plain_text(r.base.stop_reason), r.base.runs_used));
  }

  Plotter plotter(fs::path(out_dir) / "figures", options.gnuplot, options.png);
  std::string why;
  {
    Section& s = doc.body.subsection("Fit before and after, per test");
    const auto* partial = r.best_partial_calibration ? &*r.best_partial_calibration : nullptr;
    Table t{"diagnosis_fit", "", {"sigma3 (kPa)", "misfit before", "misfit after"}, {}, {true, true, true}};
    if (partial) {
      t.headers.push_back("misfit with " + r.best_partial + " (not named)");
      t.numeric.push_back(true);
    }
    for (const auto& tc : r.curves) {
      t.rows.push_back({fmt::format("{:g}", tc.confining_pressure_kPa), misfit_of(r.base, tc.confining_pressure_kPa),
                        r.chosen ? misfit_of(*r.chosen, tc.confining_pressure_kPa) : "-"});
      if (partial) t.rows.back().push_back(misfit_of(*partial, tc.confining_pressure_kPa));
    }
    s.table(t, false);
    if (options.figures) {
      std::vector<OverlayTest> tests;
      for (const auto& tc : r.curves) {
        OverlayTest o;
        o.confining_pressure_kPa = tc.confining_pressure_kPa;
        o.curves.push_back({"recorded", tc.recorded});
        o.curves.push_back({"before", tc.before});
        if (tc.has_after) o.curves.push_back({"after", tc.after});
        if (tc.has_partial) o.curves.push_back({"best partial: " + r.best_partial, tc.partial});
        tests.push_back(o);
      }
      const auto figs = draw_overlay_figure(plotter, tests, "diagnosis_fit", why);
      if (figs.empty()) out.notes.push_back("fit figures: " + why);
      for (const auto& f : figs) {
        s.figure(f);
        list_figure_files(f, out);
      }
    }
  }

  {
    Section& s = doc.body.subsection("Mismatch map of the base answer");
    s.paragraph("Where the calibrated base model and the recordings differ, by test, curve and strain range; a cell is "
                "significant when its bias or RMSE exceeds twice the combined replicate scatter and recording noise.");
    s.table(mismatch_cells_table(r.mismatch), false);
    s.table(mismatch_responses_table(r.mismatch), false);
    if (options.figures) {
      if (const auto f = draw_mismatch_figure(plotter, r.mismatch, "diagnosis_mismatch", why)) {
        s.figure(*f);
        list_figure_files(*f, out);
      } else {
        out.notes.push_back("mismatch figure: " + why);
      }
    }
  }

  {
    Section& s = doc.body.subsection("Ranking of the candidates");
    s.paragraph("score: the share of the mismatch the base parameters cannot absorb that the candidate's signature "
                "explains (probe runs at the base answer).");
    Table t{"diagnosis_ranking", "", {"candidate", "score", "re-calibrated misfit", "AIC change", "evidence"}, {},
            {false, true, true, true, false}};
    for (const auto& c : r.ranking)
      t.rows.push_back({c.name, fmt::format("{:.3f}", c.score), c.recalibrated ? num(c.misfit_after) : "-",
                        c.recalibrated ? num(c.aic_change, "{:+.1f}") : "-", c.evidence});
    s.table(t, false);
  }
  if (!r.notes.empty()) doc.body.subsection("Notes").bullets(plain_texts(r.notes));
  write_renderings(doc, out_dir, out);
  return out;
}

std::optional<Section> diagnosis_section(const results_db::ResultsDb& db, const std::string& study) {
  const auto text = db.find_artifact(study, "diagnosis", "result");
  if (!text) return std::nullopt;
  study::diagnosis::DiagnosisArtifact a;
  try {
    a = study::diagnosis::read_diagnosis_artifact(*text);
  } catch (const std::exception& e) {
    throw std::runtime_error(fmt::format("study '{}': {}", study, e.what()));
  }
  Section s{"Diagnosis", {}, {}};
  s.paragraph("**" + plain_text(a.conclusion) + "**");
  s.bullets({"missing physics: `" + a.missing_physics + "`",
             fmt::format("RMSE before {}, after {}; {} DEM runs", num(a.rmse_before), num(a.rmse_after), a.runs_used)});
  Table ranking{"diagnosis_ranking", "", {"candidate", "score", "evidence"}, {}, {false, true, false}};
  for (const auto& c : a.ranking) ranking.rows.push_back({c.name, num(c.score), c.evidence});
  s.table(ranking, false);
  s.paragraph("Significant mismatch cells of the base answer:");
  Table cells{"diagnosis_cells", "", {"sigma3 (kPa)", "curve", "range", "bias"}, {}, {true, false, false, true}};
  for (const auto& c : a.cells)
    if (c.significant)
      cells.rows.push_back({fmt::format("{:g}", c.confining_pressure_kPa), c.curve, c.range, num(c.bias)});
  s.table(cells, false);
  s.paragraph("(`triaxcal diagnose --out DIR` writes the full report with figures.)");
  return s;
}

}  // namespace triaxcal::reports
