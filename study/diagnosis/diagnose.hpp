#pragma once
// `triaxcal diagnose` (issues 7 and 15): after the best calibration of the
// base model, what is left between simulation and recording says what
// physics the model leaves out, or that the catalog cannot say.
//
//  1. Calibrate the base model ([calibration], bounds widened as the
//     calibration widens them); its answer, replicate runs and the
//     recordings give the mismatch map (mismatch_map.hpp).
//  2. Bounds first: a base parameter on a bound that could still be widened
//     toward its physical range (the budget ended first) is widened and the
//     base re-calibrated from the diagnosis budget before any candidate;
//     when the budget cannot pay for it, the answer is "unexplained".
//  3. The base misfit m0 is judged at the replicate packings ([diagnosis]
//     replicate_seeds, seeds the search never saw) against the 95 %
//     quantile of the misfit between two packings of the same model
//     (decision_rules.hpp): within it, nothing is missing ("none").
//  4. Signatures: at the base answer, one DEM run per test with each
//     applicable candidate switched on at its probe value, and one with each
//     base free parameter moved (the directions the base parameters can
//     absorb). On normalised curves, the residual r = recorded - base and
//     each signature are projected onto what the base parameters cannot
//     absorb; a candidate's score is the share of the projected residual its
//     projected signature explains with a positive amplitude:
//     score = max(0, <Ps, Pr>)^2 / (|Ps|^2 |Pr|^2).
//  5. Model: the leading candidates (score at least min_score, at most
//     `leading`) are re-calibrated with their parameters free beside the
//     base ones, judged at the same replicate packings, mapped again, and
//     (when they pass the rest) tested for plausibility at low pressure
//     (material_class.hpp). decision_rules.hpp names one, "none" or
//     "unexplained".
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "results_db/results_db.hpp"
#include "study/calibration/calibration.hpp"
#include "study/design.hpp"
#include "study/diagnosis/decision_rules.hpp"
#include "study/diagnosis/diagnosis_spec.hpp"
#include "study/diagnosis/mismatch_map.hpp"
#include "study/executor.hpp"
#include "study/runner.hpp"

namespace triaxcal::study::diagnosis {

struct RankedCandidate {
  std::string name;
  double score = 0.0;          // share of the unabsorbed residual explained (0..1)
  std::string evidence;        // in words, with the numbers
  std::string not_applicable;  // why it was not considered (score 0)
  bool recalibrated = false;
  double misfit_after = -1.0;  // m1: mean over the replicate packings with it modelled (best verified where none
                               // is complete; < 0: not re-calibrated)
  double aic_change = 0.0;     // AIC(candidate) - AIC(base)
  std::vector<std::pair<std::string, double>> parameters;  // its calibrated values (base + own), when re-calibrated
  std::vector<std::string> on_bound;  // of those, the keys on a bound (calibration::keys_on_bound)
  std::string stop_reason;
  // The joint fit of the linearised model at the base answer (key units,
  // base parameters then its own; linearised_start.hpp), where its
  // re-calibration also starts; empty when its signature points against the
  // residual.
  std::vector<double> linearised_start;
  // "named", "equivalent" (qualifies too, not named), "ruled_out", "implausible", "untested", "not_modelled" (not
  // among the leading), "not_applicable", "not_examined" (the base fits).
  std::string status = "not_modelled";
  std::string untested;                  // why it could not be tested (status untested)
  std::vector<CurvePiece> signature_where;  // where its signature is largest (decision_rules.hpp)
  std::vector<std::pair<CurvePiece, double>> signature_energy;  // its projected energy per curve and pressure
  std::optional<CandidateMeasurements> measured;  // when modelled and judged
  std::optional<CandidateVerdict> verdict;
};

struct DiagnosisResult {
  std::string missing_physics = kAnswerUnexplained;  // a catalog name, "none" or "unexplained"
  std::string conclusion;                // plain words
  MaterialClass material_class = MaterialClass::unknown;
  std::string material_class_source;     // "design", "recordings" or "not declared"
  DecisionRules rules;                   // the thresholds it was judged by
  std::vector<double> packing_misfits;   // between each pair of packings of the base answer
  double packing_scatter = -1.0;         // their RMS, s (< 0: not measured)
  double packing_quantile = -1.0;        // the packing misfit quantile Q (NaN or < 0: not measured)
  int independent_cells = 0;             // nu of the quantile
  int replicate_seeds = 0;
  std::vector<double> base_judged;       // the base misfit at each replicate packing
  std::vector<std::string> remaining_mismatch;  // cells that remain when unexplained
  // When more than one candidate qualifies: all of them, the named one
  // first, and the test that would tell the first two apart.
  std::vector<std::string> equivalent_explanations;
  std::string telling_apart;
  std::string best_partial;              // the best candidate's name when unexplained (empty: none modelled)
  double best_partial_gain = 0.0;
  // Its calibration, so that the report can show how far it got (issue 15:
  // "with the best candidate's partial gain and the cells that remain").
  std::optional<calibration::CalibrationResult> best_partial_calibration;
  std::vector<calibration::BoundExtension> base_bound_extensions;  // by the diagnosis, before any candidate
  calibration::CalibrationResult base;   // the base calibration
  std::vector<std::string> base_on_bound;  // keys of the final base answer on a bound (calibration::keys_on_bound)
  // Values of the base answer and of the chosen candidate's answer that no
  // material of the parameter table's kind has (its physical range): said
  // in the conclusion, whatever the answer; where the class's grains are
  // the table's and the whole valley lies beyond the range, they decide it
  // (docs/diagnosis.md, "Values no grain of the class has").
  std::vector<calibration::BeyondPhysicalRange> base_beyond_physical_range;
  std::vector<calibration::BeyondPhysicalRange> chosen_beyond_physical_range;
  std::optional<calibration::CalibrationResult> chosen;  // the chosen candidate's calibration
  std::vector<RankedCandidate> ranking;  // by score, highest first
  MismatchMap mismatch;                  // of the base answer
  double rmse_before = 0.0;              // base misfit, mean over the replicate packings (m0)
  double rmse_after = 0.0;               // chosen model's (= before when none or unexplained)
  double replicate_scatter = -1.0;
  int runs_used = 0;
  bool budget_exhausted = false;
  std::vector<std::string> notes;
  // Curves for the report, per fitted test: recorded, base answer, chosen
  // answer, and when unexplained the best partial candidate's answer.
  struct TestCurves {
    double confining_pressure_kPa = 0.0;
    engine::TestCurve recorded, before, after, partial;
    bool has_after = false, has_partial = false;
  };
  std::vector<TestCurves> curves;
};

struct DiagnoseOptions {
  std::function<bool()> cancelled;
  std::function<void(const std::string&)> log;
  RunnerOptions runner;  // for the DEM runs (cancel flag, host)
};

// Never throws for failed runs or NLopt trouble (said in notes); throws
// engine::InputError for designs it cannot use.
DiagnosisResult diagnose(const Design& design, const calibration::CalibrationSpec& base_spec,
                         const DiagnosisSpec& spec, results_db::ResultsDb& db, Executor& executor,
                         const DiagnoseOptions& options = {});

// diagnosis.json (diagnosis_json.cpp): missing_physics, ranking [{name,
// score, evidence, status}], rmse_before, rmse_after, runs_used, and the rest.
std::string diagnosis_json(const DiagnosisResult& result);

}  // namespace triaxcal::study::diagnosis
