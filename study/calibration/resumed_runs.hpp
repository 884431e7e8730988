#pragma once
// Which stored runs a diagnosis run again on its own database may start
// from, so that one cut off and run again takes the first attempt's path
// and gives its answer.
//
// A calibration reuses every stored run of its inputs free, and begins
// with the stored points (docs/calibration.md, The loop). Runs stored after
// the first attempt began (its own, or those of a study run on the same
// database in the meantime) were not there at its start: taken as stored
// points from the start, they send the search elsewhere (the LIGGGHTS smoke
// control, diagnosed twice on one database: rmse_before 0.0959, then
// 0.1346). So a run stored since the first attempt began counts as stored
// only once this attempt asks for it again, and then costs what it cost the
// first time: replayed, the attempt sees what the first saw, makes its
// decisions and reports its runs_used. Runs stored before it began count
// from the start, as they did then.
#include <set>
#include <string>

#include "results_db/results_db.hpp"

namespace triaxcal::study::calibration {

class ResumedRuns {
 public:
  // Reads, before the attempt runs anything, when the study's first
  // attempt began (recorded in `db` as the artifact kResumeArtifactKind /
  // kFirstAttemptStarted of `study` by the first attempt, which is this one
  // when there is none) and the runs stored since.
  ResumedRuns(results_db::ResultsDb& db, const std::string& study);

  // Whether a stored run may count as stored (be a stored point, cost
  // nothing) at this moment of the attempt.
  [[nodiscard]] bool counts_as_stored(const std::string& key) const {
    return !later_.contains(key) || asked_.contains(key);
  }
  // The attempt asks for the run (a point it evaluates): from now on it
  // counts as stored.
  void asked(const std::string& key) { asked_.insert(key); }
  // How many runs were stored since the first attempt began (for the log).
  [[nodiscard]] std::size_t later_runs() const { return later_.size(); }
  // When the first attempt began (UTC, ISO 8601, whole seconds).
  [[nodiscard]] const std::string& first_attempt_started() const { return started_; }

  static constexpr const char* kResumeArtifactKind = "resume";
  static constexpr const char* kFirstAttemptStarted = "first_attempt_started";

 private:
  std::string started_;
  std::set<std::string> later_;
  std::set<std::string> asked_;
};

}  // namespace triaxcal::study::calibration
