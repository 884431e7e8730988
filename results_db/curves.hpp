#pragma once
// Writing and reading a run's curve (curves.cpp; layout in schema.cpp).
// Internal to results_db/; callers hold the transaction.
#include <SQLiteCpp/Database.h>
#include <optional>
#include <string>

#include "results_db/results_db.hpp"

namespace triaxcal::results_db::detail {

// Throws std::invalid_argument for columns of unequal length, an empty or
// duplicate name, or more names than value vectors (or fewer).
void check_curve(const CurveData& curve, const std::string& key);

// Replaces the stored curve of `key` with `curve`.
void write_curve(SQLite::Database& db, const std::string& key, const CurveData& curve);

// nullopt when no curve is stored for `key`.
std::optional<CurveData> read_curve(SQLite::Database& db, const std::string& key);

}  // namespace triaxcal::results_db::detail
