// The study runner: parallel runs stored in the database, reruns that run
// only what is missing, interruption (SIGINT) and a hard kill (SIGKILL)
// that lose at most the runs in flight.
#include "study/runner.hpp"

#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <csignal>
#include <filesystem>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include "results_db/results_db.hpp"
#include "study/design.hpp"

using namespace triaxcal;
namespace fs = std::filesystem;

namespace {

const std::string kTinyDesign = std::string(TRIAXCAL_SOURCE_DIR) + "/tests/data/tiny_oat.toml";
const std::string kTriaxcal = std::string(TRIAXCAL_BINARY_DIR) + "/cli/triaxcal";

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("triaxcal_runner_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

int count_status(const results_db::ResultsDb& db, const std::string& study, results_db::RunStatus s) {
  int n = 0;
  for (const auto& r : db.study_runs(study)) n += r.status == s;
  return n;
}

// Starts `triaxcal run` on the tiny design in its own process.
pid_t start_run(const fs::path& db) {
  const pid_t pid = fork();
  if (pid == 0) {
    execl(kTriaxcal.c_str(), kTriaxcal.c_str(), "run", kTinyDesign.c_str(), "--db", db.c_str(), "--jobs", "2",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

// Waits until the database holds at least `n` done runs (or the process ends).
void wait_for_done(const fs::path& db, pid_t pid, int n) {
  for (int i = 0; i < 600; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    if (fs::exists(db)) {
      try {
        const auto r = results_db::ResultsDb::open(db.string(), true);
        if (count_status(r, "tiny-oat", results_db::RunStatus::done) >= n) return;
      } catch (const std::exception&) {
        // the writer may be creating the schema
      }
    }
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) return;
  }
}

}  // namespace

TEST_CASE("a design runs in parallel, is stored, and a rerun runs nothing", "[study][runner]") {
  const auto dir = fresh_dir("basic");
  const study::Design design = study::read_design_file(kTinyDesign);
  const auto runs = study::expand_runs(design);
  REQUIRE(runs.size() == 12);
  auto db = results_db::ResultsDb::open((dir / "results.db").string());
  study::RunnerOptions o;
  o.jobs = 2;
  const auto first = study::run_study(design, db, o);
  CHECK(first.done == 12);
  CHECK(first.failed == 0);
  // Seeds share packings across pressures and sliding-friction levels.
  CHECK(first.packings_reused > 0);
  const auto again = study::run_study(design, db, o);
  CHECK(again.already_done == 12);
  CHECK(again.done == 0);
  CHECK(count_status(db, "tiny-oat", results_db::RunStatus::done) == 12);
  for (const auto& r : runs) {
    const auto resp = db.responses(r.key);
    CHECK(resp.count("phi_peak_deg") == 1);
  }

  // One worker gives the same numbers as two (runs are pure functions of
  // their inputs, and the packing cache reproduces a fresh preparation).
  auto serial_db = results_db::ResultsDb::open((dir / "serial.db").string());
  o.jobs = 1;
  study::run_study(design, serial_db, o);
  for (const auto& r : runs) {
    INFO(r.key);
    CHECK(serial_db.responses(r.key).at("phi_peak_deg") == db.responses(r.key).at("phi_peak_deg"));
    CHECK(serial_db.responses(r.key).at("volumetric_strain_at_end") ==
          db.responses(r.key).at("volumetric_strain_at_end"));
  }
  fs::remove_all(dir);
}

TEST_CASE("a failing run is stored with its reason and the study goes on", "[study][runner]") {
  const auto dir = fresh_dir("failing");
  // A preparation budget far too small fails every run; the study still ends.
  std::string text = study::read_design_file(kTinyDesign).text;
  text.replace(text.find("growth_steps = 1000"), std::string("growth_steps = 1000").size(),
               "growth_steps = 1000\nmax_preparation_steps = 1000");
  const study::Design design = study::design_from_text(text, "failing.toml");
  auto db = results_db::ResultsDb::open((dir / "results.db").string());
  study::RunnerOptions o;
  o.jobs = 2;
  const auto r = study::run_study(design, db, o);
  CHECK(r.failed == 12);
  for (const auto& run : db.study_runs("tiny-oat")) {
    CHECK(run.status == results_db::RunStatus::failed);
    CHECK_THAT(run.error, Catch::Matchers::Contains("max_preparation_steps"));
  }
  fs::remove_all(dir);
}

TEST_CASE("SIGINT and SIGKILL lose at most the runs in flight; a rerun completes the study", "[study][runner][cli]") {
  for (const int sig : {SIGINT, SIGKILL}) {
    INFO("signal " << sig);
    const auto dir = fresh_dir("signal" + std::to_string(sig));
    const fs::path db_path = dir / "results.db";
    const pid_t pid = start_run(db_path);
    wait_for_done(db_path, pid, 2);
    kill(pid, sig);
    int status = 0;
    waitpid(pid, &status, 0);
    if (sig == SIGINT) {
      REQUIRE(WIFEXITED(status));
      CHECK(WEXITSTATUS(status) == 130);
    }
    int done_before = 0;
    {
      const auto db = results_db::ResultsDb::open(db_path.string(), true);
      const auto check = db.query("PRAGMA integrity_check");
      REQUIRE(check.rows.size() == 1);
      CHECK(check.rows[0][0].value_or("") == "ok");
      done_before = count_status(db, "tiny-oat", results_db::RunStatus::done);
      CHECK(done_before >= 2);
    }
    // The rerun completes the study: 12 runs, no duplicates, none lost.
    const pid_t again = start_run(db_path);
    waitpid(again, &status, 0);
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 0);
    const auto db = results_db::ResultsDb::open(db_path.string(), true);
    CHECK(db.study_runs("tiny-oat").size() == 12);
    CHECK(count_status(db, "tiny-oat", results_db::RunStatus::done) == 12);
    const auto n = db.query("SELECT COUNT(*) FROM runs");
    CHECK(n.rows[0][0].value_or("") == "12");
    fs::remove_all(dir);
  }
}

TEST_CASE("mpirun: rank 0 writes, the other ranks run; the database matches a threaded run's", "[study][runner][mpi]") {
  const auto dir = fresh_dir("mpi");
  const fs::path mpi_db = dir / "mpi.db", thread_db = dir / "threads.db";
  // Open MPI refuses root unless told; CI runs as root.
  setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
  setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
  const std::string cmd = "mpirun --oversubscribe -n 3 " + kTriaxcal + " run " + kTinyDesign + " --db " +
                          mpi_db.string() + " > " + (dir / "mpi.log").string() + " 2>&1";
  REQUIRE(std::system(cmd.c_str()) == 0);
  {
    const study::Design design = study::read_design_file(kTinyDesign);
    auto db = results_db::ResultsDb::open(thread_db.string());
    study::RunnerOptions o;
    o.jobs = 2;
    study::run_study(design, db, o);
  }
  const auto a = results_db::ResultsDb::open(mpi_db.string(), true);
  const auto b = results_db::ResultsDb::open(thread_db.string(), true);
  const auto runs_a = a.study_runs("tiny-oat");
  REQUIRE(runs_a.size() == 12);
  for (const auto& run : runs_a) {
    INFO(run.key);
    CHECK(run.status == results_db::RunStatus::done);
    const auto ra = a.responses(run.key), rb = b.responses(run.key);
    REQUIRE(ra.size() == rb.size());
    for (const auto& [name, value] : ra) {
      INFO(name);
      if (std::isnan(value))
        CHECK(std::isnan(rb.at(name)));
      else
        CHECK(rb.at(name) == value);  // bitwise: the same pure function of the same inputs
    }
  }
  fs::remove_all(dir);
}

TEST_CASE("a plan's cost comes from the protocol, not from what runs are stored", "[study][runner][cost]") {
  const auto dir = fresh_dir("plan");
  const study::Design design = study::read_design_file(kTinyDesign);
  auto empty = results_db::ResultsDb::open(":memory:");
  const study::StudyPlan fresh = study::plan_study(design, empty);
  REQUIRE(fresh.to_run == 12);
  REQUIRE(fresh.runs.size() == 12);
  // A packing depends on the rolling friction and the seed, not on the
  // sliding friction or the pressure: 2 x 2 packings prepared, 8 runs
  // reuse one of them.
  CHECK(fresh.packings_shared == 8);
  double sum = 0.0;
  for (const auto& r : fresh.runs) sum += r.particle_steps();
  CHECK(fresh.particle_steps == Approx(sum));
  CHECK(fresh.particle_steps_saved == Approx(8.0 * 300 * design.base.growth_steps));

  // A database holding another study's runs, with a throughput far from
  // this machine's, changes nothing.
  auto other = results_db::ResultsDb::open((dir / "other.db").string());
  other.upsert_study({"elsewhere", "oat", "", ""});
  results_db::RunRecord foreign;
  foreign.key = "foreign-run";
  other.attach_run("elsewhere", 0, foreign);
  results_db::RunOutcome outcome;
  outcome.particle_steps = 1.0e12;
  outcome.wall_seconds = 1.0;
  outcome.particles = 300;
  other.store_result("foreign-run", outcome);
  const study::StudyPlan beside = study::plan_study(design, other);
  CHECK(beside.particle_steps == fresh.particle_steps);
  REQUIRE(beside.runs.size() == fresh.runs.size());
  for (std::size_t i = 0; i < beside.runs.size(); ++i) CHECK(beside.runs[i].steps() == fresh.runs[i].steps());

  // A stored packing (that of the base point's rolling friction at seed 1:
  // 2 points x 2 pressures use it) takes its growth out of the plan.
  const auto runs = study::expand_runs(design);
  other.store_packing(study::packing_key(runs.front().spec), 300, "# a packing\n");
  const study::StudyPlan cached = study::plan_study(design, other);
  CHECK(cached.packings_cached == 4);
  CHECK(fresh.particle_steps - cached.particle_steps == Approx(300.0 * design.base.growth_steps));
  fs::remove_all(dir);
}
