#include "study/calibration/db_evaluator.hpp"

#include <fmt/core.h>
#include <map>
#include <set>

#include "engine/measure/responses.hpp"
#include "engine/protocol/spec_access.hpp"
#include "study/run_outcome.hpp"
#include "study/spec_file.hpp"

namespace triaxcal::study::calibration {

DbEvaluator::DbEvaluator(const Design& design, const CalibrationSpec& spec, results_db::ResultsDb& db,
                         Executor& executor, RunnerOptions options, std::string study, ResumedRuns* resumed)
    : design_(design), spec_(spec), db_(db), executor_(executor), options_(std::move(options)), study_(std::move(study)),
      resumed_(resumed) {}

TestRun DbEvaluator::load(int target, std::uint64_t seed, const std::string& key) const {
  TestRun r;
  r.target = target;
  r.seed = seed;
  r.key = key;
  const auto stored = db_.find_run(key);
  if (!stored || stored->status != results_db::RunStatus::done) {
    r.error = stored ? (stored->error.empty() ? "not run (" + results_db::to_string(stored->status) + ")" : stored->error)
                     : "not run";
    return r;
  }
  r.particles = stored->particles;
  const auto curve = db_.curve(key);
  if (!curve) {
    r.error = "stored run has no curve";
    return r;
  }
  const Target& t = spec_.targets[static_cast<std::size_t>(target)];
  const auto m = t.header.find("measurement");
  try {
    r.curve = curve_from_stored(*curve, t.confining_pressure_kPa, m == t.header.end() ? "global" : m->second);
    r.responses = db_.responses(key);
    r.misfit = test_misfit(r.curve, r.responses, t, spec_);
    r.ok = true;
  } catch (const std::exception& e) {
    r.error = e.what();
  }
  return r;
}

std::vector<Evaluation> DbEvaluator::evaluate(const std::vector<std::vector<double>>& points,
                                              const std::vector<int>& targets, const std::vector<std::uint64_t>& seeds,
                                              const std::string& origin, Fidelity fidelity) {
  std::vector<RunSpec> runs;
  std::vector<Evaluation> out(points.size());
  std::set<std::string> done_before;
  for (std::size_t p = 0; p < points.size(); ++p) {
    out[p].values = points[p];
    out[p].origin = origin;
    out[p].fidelity = fidelity;
    const int point = next_point_++;
    for (int t : targets)
      for (auto seed : seeds) {
        RunSpec r;
        r.spec = spec_for(design_, spec_, spec_.targets[static_cast<std::size_t>(t)], points[p], seed, fidelity);
        r.key = run_key(r.spec);
        r.point = point;
        for (std::size_t i = 0; i < spec_.free.size(); ++i) r.values[spec_.free[i].key] = points[p][i];
        r.seed = seed;
        r.confining_pressure_kPa = spec_.targets[static_cast<std::size_t>(t)].confining_pressure_kPa;
        // A run stored since this study began (an earlier attempt's), asked
        // for the first time in this attempt, costs what it cost then
        // (ResumedRuns).
        if (const auto s = db_.find_run(r.key);
            s && s->status == results_db::RunStatus::done && counts_as_stored(r.key))
          done_before.insert(r.key);
        runs.push_back(std::move(r));
      }
  }
  if (resumed_)
    for (const auto& r : runs) resumed_->asked(r.key);
  run_runs({study_, to_string(design_.kind), design_.text, design_.path}, runs, db_, options_, executor_);
  std::set<std::string> counted;
  std::size_t i = 0;
  for (std::size_t p = 0; p < points.size(); ++p)
    for (int t : targets)
      for (auto seed : seeds) {
        const auto& key = runs[i++].key;
        out[p].runs.push_back(load(t, seed, key));
        // A run is paid for once, by the first point that asked for it.
        if (!done_before.count(key) && counted.insert(key).second) ++out[p].new_runs;
      }
  return out;
}

std::vector<Evaluation> DbEvaluator::stored(const std::vector<int>& targets, const std::vector<std::uint64_t>& seeds,
                                            Fidelity fidelity) {
  // Candidate runs: done runs at one of the targets' pressures and seeds.
  const auto rows = db_.query("SELECT key, spec_text FROM runs WHERE status = 'done'");
  std::set<std::string> done;
  std::set<std::vector<double>> candidates;
  for (const auto& row : rows.rows) {
    if (!row[0] || !row[1]) continue;
    if (!counts_as_stored(*row[0])) continue;  // stored since this study began, not asked for yet
    done.insert(*row[0]);
    try {
      const auto spec = spec_from_toml(parse_toml_text(*row[1], "stored run " + *row[0]), "stored run " + *row[0]);
      std::vector<double> v;
      bool inside = true;
      for (const auto& f : spec_.free) {
        const double x = engine::get_parameter(spec, f.key);
        if (x < f.lower || x > f.upper) inside = false;
        v.push_back(x);
      }
      if (inside) candidates.insert(v);
    } catch (const std::exception&) {
      // A run stored by another engine version's spec format: not reusable.
    }
  }
  std::vector<Evaluation> out;
  std::vector<RunSpec> reused;
  for (const auto& v : candidates) {
    bool complete = true;
    std::vector<std::pair<int, std::pair<std::uint64_t, std::string>>> keys;
    std::vector<RunSpec> specs;
    for (int t : targets)
      for (auto seed : seeds) {
        RunSpec r;
        r.spec = spec_for(design_, spec_, spec_.targets[static_cast<std::size_t>(t)], v, seed, fidelity);
        r.key = run_key(r.spec);
        r.point = next_point_;
        for (std::size_t i = 0; i < spec_.free.size(); ++i) r.values[spec_.free[i].key] = v[i];
        r.seed = seed;
        r.confining_pressure_kPa = spec_.targets[static_cast<std::size_t>(t)].confining_pressure_kPa;
        if (!done.count(r.key)) complete = false;
        keys.push_back({t, {seed, r.key}});
        specs.push_back(std::move(r));
      }
    if (!complete) continue;
    ++next_point_;
    reused.insert(reused.end(), specs.begin(), specs.end());
    Evaluation e;
    e.values = v;
    e.origin = "stored";
    e.fidelity = fidelity;
    for (const auto& [t, sk] : keys) e.runs.push_back(load(t, sk.first, sk.second));
    out.push_back(std::move(e));
  }
  // Attach the reused runs to this calibration's study (all done: nothing
  // runs), so that its report and `triaxcal query --runs` list them.
  if (!reused.empty())
    run_runs({study_, to_string(design_.kind), design_.text, design_.path}, reused, db_, options_, executor_);
  return out;
}

}  // namespace triaxcal::study::calibration
