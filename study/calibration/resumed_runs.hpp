#pragma once
// Which stored runs a study run again on its own database may start from,
// so that a diagnosis cut off and run again takes the first attempt's path
// and gives its answer.
//
// A calibration reuses every stored run of its inputs free, and begins
// with the stored points (docs/calibration.md, The loop). The runs a study
// made itself on an earlier attempt were not there when that attempt
// began: taken as stored points from the start, they send the search
// elsewhere (the LIGGGHTS smoke control, diagnosed twice on one database:
// rmse_before 0.0959, then 0.1346). So a run stored since the study was
// first stored (its own earlier work, or another study's since) counts as
// stored only once this attempt asks for it again, and then costs what it
// cost the first time: replayed, the attempt sees what the first saw,
// makes its decisions and reports its runs_used. Runs stored before the
// study was count from the start, as they did then.
#include <set>
#include <string>

#include "results_db/results_db.hpp"

namespace triaxcal::study::calibration {

class ResumedRuns {
 public:
  // The runs `db` stored since `study` was first stored, read now (before
  // the attempt runs anything); none for a study the database does not hold.
  ResumedRuns(const results_db::ResultsDb& db, const std::string& study);

  // Whether a stored run may count as stored (be a stored point, cost
  // nothing) at this moment of the attempt.
  [[nodiscard]] bool counts_as_stored(const std::string& key) const {
    return !earlier_.contains(key) || asked_.contains(key);
  }
  // The attempt asks for the run (a point it evaluates): from now on it
  // counts as stored.
  void asked(const std::string& key) { asked_.insert(key); }
  // How many runs were stored since the study began (for the log).
  [[nodiscard]] std::size_t earlier_runs() const { return earlier_.size(); }

 private:
  std::set<std::string> earlier_;
  std::set<std::string> asked_;
};

}  // namespace triaxcal::study::calibration
