#pragma once
// The canned tables of `triaxcal query --runs / --responses` (tables.cpp).
// Internal to results_db/.
#include <SQLiteCpp/Database.h>
#include <string>

#include "results_db/results_db.hpp"

namespace triaxcal::results_db::detail {

QueryResult runs_table(SQLite::Database& db, const std::string& path, const std::string& study);
QueryResult responses_table(SQLite::Database& db, const std::string& path, const std::string& study);

}  // namespace triaxcal::results_db::detail
