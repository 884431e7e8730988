// ResumedRuns: which stored runs a diagnosis run again may start from.
#include "study/calibration/resumed_runs.hpp"

#include <catch2/catch.hpp>
#include <chrono>
#include <thread>

#include "results_db/results_db.hpp"
#include "tests/results_db/temp_folder.hpp"

using namespace triaxcal;
using study::calibration::ResumedRuns;

namespace {

void attach(results_db::ResultsDb& db, const std::string& study, const std::string& key) {
  results_db::RunRecord r;
  r.key = key;
  r.seed = 1;
  r.confining_pressure_kPa = 100.0;
  db.attach_run(study, 0, r);
}

// Timestamps have whole seconds: what follows happens in a later one.
void next_second() { std::this_thread::sleep_for(std::chrono::milliseconds(1100)); }

}  // namespace

TEST_CASE("runs stored before a diagnosis first began count at once and runs stored since only once asked for",
          "[calibration][resume]") {
  test::TempFolder dir;
  auto db = results_db::ResultsDb::open(dir.file("runs.db"));
  // A calibration of the same study name before the diagnosis: its runs
  // were there when the diagnosis began.
  db.upsert_study({"d", "calibrate", "design", "d.toml"});
  attach(db, "d", "calibration");
  attach(db, "d", "left pending");  // attached, not run yet
  next_second();

  ResumedRuns first(db, "d");  // the first attempt: it records when it began
  CHECK(first.later_runs() == 0);
  CHECK(first.counts_as_stored("calibration"));
  next_second();
  attach(db, "d", "own");
  db.store_failure("left pending", results_db::RunStatus::interrupted, "cut off", 1.0);  // finished since
  db.upsert_study({"other", "diagnose", "design", "other.toml"});
  attach(db, "other", "another study's");  // stored since, by a study run in between

  ResumedRuns again(db, "d");  // run again: the first attempt's start holds
  CHECK(again.first_attempt_started() == first.first_attempt_started());
  CHECK(again.later_runs() == 3);
  CHECK(again.counts_as_stored("calibration"));
  CHECK_FALSE(again.counts_as_stored("own"));
  CHECK_FALSE(again.counts_as_stored("left pending"));
  CHECK_FALSE(again.counts_as_stored("another study's"));
  CHECK(again.counts_as_stored("never stored"));
  again.asked("own");
  CHECK(again.counts_as_stored("own"));
  CHECK_FALSE(again.counts_as_stored("another study's"));

  // Another study's first attempt, in a later second: everything stored
  // before it counts.
  next_second();
  ResumedRuns other(db, "other");
  CHECK(other.later_runs() == 0);
  CHECK(other.counts_as_stored("own"));
}
