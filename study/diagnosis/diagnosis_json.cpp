// diagnosis.json (docs/diagnosis.md, "Output: diagnosis.json"): the
// artifact built from a finished diagnosis; diagnosis_artifact.cpp is its
// schema.
#include <nlohmann/json.hpp>

#include "study/diagnosis/diagnose.hpp"
#include "study/diagnosis/diagnosis_artifact.hpp"

namespace triaxcal::study::diagnosis {
namespace {

ArtifactCandidate candidate_of(const RankedCandidate& c) {
  ArtifactCandidate a;
  a.name = c.name;
  a.score = c.score;
  a.evidence = c.evidence;
  a.status = c.status;
  if (!c.not_applicable.empty()) a.not_applicable = c.not_applicable;
  if (!c.untested.empty()) a.untested = c.untested;
  if (c.verdict && !c.verdict->implausible.empty()) a.implausible = c.verdict->implausible;
  if (c.verdict)
    a.verdict = ArtifactVerdict{c.verdict->failed, c.verdict->gain, c.verdict->gain_error, c.verdict->t, c.verdict->t_needed};
  if (c.measured) {
    ArtifactMeasured m{c.measured->strength, c.measured->remaining_cells, c.measured->new_cells, {}};
    if (const auto& p = c.measured->plausibility)
      m.plausibility = ArtifactPlausibility{p->deviator_kPa, p->scatter_kPa, p->seeds, p->allowed_kPa};
    a.measured = std::move(m);
  }
  a.signature_largest_in = c.signature_where;
  if (c.recalibrated) {
    ArtifactRecalibration r{c.misfit_after, c.aic_change, {}, c.stop_reason, c.on_bound};
    for (const auto& [k, v] : c.parameters) r.parameters[k] = v;
    a.recalibration = std::move(r);
  }
  return a;
}

}  // namespace

DiagnosisArtifact diagnosis_artifact(const DiagnosisResult& r) {
  DiagnosisArtifact a;
  a.missing_physics = r.missing_physics;
  for (const auto& c : r.ranking) a.ranking.push_back(candidate_of(c));
  a.rmse_before = r.rmse_before;
  a.rmse_after = r.rmse_after;
  a.rmse_definition =
      "the mean over the replicate packings (packing.replicate_seeds) of the overall misfit: RMS over tests of the "
      "normalised RMSE of q/sigma3 and eps_v on a common strain grid (calibration.json misfit.definition); the "
      "calibration's best verified misfit only where no replicate packing's runs are complete";
  a.runs_used = r.runs_used;
  a.budget_exhausted = r.budget_exhausted;
  a.replicate_scatter = r.replicate_scatter;
  a.packing = {r.replicate_seeds,
               r.base_judged,
               r.packing_misfits,
               r.packing_scatter,
               r.independent_cells,
               r.rules.packing_quantile,
               r.packing_quantile,
               "scatter: RMS of the misfit between every pair of packings of the base answer; misfit_quantile = "
               "scatter x sqrt(chi2_{nu, quantile} / nu), nu = independent_cells (docs/diagnosis.md, \"The packing "
               "quantile\")"};
  a.material_class = to_string(r.material_class);
  a.material_class_from = r.material_class_source;
  a.rules = r.rules;
  for (const auto& c : r.ranking)
    if (c.status == "untested") a.untested.push_back({c.name, c.untested});
  a.remaining_mismatch = r.remaining_mismatch;
  a.equivalent_explanations = r.equivalent_explanations;
  a.telling_apart = r.telling_apart;
  if (!r.best_partial.empty()) {
    a.best_partial = r.best_partial;
    a.best_partial_gain = r.best_partial_gain;
  }
  a.conclusion = r.conclusion;
  for (std::size_t i = 0; i < r.base.best.size(); ++i) a.base_parameters[r.base.free[i].key] = r.base.best[i];
  a.base_on_bound = r.base_on_bound;
  a.base_beyond_physical_range = r.base_beyond_physical_range;
  a.chosen_beyond_physical_range = r.chosen_beyond_physical_range;
  for (const auto& e : r.base_bound_extensions)
    a.base_bounds_widened.push_back({e.key, e.side, e.old_bound, e.new_bound, e.at_limit});
  if (r.chosen) {
    std::map<std::string, double> p;
    for (std::size_t i = 0; i < r.chosen->best.size(); ++i) p[r.chosen->free[i].key] = r.chosen->best[i];
    a.chosen_parameters = std::move(p);
  }
  for (const auto& c : r.mismatch.cells)
    a.cells.push_back({c.confining_pressure_kPa, c.curve, c.range, c.strain_from, c.strain_to, c.bias, c.rmse, c.scatter,
                       c.noise_floor, c.significant});
  for (const auto& c : r.mismatch.responses)
    a.responses.push_back({c.confining_pressure_kPa, c.response, c.recorded, c.simulated, c.difference, c.scatter,
                           c.significant});
  a.notes = r.notes;
  return a;
}

std::string diagnosis_json(const DiagnosisResult& r) { return nlohmann::json(diagnosis_artifact(r)).dump(2) + "\n"; }

}  // namespace triaxcal::study::diagnosis
