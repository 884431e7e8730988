// The canned tables of `triaxcal query`: a study's runs, and its responses
// pivoted to one row per run with one column per factor and per response,
// the table a spreadsheet or a fit wants.
#include "results_db/tables.hpp"

#include <SQLiteCpp/Statement.h>
#include <algorithm>
#include <cmath>
#include <fmt/core.h>
#include <map>
#include <set>
#include <sqlite3.h>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "results_db/query.hpp"
#include "results_db/sql_util.hpp"

namespace triaxcal::results_db::detail {
namespace {

// The runs of a study in design order, then by pressure and seed.
constexpr const char* kStudyRunsSql =
    "SELECT s.point, r.key, r.status, r.seed, r.confining_pressure_kPa, s.parameters, r.wall_seconds, r.error "
    "FROM study_runs AS s JOIN runs AS r ON r.key = s.key WHERE s.study = ? "
    "ORDER BY s.point, r.confining_pressure_kPa, r.seed, r.key";

void require_study(SQLite::Database& db, const std::string& path, const std::string& study) {
  SQLite::Statement st(db, "SELECT 1 FROM studies WHERE name = ?");
  st.bind(1, study);
  if (st.executeStep()) return;
  std::vector<std::string> names;
  SQLite::Statement all(db, "SELECT name FROM studies ORDER BY name");
  while (all.executeStep()) names.push_back(all.getColumn(0).getString());
  std::string known = names.empty() ? "none stored yet" : "stored: ";
  for (std::size_t i = 0; i < names.size(); ++i) known += (i ? ", " : "") + names[i];
  throw std::runtime_error(fmt::format("results database {}: no study named '{}' ({})", path, study, known));
}

// Builds one row of cells with their kinds.
class RowBuilder {
 public:
  explicit RowBuilder(QueryResult& out) : row_(out.rows.emplace_back()), kinds_(out.kinds.emplace_back()) {}

  void column(const SQLite::Column& c) {
    switch (c.getType()) {
      case SQLITE_INTEGER: add(std::to_string(c.getInt64()), CellKind::integer); break;
      case SQLITE_FLOAT: real(c.getDouble()); break;
      case SQLITE_NULL: null(); break;
      default: add(c.getString(), CellKind::text); break;
    }
  }
  void seed(const SQLite::Column& c) { add(std::to_string(seed_from_sql(c.getInt64())), CellKind::integer); }
  void real(double v) {
    if (std::isnan(v)) {
      null();
    } else {
      add(format_real(v), CellKind::real);
    }
  }
  void json(const nlohmann::json& j) {
    if (j.is_null()) {
      null();
    } else if (j.is_number_integer()) {
      add(j.dump(), CellKind::integer);
    } else if (j.is_number()) {
      real(j.get<double>());
    } else if (j.is_string()) {
      add(j.get<std::string>(), CellKind::text);
    } else {
      add(j.dump(), CellKind::json);
    }
  }
  void add(std::string text, CellKind kind) {
    row_.emplace_back(std::move(text));
    kinds_.push_back(kind);
  }
  void null() {
    row_.emplace_back(std::nullopt);
    kinds_.push_back(CellKind::null);
  }

 private:
  std::vector<std::optional<std::string>>& row_;
  std::vector<CellKind>& kinds_;
};

}  // namespace

QueryResult runs_table(SQLite::Database& db, const std::string& path, const std::string& study) {
  require_study(db, path, study);
  QueryResult out;
  out.columns = {"point", "key", "status", "seed", "confining_pressure_kPa", "parameters", "wall_seconds", "error"};
  SQLite::Statement st(db, kStudyRunsSql);
  st.bind(1, study);
  while (st.executeStep()) {
    RowBuilder row(out);
    row.column(st.getColumn(0));
    row.column(st.getColumn(1));
    row.column(st.getColumn(2));
    row.seed(st.getColumn(3));
    row.column(st.getColumn(4));
    row.add(st.getColumn(5).getString(), CellKind::json);
    row.column(st.getColumn(6));
    row.column(st.getColumn(7));
  }
  return out;
}

QueryResult responses_table(SQLite::Database& db, const std::string& path, const std::string& study) {
  require_study(db, path, study);

  struct Run {
    std::int64_t point;
    std::string key, status;
    std::int64_t seed;
    double pressure;
    nlohmann::ordered_json parameters;
  };
  std::vector<Run> runs;
  std::vector<std::string> factors;  // in order of first appearance: the design's order
  SQLite::Statement st(db, kStudyRunsSql);
  st.bind(1, study);
  while (st.executeStep()) {
    Run run{st.getColumn(0).getInt64(), st.getColumn(1).getString(), st.getColumn(2).getString(),
            st.getColumn(3).getInt64(), st.getColumn(4).getDouble(),
            nlohmann::ordered_json::parse(st.getColumn(5).getString())};
    for (const auto& [name, value] : run.parameters.items())
      if (std::find(factors.begin(), factors.end(), name) == factors.end()) factors.push_back(name);
    runs.push_back(std::move(run));
  }

  std::map<std::string, std::map<std::string, double>> values;  // key -> name -> value
  std::set<std::string> names;
  SQLite::Statement rs(db,
                       "SELECT x.key, x.name, x.value FROM responses AS x JOIN study_runs AS s ON s.key = x.key "
                       "WHERE s.study = ?");
  rs.bind(1, study);
  while (rs.executeStep()) {
    const std::string name = rs.getColumn(1).getString();
    values[rs.getColumn(0).getString()][name] = real_or_nan(rs.getColumn(2));
    names.insert(name);
  }

  QueryResult out;
  out.columns = {"point", "key", "status", "seed", "confining_pressure_kPa"};
  out.columns.insert(out.columns.end(), factors.begin(), factors.end());
  out.columns.insert(out.columns.end(), names.begin(), names.end());
  for (const auto& run : runs) {
    RowBuilder row(out);
    row.add(std::to_string(run.point), CellKind::integer);
    row.add(run.key, CellKind::text);
    row.add(run.status, CellKind::text);
    row.add(std::to_string(seed_from_sql(run.seed)), CellKind::integer);
    row.real(run.pressure);
    for (const auto& f : factors) {
      const auto it = run.parameters.find(f);
      if (it == run.parameters.end()) {
        row.null();
      } else {
        row.json(*it);
      }
    }
    const auto v = values.find(run.key);
    for (const auto& name : names) {
      if (v == values.end() || !v->second.count(name)) {
        row.null();
      } else {
        row.real(v->second.at(name));
      }
    }
  }
  return out;
}

}  // namespace triaxcal::results_db::detail
