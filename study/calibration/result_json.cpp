// calibration.json (issue 6): the contract fields first (parameters,
// misfit {overall, per_test}, runs_used, budget_exhausted), then what a
// reader needs to judge the answer.
#include <algorithm>
#include <cmath>
#include <fmt/core.h>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>

#include "study/calibration/calibration.hpp"
#include "study/calibration/reach.hpp"
#include "study/calibration/specimen_size.hpp"
#include "study/json_number.hpp"

namespace triaxcal::study::calibration {
namespace {

using nlohmann::json;

json optional_number(const std::optional<double>& v) { return v ? number_or_null(*v) : json(nullptr); }

// The mean of a response over the test's successful runs at the answer
// (null when none has it).
json mean_response(const std::vector<TestRun>& runs, int target, const std::string& name) {
  double sum = 0.0;
  int n = 0;
  for (const auto& run : runs) {
    if (run.target != target || !run.ok) continue;
    const auto it = run.responses.find(name);
    if (it == run.responses.end() || !std::isfinite(it->second)) continue;
    sum += it->second;
    ++n;
  }
  return n > 0 ? json(sum / n) : json(nullptr);
}

json limits_json(const PorosityLimits& l) {
  return {{"densest", l.densest}, {"loosest", l.loosest}, {"source", l.source}, {"note", l.note}};
}

// Each test's density state: the porosity it was prepared to and how it was
// chosen, and what the runs at the answer had at the start of shear.
void add_state_at_shear(json& e, const Target& target, const std::vector<TestRun>& runs, int t) {
  e["porosity_target"] = target.porosity;
  e["porosity_mapping"] = to_string(target.porosity_mapping);
  e["porosity_tolerance"] = optional_number(target.porosity_tolerance);
  e["initial_void_ratio"] = optional_number(target.initial_void_ratio);
  e["relative_density"] = optional_number(target.relative_density);
  e["porosity_note"] = target.porosity_note;
  e["porosity_at_shear"] = mean_response(runs, t, "porosity_at_shear");
  e["coordination_at_shear"] = mean_response(runs, t, "coordination_at_shear");
  e["specimen_to_d50"] = mean_response(runs, t, "specimen_to_d50");
  std::int64_t particles = 0;
  for (const auto& run : runs)
    if (run.target == t && run.ok) particles = std::max(particles, run.particles);
  e["particles"] = particles > 0 ? json(particles) : json(nullptr);
}

// The spheres' porosity limits each relative-density test maps onto, and
// where they come from: "measured", "design" or "assumed" (one source for
// all, else "mixed"; null when no test maps a relative density).
json porosity_limits_json(const CalibrationSpec& spec) {
  json per_test = json::array();
  std::set<std::string> sources;
  for (const auto& target : spec.targets) {
    if (!target.porosity_limits) continue;
    json l = limits_json(*target.porosity_limits);
    l["confining_pressure_kPa"] = target.confining_pressure_kPa;
    per_test.push_back(l);
    sources.insert(target.porosity_limits->source);
  }
  return {{"source", sources.empty() ? json(nullptr) : sources.size() == 1 ? json(*sources.begin()) : json("mixed")},
          {"per_test", per_test}};
}

// The specimens' size (specimen_size.hpp): particles and the smallest D/d50
// of the runs at the answer.
json specimen_size_json(const CalibrationResult& r) {
  std::int64_t particles = 0;
  double smallest = std::numeric_limits<double>::infinity();
  for (const auto& run : r.best_runs) {
    if (!run.ok) continue;
    particles = std::max(particles, run.particles);
    const auto it = run.responses.find("specimen_to_d50");
    if (it != run.responses.end() && std::isfinite(it->second)) smallest = std::min(smallest, it->second);
  }
  return {{"particles", particles > 0 ? json(particles) : json(nullptr)},
          {"specimen_to_d50_min", std::isfinite(smallest) ? json(smallest) : json(nullptr)},
          {"warn_below_specimen_to_d50", kCalibrationSpecimenToD50},
          {"below", std::isfinite(smallest) ? json(smallest < kCalibrationSpecimenToD50) : json(nullptr)}};
}

}  // namespace

std::string result_json(const CalibrationSpec& spec, const CalibrationResult& r) {
  json j;
  json params = json::object();
  for (std::size_t i = 0; i < r.free.size() && i < r.best.size(); ++i) params[r.free[i].key] = r.best[i];
  j["parameters"] = params;

  json per_test = json::array();
  for (std::size_t t = 0; t < spec.targets.size(); ++t) {
    const Target& target = spec.targets[t];
    std::vector<TestMisfit> seeds;
    bool failed = false;
    std::vector<std::string> keys;
    for (const auto& run : r.best_runs)
      if (run.target == static_cast<int>(t)) {
        if (!run.ok) failed = true;
        else seeds.push_back(run.misfit);
        keys.push_back(run.key);
      }
    if (seeds.empty() && !failed) continue;
    json e;
    e["confining_pressure_kPa"] = target.confining_pressure_kPa;
    e["source"] = target.source;
    e["held_out"] = target.held_out;
    add_state_at_shear(e, target, r.best_runs, static_cast<int>(t));
    double q = 0, v = 0, resp = 0, tot = 0;
    for (const auto& m : seeds) q += m.q * m.q, v += m.volumetric * m.volumetric, resp += m.responses * m.responses,
                                tot += m.total * m.total;
    const double n = seeds.empty() ? 1.0 : static_cast<double>(seeds.size());
    e["total"] = failed ? json(nullptr) : number_or_null(std::sqrt(tot / n));
    e["q"] = number_or_null(std::sqrt(q / n));
    e["volumetric"] = number_or_null(std::sqrt(v / n));
    e["responses"] = number_or_null(std::sqrt(resp / n));
    e["run_keys"] = keys;
    if (failed) e["error"] = "a verification run failed";
    // Simulated against recorded responses at the answer (first seed).
    json sr = json::object();
    for (const auto& run : r.best_runs)
      if (run.target == static_cast<int>(t) && run.ok) {
        for (const auto& name : spec.responses) {
          const auto s = run.responses.find(name);
          const auto rec = target.responses.find(name);
          sr[name] = {{"simulated", s == run.responses.end() ? json(nullptr) : number_or_null(s->second)},
                      {"recorded", rec == target.responses.end() ? json(nullptr) : number_or_null(rec->second)}};
        }
        break;
      }
    e["responses_at_answer"] = sr;
    // The recorded curve, so that a report can be drawn from the database alone.
    if (target.curve)
      e["recorded_curve"] = {{"axial_strain", target.curve->axial_strain},
                             {"deviator_stress_kPa", target.curve->deviator_stress_kPa},
                             {"volumetric_strain", target.curve->volumetric_strain}};
    per_test.push_back(e);
  }
  j["misfit"] = {{"overall", r.best.empty() ? json(nullptr) : number_or_null(r.best_misfit)},
                 {"per_test", per_test},
                 {"held_out", r.holdout_misfit ? json(*r.holdout_misfit) : json(nullptr)},
                 {"replicate_scatter", r.replicate_scatter >= 0.0 ? json(r.replicate_scatter) : json(nullptr)},
                 // How many packing scatters the misfit is: near 1, the fit is as good as the packings can tell.
                 {"overall_over_replicate_scatter", !r.best.empty() && r.replicate_scatter > 0.0
                                                        ? number_or_null(r.best_misfit / r.replicate_scatter)
                                                        : json(nullptr)},
                 {"definition",
                  "per test: sqrt of the weighted mean of the squared parts the objective uses; q and volumetric are "
                  "normalised RMSEs on a common strain grid (q/sigma3 over the recorded peak q/sigma3, eps_v over the "
                  "recorded eps_v range), responses the RMS relative error; overall: RMS over the fitted tests"}};
  j["specimen_size"] = specimen_size_json(r);
  j["porosity_limits"] = porosity_limits_json(spec);
  j["runs_used"] = r.runs_used;
  j["runs_reused"] = r.runs_reused;
  j["failed_runs"] = r.failed_runs;
  j["budget_runs"] = spec.budget_runs;
  j["budget_particle_steps"] = spec.budget_particle_steps ? json(*spec.budget_particle_steps) : json(nullptr);
  j["particle_steps_used"] = r.particle_steps_used;  // estimated by the cost model
  // Multi-fidelity: the small specimens explored, the design's verified.
  j["fidelity"] = {{"low_fidelity_particles", spec.low_fidelity_particles > 0 ? json(spec.low_fidelity_particles)
                                                                              : json(nullptr)},
                   {"low_fidelity_runs", r.low_fidelity_runs},
                   {"high_fidelity_runs", r.runs_used - r.low_fidelity_runs}};
  j["budget_exhausted"] = r.budget_exhausted;
  j["converged"] = r.converged;
  j["stop_reason"] = r.stop_reason;
  j["mode"] = to_string(spec.mode);
  j["objective"] = to_string(spec.objective);
  j["surrogate"] = r.surrogate;

  json free = json::array();
  for (std::size_t i = 0; i < r.free.size(); ++i) {
    json f = {{"key", r.free[i].key}, {"lower", r.free[i].lower}, {"upper", r.free[i].upper},
              {"log_scale", r.free[i].log_scale}};
    if (i < r.valley.lower.size()) {
      f["valley"] = {r.valley.lower[i], r.valley.upper[i]};
      f["identified"] = static_cast<bool>(r.valley.identified[i]);
    }
    free.push_back(f);
  }
  j["free"] = free;
  // Keys of the answer's parameters on a bound (study/analysis/bounds.hpp),
  // and every widening of a bound (extend_bounds), in order.
  j["on_bound"] = r.on_bound;
  j["extend_bounds"] = spec.extend_bounds;
  json extensions = json::array();
  for (const auto& x : r.bound_extensions)
    extensions.push_back({{"key", x.key},
                          {"side", x.side},
                          {"old_bound", x.old_bound},
                          {"new_bound", x.new_bound},
                          {"at_limit", x.at_limit}});
  j["bound_extensions"] = extensions;
  j["valley"] = {{"threshold", number_or_null(r.valley.threshold)},
                 {"surrogate_error", number_or_null(r.valley.surrogate_error)},
                 {"samples", r.valley.samples},
                 {"correlation", r.valley.correlation},
                 {"combinations", r.valley.combinations},
                 {"points", r.valley.points}};
  json hist = json::array();
  for (const auto& e : r.history) {
    json runs = json::array();
    for (const auto& run : e.runs)
      runs.push_back({{"target_kPa", spec.targets[static_cast<std::size_t>(run.target)].confining_pressure_kPa},
                      {"seed", run.seed},
                      {"key", run.key},
                      {"ok", run.ok},
                      {"particles", run.particles},
                      {"error", run.error},
                      {"misfit", number_or_null(run.misfit.total)}});
    hist.push_back({{"values", e.values},
                    {"misfit", number_or_null(e.misfit)},
                    {"origin", e.origin},
                    {"new_runs", e.new_runs},
                    {"fidelity", to_string(e.fidelity)},
                    {"particle_steps", e.particle_steps},
                    {"runs", runs}});
  }
  j["history"] = hist;
  // What the searched box reaches (reach.hpp): the evidence where the fit falls short.
  const Reach reach = reach_of(spec, r);
  json reach_responses = json::array(), reach_differences = json::array();
  for (const auto& x : reach.responses)
    reach_responses.push_back({{"response", x.response},
                               {"confining_pressure_kPa", x.confining_pressure_kPa},
                               {"lowest", number_or_null(x.lowest)},
                               {"highest", number_or_null(x.highest)},
                               {"at_answer", number_or_null(x.at_answer)},
                               {"recorded", number_or_null(x.recorded)},
                               {"run_scatter", number_or_null(x.run_scatter)},
                               {"points", x.points}});
  for (const auto& x : reach.differences)
    reach_differences.push_back({{"response", x.response},
                                 {"low_kPa", x.low_kPa},
                                 {"high_kPa", x.high_kPa},
                                 {"largest", number_or_null(x.largest)},
                                 {"largest_at", x.largest_at},
                                 {"smallest", number_or_null(x.smallest)},
                                 {"at_answer", number_or_null(x.at_answer)},
                                 {"recorded", number_or_null(x.recorded)},
                                 {"run_scatter", number_or_null(x.run_scatter)},
                                 {"points", x.points}});
  j["reach"] = {{"responses", reach_responses},
                {"differences", reach_differences},
                {"definition",
                 "over the points verified on the design's specimens: each response's range per fitted pressure and "
                 "the range of its difference between the lowest and the highest fitted pressure; run_scatter is one "
                 "run's standard deviation at the answer, from its seeds (the error bar)"}};
  j["notes"] = r.notes;
  return j.dump(2) + "\n";
}

}  // namespace triaxcal::study::calibration
