#pragma once
// Read-only queries (query.cpp). Internal to results_db/.
#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Statement.h>
#include <string>

#include "results_db/results_db.hpp"

namespace triaxcal::results_db::detail {

// Shortest text that reads back to the same double ("0.1", "1e-05", "inf").
std::string format_real(double v);

// Steps `st` to the end and returns its columns and cells.
QueryResult collect(SQLite::Statement& st);

// Checks and runs one statement a user typed. Throws QueryRefused for a
// statement that writes or changes the connection, or for more than one
// statement; std::runtime_error for SQL that does not compile or fails.
QueryResult read_only_query(SQLite::Database& db, const std::string& sql);

}  // namespace triaxcal::results_db::detail
