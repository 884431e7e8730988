// `triaxcal query` end to end: the built executable on a small database.
// Skipped (with a warning) when the executable has not been built.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

#include "results_db/results_db.hpp"
#include "tests/results_db/temp_folder.hpp"

using namespace triaxcal;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

namespace {

const std::string kExe = std::string(TRIAXCAL_BINARY_DIR) + "/cli/triaxcal";

struct Outcome {
  int status;
  std::string out, err;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs `triaxcal ARGS` in `dir` (args already quoted for the shell).
Outcome run_cli(const test::TempFolder& dir, const std::string& args) {
  const auto out = dir.file("stdout.txt");
  const auto err = dir.file("stderr.txt");
  const std::string cmd = "cd '" + dir.path().string() + "' && '" + kExe + "' " + args + " >'" + out + "' 2>'" + err + "'";
  const int raw = std::system(cmd.c_str());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(out), slurp(err)};
}

void fill(const std::string& path) {
  auto db = results_db::ResultsDb::open(path);
  db.upsert_study({"s", "oat", "design", "s.toml"});
  results_db::RunRecord r;
  r.key = "k1";
  r.seed = 1;
  r.confining_pressure_kPa = 100.0;
  r.parameters_json = R"({"material.rolling_friction": 0.2})";
  db.attach_run("s", 0, r);
  r.key = "k2";
  r.seed = 2;
  db.attach_run("s", 0, r);
  results_db::RunOutcome o;
  o.curve.columns = {"axial_strain", "deviator_stress_kPa", "volumetric_strain"};
  o.curve.values = {{0.0, 0.01}, {0.0, 150.0}, {0.0, 0.001}};
  o.responses = {{"peak_deviator_kPa", 150.0}};
  o.wall_seconds = 2.5;
  db.store_result("k1", o);
  db.store_failure("k2", results_db::RunStatus::failed, "diverged, at step 12", 1.0);
}

}  // namespace

TEST_CASE("triaxcal query reads, formats and refuses writes", "[db][cli]") {
  if (!std::filesystem::exists(kExe)) {
    WARN("not built: " << kExe);
    return;
  }
  test::TempFolder dir;
  fill(dir.file("results.db"));

  SECTION("a missing database is an error naming it, and none is created") {
    const auto r = run_cli(dir, "query --db nothing.db 'SELECT 1'");
    CHECK(r.status == 2);
    CHECK_THAT(r.err, Contains("nothing.db"));
    CHECK_FALSE(std::filesystem::exists(dir.file("nothing.db")));
  }
  SECTION("a write is refused with one line and status 2") {
    for (const char* sql : {"DELETE FROM runs", "INSERT INTO runs (key) VALUES (1)", "DROP TABLE runs",
                            "PRAGMA user_version = 3", "SELECT 1; DELETE FROM runs"}) {
      INFO(sql);
      const auto r = run_cli(dir, std::string("query \"") + sql + "\"");
      CHECK(r.status == 2);
      CHECK_THAT(r.err, StartsWith("triaxcal: error: query refused"));
      CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    }
    CHECK(run_cli(dir, "query 'SELECT count(*) AS n FROM runs' --format csv").out == "n\n2\n");
  }
  SECTION("csv has a header row and quotes where needed") {
    const auto r = run_cli(dir, "query --format csv 'SELECT key, error, wall_seconds FROM runs ORDER BY key'");
    CHECK(r.status == 0);
    CHECK(r.out == "key,error,wall_seconds\nk1,,2.5\nk2,\"diverged, at step 12\",1\n");
  }
  SECTION("json is an array of objects, NULL as null, numbers as numbers") {
    const auto r = run_cli(dir, "query --format json 'SELECT key, error, seed FROM runs ORDER BY key'");
    CHECK(r.status == 0);
    CHECK_THAT(r.out, Contains("\"key\": \"k1\"") && Contains("\"error\": null") && Contains("\"seed\": 1"));
  }
  SECTION("--runs and --responses") {
    const auto runs = run_cli(dir, "query --runs s");
    CHECK(runs.status == 0);
    CHECK_THAT(runs.out, StartsWith("point  key  status  seed  confining_pressure_kPa  parameters"));
    CHECK_THAT(runs.out, Contains("diverged, at step 12"));
    const auto resp = run_cli(dir, "query --responses s --format json");
    CHECK(resp.status == 0);
    CHECK_THAT(resp.out, Contains("\"material.rolling_friction\": 0.2") && Contains("\"peak_deviator_kPa\": 150.0") &&
                             Contains("\"peak_deviator_kPa\": null"));
    const auto none = run_cli(dir, "query --runs nope");
    CHECK(none.status == 2);
    CHECK_THAT(none.err, Contains("no study named 'nope'"));
  }
  SECTION("exactly one of SQL, --runs, --responses") {
    CHECK(run_cli(dir, "query").status == 2);
    CHECK(run_cli(dir, "query --runs s 'SELECT 1'").status == 2);
  }
}
