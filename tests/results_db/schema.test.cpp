// The schema: created and migrated on open, refused when newer or foreign.
#include <catch2/catch.hpp>
#include <fstream>
#include <sqlite3.h>
#include <string>
#include <thread>
#include <vector>

#include "results_db/results_db.hpp"
#include "tests/results_db/temp_folder.hpp"

using namespace triaxcal;
using Catch::Matchers::Contains;
using results_db::ResultsDb;

namespace {

// Runs SQL on a file with the plain C API, behind the module's back.
void raw_exec(const std::string& path, const std::string& sql) {
  sqlite3* db = nullptr;
  REQUIRE(sqlite3_open(path.c_str(), &db) == SQLITE_OK);
  char* err = nullptr;
  const int rc = sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &err);
  const std::string message = err ? err : "";
  sqlite3_free(err);
  sqlite3_close(db);
  INFO(message);
  REQUIRE(rc == SQLITE_OK);
}

std::string cell(const ResultsDb& db, const std::string& sql) {
  const auto r = db.query(sql);
  REQUIRE(r.rows.size() == 1);
  return r.rows[0][0].value_or("NULL");
}

}  // namespace

TEST_CASE("an empty file is migrated to the latest schema", "[db]") {
  test::TempFolder dir;
  const auto path = dir.file("empty.db");
  std::ofstream(path).close();  // zero bytes: SQLite's empty database
  REQUIRE(std::filesystem::file_size(path) == 0);

  const auto db = ResultsDb::open(path);
  CHECK(db.schema_version() == results_db::latest_schema_version());
  CHECK(results_db::latest_schema_version() >= 1);
  CHECK(db.path() == path);
  CHECK(cell(db, "PRAGMA user_version") == std::to_string(results_db::latest_schema_version()));
  CHECK(cell(db, "PRAGMA journal_mode") == "wal");
  CHECK(cell(db, "PRAGMA foreign_keys") == "1");
  for (const char* table :
       {"studies", "runs", "study_runs", "curve_columns", "curves", "responses", "packings", "artifacts"})
    CHECK(cell(db, std::string("SELECT count(*) FROM sqlite_master WHERE type = 'table' AND name = '") + table +
                       "'") == "1");
  CHECK(cell(db, "SELECT count(*) FROM sqlite_master WHERE type = 'view' AND name = 'runs_by_study'") == "1");
}

TEST_CASE("a missing file is created; reopening does not migrate again", "[db]") {
  test::TempFolder dir;
  const auto path = dir.file("new.db");
  {
    auto db = ResultsDb::open(path);
    db.upsert_study({"s", "oat", "text", "d.toml"});
  }
  const auto db = ResultsDb::open(path);
  CHECK(db.schema_version() == results_db::latest_schema_version());
  CHECK(db.find_study("s").has_value());
}

TEST_CASE("the status column only takes the five statuses", "[db]") {
  test::TempFolder dir;
  const auto path = dir.file("check.db");
  ResultsDb::open(path);
  sqlite3* db = nullptr;
  REQUIRE(sqlite3_open(path.c_str(), &db) == SQLITE_OK);
  const int rc = sqlite3_exec(db,
                              "INSERT INTO runs (key, status, seed, confining_pressure_kPa, created_at) "
                              "VALUES ('k', 'finished', 1, 100, 'now')",
                              nullptr, nullptr, nullptr);
  sqlite3_close(db);
  CHECK(rc == SQLITE_CONSTRAINT);
}

TEST_CASE("a schema newer than this program's is refused, naming the file", "[db]") {
  test::TempFolder dir;
  const auto path = dir.file("future.db");
  ResultsDb::open(path);
  raw_exec(path, "PRAGMA user_version = 999");
  CHECK_THROWS_WITH(ResultsDb::open(path), Contains(path) && Contains("newer"));
  CHECK_THROWS_WITH(ResultsDb::open(path, true), Contains(path) && Contains("newer"));
}

TEST_CASE("another program's database is refused, not migrated", "[db]") {
  test::TempFolder dir;
  const auto path = dir.file("foreign.db");
  raw_exec(path, "CREATE TABLE notes (text TEXT); INSERT INTO notes VALUES ('mine')");
  CHECK_THROWS_WITH(ResultsDb::open(path), Contains(path) && Contains("not a triaxcal database"));
  raw_exec(path, "SELECT count(*) FROM notes");  // still there, nothing added
  sqlite3* db = nullptr;
  REQUIRE(sqlite3_open(path.c_str(), &db) == SQLITE_OK);
  sqlite3_stmt* st = nullptr;
  REQUIRE(sqlite3_prepare_v2(db, "SELECT count(*) FROM sqlite_master", -1, &st, nullptr) == SQLITE_OK);
  REQUIRE(sqlite3_step(st) == SQLITE_ROW);
  CHECK(sqlite3_column_int(st, 0) == 1);
  sqlite3_finalize(st);
  sqlite3_close(db);
}

TEST_CASE("a file that is not SQLite is an error naming it", "[db]") {
  test::TempFolder dir;
  const auto path = dir.file("garbage.db");
  std::ofstream(path) << std::string(4096, 'x');
  CHECK_THROWS_WITH(ResultsDb::open(path), Contains(path));
  CHECK_THROWS_WITH(ResultsDb::open(path, true), Contains(path));
}

TEST_CASE("read-only open of a missing or empty file fails and creates nothing", "[db]") {
  test::TempFolder dir;
  const auto missing = dir.file("missing.db");
  CHECK_THROWS_WITH(ResultsDb::open(missing, true), Contains(missing));
  CHECK_FALSE(std::filesystem::exists(missing));

  const auto empty = dir.file("empty.db");
  std::ofstream(empty).close();
  CHECK_THROWS_WITH(ResultsDb::open(empty, true), Contains(empty) && Contains("not a triaxcal"));
  CHECK(std::filesystem::file_size(empty) == 0);
}

TEST_CASE("processes opening a new file at once migrate it once", "[db]") {
  test::TempFolder dir;
  const auto path = dir.file("race.db");
  std::vector<std::thread> openers;
  std::vector<int> versions(6, -1);
  for (std::size_t i = 0; i < versions.size(); ++i)
    openers.emplace_back([&, i] {
      try {
        versions[i] = ResultsDb::open(path).schema_version();
      } catch (...) {
        versions[i] = -2;
      }
    });
  for (auto& t : openers) t.join();
  for (const int v : versions) CHECK(v == results_db::latest_schema_version());
  const auto db = ResultsDb::open(path, true);
  CHECK(cell(db, "PRAGMA integrity_check") == "ok");
}
