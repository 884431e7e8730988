#pragma once
// The calibration's DEM runs, through the study runner and the results
// database: every run is stored under the calibration's study (its key is
// the hash of its complete inputs, so a run any study already did is found,
// not repeated), and a batch of points runs on the executor's workers.
#include <string>

#include "results_db/results_db.hpp"
#include "study/calibration/calibration.hpp"
#include "study/calibration/resumed_runs.hpp"
#include "study/executor.hpp"
#include "study/runner.hpp"

namespace triaxcal::study::calibration {

class DbEvaluator final : public Evaluator {
 public:
  // `study` names the study the runs are attached to (usually design.name).
  // `resumed` (optional, shared by every evaluator of one attempt): the
  // study's own earlier runs count as stored only once asked for again
  // (resumed_runs.hpp); without it every stored run counts.
  DbEvaluator(const Design& design, const CalibrationSpec& spec, results_db::ResultsDb& db, Executor& executor,
              RunnerOptions options, std::string study, ResumedRuns* resumed = nullptr);

  std::vector<Evaluation> evaluate(const std::vector<std::vector<double>>& points, const std::vector<int>& targets,
                                   const std::vector<std::uint64_t>& seeds, const std::string& origin,
                                   Fidelity fidelity) override;
  // Done runs of any study whose inputs are this calibration's at some free
  // values and the fidelity's specimens, grouped into points that have
  // every requested test and seed (with `resumed`, less the study's earlier
  // runs not asked for again yet).
  std::vector<Evaluation> stored(const std::vector<int>& targets, const std::vector<std::uint64_t>& seeds,
                                 Fidelity fidelity) override;

  // The run of one test, from the database (ok = false with the stored
  // error when it is not done).
  TestRun load(int target, std::uint64_t seed, const std::string& key) const;

 private:
  const Design& design_;
  const CalibrationSpec& spec_;
  results_db::ResultsDb& db_;
  Executor& executor_;
  RunnerOptions options_;
  std::string study_;
  ResumedRuns* resumed_;
  int next_point_ = 0;
  [[nodiscard]] bool counts_as_stored(const std::string& key) const {
    return resumed_ == nullptr || resumed_->counts_as_stored(key);
  }
};

}  // namespace triaxcal::study::calibration
