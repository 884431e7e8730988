// The diagnosis report of an `unexplained` answer shows how far the best
// candidate got: its fitted values, its misfit per test and its curves
// beside the base answer's, labelled as not named; an answer with a name
// shows no such section.
#include "reports/diagnosis_report.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <unistd.h>

#include "study/diagnosis/diagnose.hpp"
#include "tests/support/files.hpp"

using namespace triaxcal;
namespace fs = std::filesystem;
using study::diagnosis::DiagnosisResult;

namespace {

engine::TestCurve straight_curve(double pressure_kPa, double slope) {
  engine::TestCurve c;
  c.confining_pressure_kPa = pressure_kPa;
  for (int i = 0; i <= 20; ++i) {
    const double e = 0.005 * i;
    c.axial_strain.push_back(e);
    c.deviator_stress_kPa.push_back(slope * pressure_kPa * e / (0.01 + e));
    c.volumetric_strain.push_back(0.002 - 0.05 * e);
  }
  return c;
}

// A calibration answer with one run per pressure, each with its misfit.
study::calibration::CalibrationResult answer(const std::vector<std::pair<std::string, double>>& values, double slope,
                                             double misfit) {
  study::calibration::CalibrationResult c;
  for (const auto& [key, v] : values) {
    c.free.push_back({key, 0.0, 10.0 * (v > 0 ? v : 1.0), false});
    c.best.push_back(v);
  }
  c.best_misfit = misfit;
  for (int t = 0; t < 2; ++t) {
    study::calibration::TestRun run;
    run.target = t;
    run.ok = true;
    run.curve = straight_curve(t == 0 ? 50.0 : 200.0, slope);
    run.misfit.total = misfit * (t == 0 ? 1.2 : 0.8);
    c.best_runs.push_back(run);
  }
  c.stop_reason = "test";
  return c;
}

DiagnosisResult unexplained_result() {
  DiagnosisResult r;
  r.missing_physics = "unexplained";
  r.conclusion = "unexplained: the best, cohesion, gains 0.0500 but stays above the packing quantile.";
  r.base = answer({{"material.sliding_friction", 0.9}}, 2.0, 0.25);
  r.best_partial = "cohesion";
  r.best_partial_gain = 0.05;
  r.best_partial_calibration = answer({{"material.sliding_friction", 0.61}, {"material.cohesion_kPa", 123.4}}, 2.5, 0.2);
  // The base's cell, which the report must not credit to the candidate.
  r.remaining_mismatch = {"eps_v small strain at 200 kPa"};
  study::diagnosis::RankedCandidate rc;
  rc.name = "cohesion";
  rc.recalibrated = true;
  rc.misfit_after = 0.2;
  rc.status = "ruled_out";
  study::diagnosis::CandidateMeasurements m;
  m.name = "cohesion";
  m.remaining_cells = {"q/sigma3 pre-peak at 50 kPa"};
  rc.measured = m;
  study::diagnosis::CandidateVerdict v;
  v.failed = {"misfit 0.2000 above the 95 % packing quantile 0.1000"};
  rc.verdict = v;
  r.ranking.push_back(rc);
  r.rmse_before = r.rmse_after = 0.25;
  for (double p : {50.0, 200.0}) {
    DiagnosisResult::TestCurves tc;
    tc.confining_pressure_kPa = p;
    tc.recorded = straight_curve(p, 3.0);
    tc.before = straight_curve(p, 2.0);
    tc.partial = straight_curve(p, 2.5);
    tc.has_partial = true;
    r.curves.push_back(tc);
  }
  return r;
}

fs::path out_dir(const std::string& name) { return test_support::fresh_temp_dir("triaxcal_diagnosis_report_" + name); }

}  // namespace

TEST_CASE("an unexplained diagnosis report shows the best partial candidate's values and curves", "[report]") {
  const fs::path dir = out_dir("partial");
  reports::ReportOptions options;
  options.png = false;
  const auto rep = reports::write_diagnosis_report(unexplained_result(), dir.string(), options);
  const std::string md = test_support::read_all(dir / "index.md");
  INFO(md);
  CHECK(md.find("The best partial explanation (not named)") != std::string::npos);
  CHECK(md.find("123.4") != std::string::npos);  // its fitted cohesion
  CHECK(md.find("misfit with cohesion (not named)") != std::string::npos);
  CHECK(md.find("0.1600") != std::string::npos);  // its misfit at 200 kPa: 0.2 x 0.8
  CHECK(md.find("lowers the misfit by 0.0500 to 0.2000, but is not named: misfit 0.2000 above the 95 % packing "
                "quantile 0.1000") != std::string::npos);
  CHECK(md.find("where its signature is largest or new: q/sigma3 pre-peak at 50 kPa.") != std::string::npos);
  CHECK(md.find("eps_v small strain at 200 kPa") == std::string::npos);
  const bool fit_figures_drawn = std::none_of(rep.notes.begin(), rep.notes.end(), [](const std::string& n) {
    return n.rfind("fit figures:", 0) == 0;
  });
  if (fit_figures_drawn) {  // gnuplot is there
    const std::string svg = test_support::read_all(dir / "figures" / "diagnosis_fit_q.svg");
    CHECK(svg.find("best partial: cohesion") != std::string::npos);
  }
  fs::remove_all(dir);
}

TEST_CASE("a named diagnosis report has no best partial section", "[report]") {
  const fs::path dir = out_dir("named");
  DiagnosisResult r = unexplained_result();
  r.missing_physics = "cohesion";
  r.best_partial.clear();
  r.best_partial_calibration.reset();
  for (auto& tc : r.curves) tc.has_partial = false;
  reports::ReportOptions options;
  options.figures = false;
  reports::write_diagnosis_report(r, dir.string(), options);
  const std::string md = test_support::read_all(dir / "index.md");
  CHECK(md.find("best partial") == std::string::npos);
  CHECK(md.find("not named") == std::string::npos);
  fs::remove_all(dir);
}
