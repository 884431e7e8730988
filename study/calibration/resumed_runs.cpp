#include "study/calibration/resumed_runs.hpp"

namespace triaxcal::study::calibration {
namespace {

// `text` as an SQL string literal.
std::string sql_literal(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

}  // namespace

ResumedRuns::ResumedRuns(const results_db::ResultsDb& db, const std::string& study) {
  // Every run stored since the study was first stored (its first attempt
  // began): its own work, and that of any study run after it in the
  // meantime (a benchmark's leave-one-out diagnosis that ran on the same
  // database after this one was cut off), none of which the first attempt
  // found at its start. created_at has whole seconds: a run stored in the
  // second the study was counts as later, the safe side, since a study
  // stores itself just before its first runs. Studies that run at the same
  // time on one database are not replayed exactly.
  const auto rows = db.query("SELECT key FROM runs WHERE created_at >= (SELECT created_at FROM studies WHERE name = " +
                             sql_literal(study) + ")");
  for (const auto& row : rows.rows)
    if (row[0]) earlier_.insert(*row[0]);
}

}  // namespace triaxcal::study::calibration
