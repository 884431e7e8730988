// ResumedRuns: which stored runs a study run again may start from.
#include "study/calibration/resumed_runs.hpp"

#include <catch2/catch.hpp>
#include <chrono>
#include <thread>

#include "results_db/results_db.hpp"
#include "tests/results_db/temp_folder.hpp"

using namespace triaxcal;
using study::calibration::ResumedRuns;

namespace {

void store(results_db::ResultsDb& db, const std::string& study, const std::string& key) {
  results_db::RunRecord r;
  r.key = key;
  r.seed = 1;
  r.confining_pressure_kPa = 100.0;
  db.attach_run(study, 0, r);
}

}  // namespace

TEST_CASE("runs stored before a study began count at once and runs stored since only once asked for", "[calibration][resume]") {
  test::TempFolder dir;
  auto db = results_db::ResultsDb::open(dir.file("runs.db"));
  db.upsert_study({"before", "calibrate", "design", "before.toml"});
  store(db, "before", "old");
  // created_at has whole seconds: the study must begin in a later one.
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));
  db.upsert_study({"diagnosis", "diagnose", "design", "d.toml"});
  store(db, "diagnosis", "own");
  db.upsert_study({"after", "diagnose", "design", "after.toml"});
  store(db, "after", "since");  // another study's, stored after this one began
  store(db, "diagnosis", "old");  // found stored by this study on its first attempt

  ResumedRuns resumed(db, "diagnosis");
  CHECK(resumed.earlier_runs() == 2);
  CHECK(resumed.counts_as_stored("old"));
  CHECK_FALSE(resumed.counts_as_stored("own"));
  CHECK_FALSE(resumed.counts_as_stored("since"));
  CHECK(resumed.counts_as_stored("never stored"));
  resumed.asked("own");
  CHECK(resumed.counts_as_stored("own"));
  CHECK_FALSE(resumed.counts_as_stored("since"));

  // A study the database does not hold yet (a first attempt): every run counts.
  ResumedRuns fresh(db, "new study");
  CHECK(fresh.earlier_runs() == 0);
  CHECK(fresh.counts_as_stored("own"));
  CHECK(fresh.counts_as_stored("since"));
}
