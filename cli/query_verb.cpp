// `triaxcal query [--db FILE] "SELECT ..."`, `--runs STUDY`, `--responses
// STUDY`: read the results database (docs/design.md sections 7 and 8) without
// ever writing it. The SQL lives in results_db/; this file only formats.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fmt/core.h>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "cli/exit_status.hpp"
#include "cli/verbs.hpp"
#include "reports/csv.hpp"
#include "results_db/results_db.hpp"
#include "study/json_number.hpp"

namespace triaxcal::cli {
namespace {

using results_db::CellKind;
using results_db::QueryResult;

struct QueryOptions {
  std::string db = "results.db";
  std::string sql;
  std::string runs_study;
  std::string responses_study;
  std::string format = "table";
};

bool is_number(CellKind k) { return k == CellKind::integer || k == CellKind::real; }

// Characters on a terminal, counting a UTF-8 sequence once.
std::size_t display_width(const std::string& s) {
  std::size_t n = 0;
  for (const unsigned char c : s) n += (c & 0xC0) != 0x80;
  return n;
}

// One line per row: a multi-line cell (a spec's text) shows its breaks as \n.
std::string one_line(const std::string& s) {
  std::string out;
  for (const char c : s) {
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\r' || c == '\t') {
      out += ' ';
    } else {
      out += c;
    }
  }
  return out;
}

void print_table(const QueryResult& r) {
  const std::size_t n = r.columns.size();
  std::vector<std::vector<std::string>> cells(r.rows.size(), std::vector<std::string>(n));
  std::vector<std::size_t> width(n);
  std::vector<bool> numeric(n, true);  // right-aligned when every value is a number
  for (std::size_t c = 0; c < n; ++c) width[c] = display_width(r.columns[c]);
  for (std::size_t i = 0; i < r.rows.size(); ++i)
    for (std::size_t c = 0; c < n; ++c) {
      cells[i][c] = one_line(r.rows[i][c].value_or(""));
      width[c] = std::max(width[c], display_width(cells[i][c]));
      if (r.kinds[i][c] != CellKind::null && !is_number(r.kinds[i][c])) numeric[c] = false;
    }
  const auto line = [&](const std::vector<std::string>& row) {
    std::string out;
    for (std::size_t c = 0; c < n; ++c) {
      const std::string pad(width[c] - display_width(row[c]), ' ');
      if (c) out += "  ";
      const bool right = numeric[c] && !r.rows.empty();
      out += right ? pad + row[c] : (c + 1 < n ? row[c] + pad : row[c]);
    }
    out.erase(out.find_last_not_of(' ') + 1);
    fmt::print("{}\n", out);
  };
  line(r.columns);
  std::vector<std::string> rule(n);
  for (std::size_t c = 0; c < n; ++c) rule[c] = std::string(width[c], '-');
  line(rule);
  for (const auto& row : cells) line(row);
}

void print_csv(const QueryResult& r) {
  fmt::print("{}\n", reports::csv_row(r.columns));
  for (const auto& row : r.rows) {
    std::vector<std::string> cells;
    for (const auto& cell : row) cells.push_back(cell.value_or(""));
    fmt::print("{}\n", reports::csv_row(cells));
  }
}

nlohmann::ordered_json json_cell(const std::optional<std::string>& text, CellKind kind) {
  if (!text) return nullptr;
  switch (kind) {
    case CellKind::integer: return std::stoll(*text);
    case CellKind::real: return study::number_or_null<nlohmann::ordered_json>(std::strtod(text->c_str(), nullptr));
    case CellKind::json: {
      auto j = nlohmann::ordered_json::parse(*text, nullptr, false);
      return j.is_discarded() ? nlohmann::ordered_json(*text) : j;
    }
    case CellKind::null: return nullptr;
    default: return *text;
  }
}

void print_json(const QueryResult& r) {
  auto out = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < r.rows.size(); ++i) {
    auto obj = nlohmann::ordered_json::object();
    for (std::size_t c = 0; c < r.columns.size(); ++c) obj[r.columns[c]] = json_cell(r.rows[i][c], r.kinds[i][c]);
    out.push_back(std::move(obj));
  }
  fmt::print("{}\n", out.dump(2));
}

void run_query(const QueryOptions& opt) {
  const int given = !opt.sql.empty() + !opt.runs_study.empty() + !opt.responses_study.empty();
  if (given != 1)
    throw ExitWith(kExitInputError, "error: query takes one of: an SQL statement, --runs STUDY, --responses STUDY");
  // A reader must not create a database where there was none.
  if (!std::filesystem::is_regular_file(opt.db))
    throw ExitWith(kExitInputError,
                   fmt::format("error: {}: no results database there (run a study first, or name one with --db)",
                               opt.db));
  QueryResult result;
  try {
    const auto db = results_db::ResultsDb::open(opt.db, /*read_only=*/true);
    if (!opt.runs_study.empty()) {
      result = db.runs_table(opt.runs_study);
    } else if (!opt.responses_study.empty()) {
      result = db.responses_table(opt.responses_study);
    } else {
      result = db.query(opt.sql);
    }
  } catch (const std::runtime_error& e) {
    throw ExitWith(kExitInputError, std::string("error: ") + e.what());
  }
  if (opt.format == "csv") {
    print_csv(result);
  } else if (opt.format == "json") {
    print_json(result);
  } else {
    print_table(result);
  }
}

}  // namespace

void add_query_verb(CLI::App& app) {
  auto opt = std::make_shared<QueryOptions>();
  auto* verb = app.add_subcommand("query", "read the results database (read-only SQL, or a study's runs or responses)");
  verb->add_option("sql", opt->sql,
                   "one read-only SQL statement, e.g. \"SELECT status, count(*) FROM runs GROUP BY status\"")
      ->type_name("SQL");
  verb->add_option("--db", opt->db, "results database (default results.db in the current folder)")
      ->type_name("FILE");
  verb->add_option("--runs", opt->runs_study, "the runs of STUDY: key, status, seed, pressure, parameters, time, error")
      ->type_name("STUDY");
  verb->add_option("--responses", opt->responses_study,
                   "one row per run of STUDY: its design point and each response as a column")
      ->type_name("STUDY");
  verb->add_option("--format", opt->format, "table (aligned, for a terminal), csv (with a header) or json")
      ->check(CLI::IsMember({"table", "csv", "json"}));
  verb->callback([opt] { run_query(*opt); });
}

}  // namespace triaxcal::cli
