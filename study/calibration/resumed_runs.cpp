#include "study/calibration/resumed_runs.hpp"

#include <nlohmann/json.hpp>

namespace triaxcal::study::calibration {
namespace {

// `text` as an SQL string literal.
std::string sql_literal(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

}  // namespace

ResumedRuns::ResumedRuns(results_db::ResultsDb& db, const std::string& study) {
  // The first attempt's start is a marker of its own, not the study's
  // creation: a study of the same name may be older (`triaxcal calibrate`
  // of the same design before its diagnosis), and its runs were there when
  // the diagnosis began.
  if (const auto marker = db.find_artifact(study, kResumeArtifactKind, kFirstAttemptStarted)) {
    started_ = nlohmann::json::parse(*marker).at("utc").get<std::string>();
  } else {
    started_ = results_db::utc_now();
    db.store_artifact(study, kResumeArtifactKind, kFirstAttemptStarted, nlohmann::json{{"utc", started_}}.dump());
  }
  // A run counts as stored since then when it was attached since, or done
  // since (a run attached earlier, left pending or interrupted, and
  // finished later: the first attempt paid for it). The timestamps have
  // whole seconds: a run stored in the second the first attempt began is
  // taken as later, by the first attempt as by every replay, so the rule
  // is the same for all of them and the replay stays exact; such a run is
  // only not reused as a stored point.
  const std::string t = sql_literal(started_);
  const auto rows = db.query("SELECT key FROM runs WHERE created_at >= " + t + " OR finished_at >= " + t);
  for (const auto& row : rows.rows)
    if (row[0]) later_.insert(*row[0]);
}

}  // namespace triaxcal::study::calibration
