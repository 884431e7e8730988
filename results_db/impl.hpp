#pragma once
// The state behind a ResultsDb and its transaction helpers. Internal to
// results_db/ (shared by results_db.cpp and cache_and_artifacts.cpp).
#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Statement.h>
#include <SQLiteCpp/Transaction.h>
#include <fmt/core.h>
#include <stdexcept>
#include <string>

#include "results_db/results_db.hpp"

namespace triaxcal::results_db {

// How long a connection waits for another's write lock before giving up.
// Writes are short (one run's rows), so a wait this long means a stuck
// process, not contention.
inline constexpr int kBusyTimeoutMs = 30'000;

struct ResultsDb::Impl {
  Impl(const std::string& p, bool ro)
      : path(p),
        read_only(ro),
        db(p, ro ? SQLite::OPEN_READONLY : (SQLite::OPEN_READWRITE | SQLite::OPEN_CREATE), kBusyTimeoutMs) {}

  std::string path;
  bool read_only;
  mutable SQLite::Database db;
  int version = 0;

  [[noreturn]] void fail(const char* what, const std::exception& e) const {
    throw std::runtime_error(fmt::format("results database {}: {}: {}", path, what, e.what()));
  }

  // Runs `f` in one IMMEDIATE transaction (the write lock taken at BEGIN,
  // so two writers queue on the busy timeout instead of one failing on a
  // lock upgrade). Nothing of `f` is stored unless it returns.
  template <class F>
  void write(const char* what, F&& f) {
    if (read_only)
      throw std::runtime_error(fmt::format("results database {}: {}: the database is open read-only", path, what));
    try {
      SQLite::Transaction tx(db, SQLite::TransactionBehavior::IMMEDIATE);
      f();
      tx.commit();
    } catch (const SQLite::Exception& e) {
      fail(what, e);
    }
  }

  template <class F>
  auto read(const char* what, F&& f) const {
    try {
      return f();
    } catch (const SQLite::Exception& e) {
      fail(what, e);
    }
  }

  // The status of a run, or throws naming the key.
  RunStatus status_of(const char* what, const std::string& key) const {
    SQLite::Statement st(db, "SELECT status FROM runs WHERE key = ?");
    st.bind(1, key);
    if (!st.executeStep())
      throw std::runtime_error(fmt::format("results database {}: {}: no run with key {}", path, what, key));
    return run_status_from_string(st.getColumn(0).getString());
  }
};

}  // namespace triaxcal::results_db
