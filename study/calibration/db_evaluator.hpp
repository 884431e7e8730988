#pragma once
// The calibration's DEM runs, through the study runner and the results
// database: every run is stored under the calibration's study (its key is
// the hash of its complete inputs, so a run any study already did is found,
// not repeated), and a batch of points runs on the executor's workers.
#include <string>

#include "results_db/results_db.hpp"
#include "study/calibration/calibration.hpp"
#include "study/executor.hpp"
#include "study/runner.hpp"

namespace triaxcal::study::calibration {

class DbEvaluator final : public Evaluator {
 public:
  // `study` names the study the runs are attached to (usually design.name).
  DbEvaluator(const Design& design, const CalibrationSpec& spec, results_db::ResultsDb& db, Executor& executor,
              RunnerOptions options, std::string study);

  std::vector<Evaluation> evaluate(const std::vector<std::vector<double>>& points, const std::vector<int>& targets,
                                   const std::vector<std::uint64_t>& seeds, const std::string& origin,
                                   Fidelity fidelity) override;
  // Done runs of any study whose inputs are this calibration's at some free
  // values and the fidelity's specimens, grouped into points that have
  // every requested test and seed.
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
  int next_point_ = 0;
};

}  // namespace triaxcal::study::calibration
