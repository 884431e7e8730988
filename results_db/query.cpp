// Read-only queries: what `triaxcal query "SELECT ..."` runs.
//
// A statement passes three checks before it runs, because no single one
// catches everything: sqlite3_stmt_readonly says whether it writes the
// database file, but calls ATTACH, BEGIN, REINDEX and `PRAGMA x = y`
// read-only; an authorizer, which sees each action while the statement
// compiles (a PRAGMA's name and value included), refuses those and allows
// only the PRAGMAs that read; and the first keyword must start a query.
#include "results_db/query.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <fmt/core.h>
#include <memory>
#include <sqlite3.h>
#include <string_view>

namespace triaxcal::results_db::detail {
namespace {

// PRAGMAs that only read. The first list takes an argument (a table or
// index name, a row limit); the second must have none (with a value they
// set something).
constexpr std::array<std::string_view, 10> kReadPragmasWithArgument = {
    "table_info", "table_xinfo", "table_list", "index_info", "index_xinfo",
    "index_list", "foreign_key_list", "foreign_key_check", "integrity_check", "quick_check"};
constexpr std::array<std::string_view, 20> kReadPragmasBare = {
    "database_list", "collation_list", "function_list", "module_list", "pragma_list",
    "compile_options", "user_version", "schema_version", "application_id", "data_version",
    "journal_mode", "page_count", "page_size", "freelist_count", "encoding",
    "foreign_keys", "synchronous", "busy_timeout", "auto_vacuum", "cache_size"};

constexpr std::array<std::string_view, 5> kQueryKeywords = {"SELECT", "WITH", "VALUES", "EXPLAIN", "PRAGMA"};

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return std::tolower(c); });
  return out;
}

template <std::size_t N>
bool contains(const std::array<std::string_view, N>& list, const std::string& name) {
  return std::find(list.begin(), list.end(), name) != list.end();
}

// Why the authorizer refused the statement being compiled (empty: it did not).
struct Refusal {
  std::string why;
  bool read_pragma = false;  // the statement is a PRAGMA of the lists above
};

std::string pragma_refusal(const char* name, const char* value) {
  const std::string n = lower(name ? name : "");
  if (contains(kReadPragmasWithArgument, n)) return {};
  if (value == nullptr && contains(kReadPragmasBare, n)) return {};
  if (value != nullptr)
    return fmt::format("PRAGMA {} = {} would change the database or the connection (query only reads)", n, value);
  return fmt::format("PRAGMA {} is not among the PRAGMAs that only read (query only reads)", n);
}

// Writes to tables (INSERT, UPDATE, DELETE, DDL) are left to
// sqlite3_stmt_readonly: the authorizer also sees SQLite's own bookkeeping
// (a table-valued function such as json_each reports an UPDATE of
// sqlite_master), so it cannot tell a user's write from it. It refuses
// what sqlite3_stmt_readonly lets through.
int authorize(void* data, int action, const char* a, const char* b, const char* /*schema*/,
              const char* /*trigger*/) {
  auto& refusal = *static_cast<Refusal*>(data);
  std::string why;
  switch (action) {
    case SQLITE_PRAGMA:
      why = pragma_refusal(a, b);
      if (why.empty()) {
        refusal.read_pragma = true;
        return SQLITE_OK;
      }
      break;
    case SQLITE_ATTACH:
    case SQLITE_DETACH:
      why = "ATTACH and DETACH change the connection (query only reads)";
      break;
    case SQLITE_TRANSACTION:
    case SQLITE_SAVEPOINT:
      why = "a query needs no transaction (query only reads)";
      break;
    case SQLITE_REINDEX:
    case SQLITE_ANALYZE:
      why = "it would write to the database (query only reads)";
      break;
    default:
      return SQLITE_OK;
  }
  if (refusal.why.empty()) refusal.why = why;
  return SQLITE_DENY;
}

// Sets the authorizer for the life of the guard.
class AuthorizerGuard {
 public:
  AuthorizerGuard(sqlite3* db, Refusal& refusal) : db_(db) { sqlite3_set_authorizer(db_, authorize, &refusal); }
  ~AuthorizerGuard() { sqlite3_set_authorizer(db_, nullptr, nullptr); }
  AuthorizerGuard(const AuthorizerGuard&) = delete;
  AuthorizerGuard& operator=(const AuthorizerGuard&) = delete;

 private:
  sqlite3* db_;
};

struct Finalize {
  void operator()(sqlite3_stmt* s) const { sqlite3_finalize(s); }
};
using StmtPtr = std::unique_ptr<sqlite3_stmt, Finalize>;

// The statement's first keyword, upper case, after blanks and comments.
std::string first_keyword(std::string_view sql) {
  std::size_t i = 0;
  while (i < sql.size()) {
    if (std::isspace(static_cast<unsigned char>(sql[i]))) {
      ++i;
    } else if (sql.substr(i, 2) == "--") {
      i = sql.find('\n', i);
      if (i == std::string_view::npos) return {};
    } else if (sql.substr(i, 2) == "/*") {
      i = sql.find("*/", i + 2);
      if (i == std::string_view::npos) return {};
      i += 2;
    } else {
      break;
    }
  }
  std::string word;
  while (i < sql.size() && std::isalpha(static_cast<unsigned char>(sql[i])))
    word += static_cast<char>(std::toupper(static_cast<unsigned char>(sql[i++])));
  return word;
}

// The statement on one line, shortened, for an error message.
std::string excerpt(std::string_view sql) {
  std::string out;
  bool blank = false;
  for (const char c : sql) {
    if (std::isspace(static_cast<unsigned char>(c))) {
      blank = !out.empty();
      continue;
    }
    if (blank) out += ' ';
    blank = false;
    out += c;
  }
  constexpr std::size_t kMax = 72;
  if (out.size() > kMax) out = out.substr(0, kMax) + "...";
  return out;
}

QueryRefused refused(std::string_view sql, const std::string& why) {
  return QueryRefused(fmt::format("query refused \"{}\": {}", excerpt(sql), why));
}

}  // namespace

std::string format_real(double v) { return fmt::format("{}", v); }

QueryResult collect(SQLite::Statement& st) {
  QueryResult out;
  const int n = st.getColumnCount();
  for (int c = 0; c < n; ++c) out.columns.emplace_back(st.getColumnName(c));
  while (st.executeStep()) {
    auto& row = out.rows.emplace_back();
    auto& kinds = out.kinds.emplace_back();
    row.reserve(static_cast<std::size_t>(n));
    kinds.reserve(static_cast<std::size_t>(n));
    for (int c = 0; c < n; ++c) {
      const auto col = st.getColumn(c);
      switch (col.getType()) {
        case SQLITE_INTEGER:
          row.emplace_back(std::to_string(col.getInt64()));
          kinds.push_back(CellKind::integer);
          break;
        case SQLITE_FLOAT:
          row.emplace_back(format_real(col.getDouble()));
          kinds.push_back(CellKind::real);
          break;
        case SQLITE_TEXT:
          row.emplace_back(col.getString());
          kinds.push_back(CellKind::text);
          break;
        case SQLITE_BLOB:
          row.emplace_back(fmt::format("<blob, {} bytes>", col.getBytes()));
          kinds.push_back(CellKind::blob);
          break;
        default:
          row.emplace_back(std::nullopt);
          kinds.push_back(CellKind::null);
          break;
      }
    }
  }
  return out;
}

QueryResult read_only_query(SQLite::Database& db, const std::string& sql) {
  sqlite3* h = db.getHandle();
  std::vector<std::string> statements;
  {
    Refusal refusal;
    const AuthorizerGuard guard(h, refusal);
    const char* p = sql.data();
    const char* const end = sql.data() + sql.size();
    while (p < end) {
      sqlite3_stmt* raw = nullptr;
      const char* tail = nullptr;
      refusal = Refusal{};
      const int rc = sqlite3_prepare_v2(h, p, static_cast<int>(end - p), &raw, &tail);
      const StmtPtr stmt(raw);
      const std::string_view rest(p, static_cast<std::size_t>(end - p));
      if (rc != SQLITE_OK) {
        if (!refusal.why.empty()) throw refused(rest, refusal.why);
        if (!statements.empty()) throw refused(sql, "one statement at a time");
        throw std::runtime_error(fmt::format("query \"{}\": {}", excerpt(rest), sqlite3_errmsg(h)));
      }
      const std::string_view text(p, static_cast<std::size_t>(tail - p));
      if (!stmt) break;  // only blanks or comments were left
      // SQLite calls `PRAGMA journal_mode` (no value) a write, as it could
      // change the mode; a PRAGMA of the read lists only reads.
      if (sqlite3_stmt_readonly(stmt.get()) == 0 && !refusal.read_pragma)
        throw refused(text, "it would write to the database (query only reads)");
      const std::string keyword = first_keyword(text);
      if (!contains(kQueryKeywords, keyword))
        throw refused(text, fmt::format("{} is not a query (SELECT, WITH, VALUES, EXPLAIN or PRAGMA)",
                                        keyword.empty() ? "this" : keyword));
      statements.emplace_back(sqlite3_sql(stmt.get()));
      p = tail;
    }
  }
  if (statements.empty()) throw std::runtime_error("query: no SQL statement given");
  if (statements.size() > 1) throw refused(sql, "one statement at a time");
  try {
    SQLite::Statement st(db, statements.front());
    return collect(st);
  } catch (const SQLite::Exception& e) {
    throw std::runtime_error(fmt::format("query \"{}\": {}", excerpt(statements.front()), e.what()));
  }
}

}  // namespace triaxcal::results_db::detail
