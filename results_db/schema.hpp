#pragma once
// The schema of the results database as a list of forward migrations
// (schema.cpp). Internal to results_db/.
#include <SQLiteCpp/Database.h>
#include <string>

namespace triaxcal::results_db::detail {

// PRAGMA application_id of a triaxcal database ("TRXC"), so that opening
// another program's SQLite file is refused instead of migrated.
inline constexpr int kApplicationId = 0x54525843;

// The schema version of `db` (PRAGMA user_version).
int user_version(SQLite::Database& db);

// Applies every migration newer than the file's version, each in its own
// IMMEDIATE transaction that re-reads the version first (two processes
// opening a new file at once migrate it once). Throws std::runtime_error
// naming `path` for a newer schema or a file that is not ours.
void migrate(SQLite::Database& db, const std::string& path);

// Checks without writing that `db` is a triaxcal database at the latest
// version (a read-only open cannot migrate). Throws naming `path`.
void check_current(SQLite::Database& db, const std::string& path);

}  // namespace triaxcal::results_db::detail
