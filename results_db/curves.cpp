// A run's curve: one row per sample, the four recording columns as reals,
// the others as the JSON object `extra` (why: schema.cpp).
#include "results_db/curves.hpp"

#include <SQLiteCpp/Statement.h>
#include <array>
#include <cmath>
#include <fmt/core.h>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>

#include "results_db/sql_util.hpp"

namespace triaxcal::results_db::detail {
namespace {

// The columns of a recording (docs/design.md section 6), in the order of the
// curves table.
constexpr std::array<const char*, 4> kRealColumns = {"axial_strain", "deviator_stress_kPa", "volumetric_strain",
                                                     "radial_strain"};

int real_column_of(const std::string& name) {
  for (std::size_t i = 0; i < kRealColumns.size(); ++i)
    if (name == kRealColumns[i]) return static_cast<int>(i);
  return -1;
}

// JSON has neither NaN nor infinities: NaN is null (as in the real
// columns), an infinity the string "Infinity" or "-Infinity".
nlohmann::ordered_json to_json(double v) {
  if (std::isnan(v)) return nullptr;
  if (std::isinf(v)) return v > 0 ? "Infinity" : "-Infinity";
  return v;
}

double from_json(const nlohmann::json& j) {
  if (j.is_number()) return j.get<double>();
  if (j.is_string()) {
    const auto& s = j.get_ref<const std::string&>();
    if (s == "Infinity") return std::numeric_limits<double>::infinity();
    if (s == "-Infinity") return -std::numeric_limits<double>::infinity();
  }
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

void check_curve(const CurveData& curve, const std::string& key) {
  if (curve.columns.size() != curve.values.size())
    throw std::invalid_argument(fmt::format("curve of run {}: {} column names for {} columns of values", key,
                                            curve.columns.size(), curve.values.size()));
  std::set<std::string> seen;
  for (std::size_t c = 0; c < curve.columns.size(); ++c) {
    const auto& name = curve.columns[c];
    if (name.empty()) throw std::invalid_argument(fmt::format("curve of run {}: column {} has no name", key, c));
    if (!seen.insert(name).second)
      throw std::invalid_argument(fmt::format("curve of run {}: column {} appears twice", key, name));
    if (curve.values[c].size() != curve.values.front().size())
      throw std::invalid_argument(fmt::format("curve of run {}: column {} has {} values, column {} has {}", key,
                                              name, curve.values[c].size(), curve.columns.front(),
                                              curve.values.front().size()));
  }
}

void write_curve(SQLite::Database& db, const std::string& key, const CurveData& curve) {
  check_curve(curve, key);
  for (const char* table : {"curves", "curve_columns"}) {
    SQLite::Statement del(db, fmt::format("DELETE FROM {} WHERE key = ?", table));
    del.bind(1, key);
    del.exec();
  }

  SQLite::Statement col(db, "INSERT INTO curve_columns (key, position, name) VALUES (?, ?, ?)");
  std::array<int, kRealColumns.size()> real_source{};  // curve column of each real column, -1 if absent
  real_source.fill(-1);
  std::vector<std::size_t> extra_source;
  for (std::size_t c = 0; c < curve.columns.size(); ++c) {
    col.bind(1, key);
    col.bind(2, static_cast<std::int64_t>(c));
    col.bind(3, curve.columns[c]);
    col.exec();
    col.reset();
    const int r = real_column_of(curve.columns[c]);
    if (r >= 0) {
      real_source[static_cast<std::size_t>(r)] = static_cast<int>(c);
    } else {
      extra_source.push_back(c);
    }
  }

  const std::size_t rows = curve.values.empty() ? 0 : curve.values.front().size();
  SQLite::Statement row(db,
                        "INSERT INTO curves (key, sample, axial_strain, deviator_stress_kPa, volumetric_strain, "
                        "radial_strain, extra) VALUES (?, ?, ?, ?, ?, ?, ?)");
  for (std::size_t i = 0; i < rows; ++i) {
    row.bind(1, key);
    row.bind(2, static_cast<std::int64_t>(i));
    for (std::size_t r = 0; r < kRealColumns.size(); ++r) {
      const int source = real_source[r];
      const int index = static_cast<int>(r) + 3;
      if (source < 0) {
        row.bind(index);
      } else {
        bind_real(row, index, curve.values[static_cast<std::size_t>(source)][i]);
      }
    }
    if (extra_source.empty()) {
      row.bind(7);
    } else {
      nlohmann::ordered_json extra = nlohmann::ordered_json::object();
      for (const std::size_t c : extra_source) extra[curve.columns[c]] = to_json(curve.values[c][i]);
      row.bind(7, extra.dump());
    }
    row.exec();
    row.reset();
  }
}

std::optional<CurveData> read_curve(SQLite::Database& db, const std::string& key) {
  CurveData curve;
  SQLite::Statement cols(db, "SELECT name FROM curve_columns WHERE key = ? ORDER BY position");
  cols.bind(1, key);
  while (cols.executeStep()) curve.columns.push_back(cols.getColumn(0).getString());
  if (curve.columns.empty()) return std::nullopt;
  curve.values.resize(curve.columns.size());

  std::vector<int> real_index(curve.columns.size());
  for (std::size_t c = 0; c < curve.columns.size(); ++c) real_index[c] = real_column_of(curve.columns[c]);

  SQLite::Statement rows(db,
                         "SELECT sample, axial_strain, deviator_stress_kPa, volumetric_strain, radial_strain, extra "
                         "FROM curves WHERE key = ? ORDER BY sample");
  rows.bind(1, key);
  std::int64_t expected = 0;
  while (rows.executeStep()) {
    if (rows.getColumn(0).getInt64() != expected++)
      throw std::runtime_error(fmt::format("curve of run {}: sample {} is missing", key, expected - 1));
    nlohmann::json extra;
    if (!rows.getColumn(5).isNull()) extra = nlohmann::json::parse(rows.getColumn(5).getString());
    for (std::size_t c = 0; c < curve.columns.size(); ++c) {
      double v = std::numeric_limits<double>::quiet_NaN();
      if (real_index[c] >= 0) {
        v = real_or_nan(rows.getColumn(real_index[c] + 1));
      } else if (extra.is_object()) {
        const auto it = extra.find(curve.columns[c]);
        if (it != extra.end()) v = from_json(*it);
      }
      curve.values[c].push_back(v);
    }
  }
  return curve;
}

}  // namespace triaxcal::results_db::detail
