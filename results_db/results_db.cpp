// The results database: opening, studies, runs and their results. The
// schema and its migrations are in schema.cpp, curves in curves.cpp,
// read-only queries in query.cpp, the packing cache and artifacts in
// cache_and_artifacts.cpp.
#include "results_db/results_db.hpp"

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Statement.h>
#include <chrono>
#include <ctime>
#include <fmt/core.h>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "results_db/curves.hpp"
#include "results_db/impl.hpp"
#include "results_db/query.hpp"
#include "results_db/schema.hpp"
#include "results_db/sql_util.hpp"
#include "results_db/tables.hpp"

namespace triaxcal::results_db {

using detail::bind_real;
using detail::real_or_zero;
using detail::text_or_empty;

namespace {

constexpr const char* kInterruptedReason = "process ended while the run was in flight";

// The columns of a RunRecord, in the order run_from_row reads them; the
// parameters come from `params` (runs.parameters or a study's view).
std::string run_select(const std::string& params) {
  return "r.key, r.status, " + params +
         ", r.seed, r.confining_pressure_kPa, r.spec_text, r.engine_version, r.host, r.error, "
         "r.wall_seconds, r.particle_steps, r.particles, r.started_at, r.finished_at";
}

RunRecord run_from_row(SQLite::Statement& st) {
  RunRecord r;
  r.key = st.getColumn(0).getString();
  r.status = run_status_from_string(st.getColumn(1).getString());
  r.parameters_json = st.getColumn(2).getString();
  r.seed = detail::seed_from_sql(st.getColumn(3).getInt64());
  r.confining_pressure_kPa = st.getColumn(4).getDouble();
  r.spec_text = text_or_empty(st.getColumn(5));
  r.engine_version = text_or_empty(st.getColumn(6));
  r.host = text_or_empty(st.getColumn(7));
  r.error = text_or_empty(st.getColumn(8));
  r.wall_seconds = real_or_zero(st.getColumn(9));
  r.particle_steps = real_or_zero(st.getColumn(10));
  r.particles = st.getColumn(11).isNull() ? 0 : st.getColumn(11).getInt64();
  r.started_at = text_or_empty(st.getColumn(12));
  r.finished_at = text_or_empty(st.getColumn(13));
  return r;
}

// A design point as JSON object text ("{}" for none); throws for anything else.
std::string parameters_object(const std::string& key, const std::string& json) {
  if (json.empty()) return "{}";
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(json);
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(fmt::format("parameters of run {} are not JSON: {}", key, e.what()));
  }
  if (!j.is_object())
    throw std::invalid_argument(fmt::format("parameters of run {} are not a JSON object: {}", key, json));
  return json;
}

}  // namespace

std::string to_string(RunStatus s) {
  switch (s) {
    case RunStatus::pending: return "pending";
    case RunStatus::running: return "running";
    case RunStatus::done: return "done";
    case RunStatus::failed: return "failed";
    case RunStatus::interrupted: return "interrupted";
  }
  throw std::invalid_argument("unknown run status");
}

RunStatus run_status_from_string(const std::string& s) {
  for (const auto st : {RunStatus::pending, RunStatus::running, RunStatus::done, RunStatus::failed,
                        RunStatus::interrupted})
    if (to_string(st) == s) return st;
  throw std::invalid_argument(fmt::format("unknown run status '{}'", s));
}

std::string utc_now() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}


ResultsDb::ResultsDb(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ResultsDb::~ResultsDb() = default;
ResultsDb::ResultsDb(ResultsDb&&) noexcept = default;
ResultsDb& ResultsDb::operator=(ResultsDb&&) noexcept = default;

ResultsDb ResultsDb::open(const std::string& path, bool read_only) {
  std::unique_ptr<Impl> impl;
  try {
    impl = std::make_unique<Impl>(path, read_only);
    auto& db = impl->db;
    db.exec("PRAGMA foreign_keys = ON");
    if (read_only) {
      detail::check_current(db, path);
    } else {
      // WAL: readers never block the writer nor the writer them; with
      // synchronous=NORMAL a commit survives a process crash (kill -9) and
      // only a power loss can take back the last commits, never corrupt.
      db.exec("PRAGMA journal_mode = WAL");
      db.exec("PRAGMA synchronous = NORMAL");
      detail::migrate(db, path);
    }
    impl->version = detail::user_version(db);
  } catch (const SQLite::Exception& e) {
    throw std::runtime_error(fmt::format("results database {}: {}", path, e.what()));
  }
  return ResultsDb(std::move(impl));
}

int ResultsDb::schema_version() const { return impl_->version; }
const std::string& ResultsDb::path() const { return impl_->path; }

void ResultsDb::upsert_study(const StudyRecord& s) {
  impl_->write("upsert_study", [&] {
    SQLite::Statement st(impl_->db,
                         "INSERT INTO studies (name, kind, design_text, design_path, created_at, updated_at) "
                         "VALUES (?1, ?2, ?3, ?4, ?5, ?5) ON CONFLICT (name) DO UPDATE SET kind = excluded.kind, "
                         "design_text = excluded.design_text, design_path = excluded.design_path, "
                         "updated_at = excluded.updated_at");
    st.bind(1, s.name);
    st.bind(2, s.kind);
    st.bind(3, s.design_text);
    st.bind(4, s.design_path);
    st.bind(5, utc_now());
    st.exec();
  });
}

std::optional<StudyRecord> ResultsDb::find_study(const std::string& name) const {
  return impl_->read("find_study", [&]() -> std::optional<StudyRecord> {
    SQLite::Statement st(impl_->db, "SELECT name, kind, design_text, design_path FROM studies WHERE name = ?");
    st.bind(1, name);
    if (!st.executeStep()) return std::nullopt;
    return StudyRecord{st.getColumn(0).getString(), st.getColumn(1).getString(), st.getColumn(2).getString(),
                       st.getColumn(3).getString()};
  });
}

std::vector<StudyRecord> ResultsDb::studies() const {
  return impl_->read("studies", [&] {
    std::vector<StudyRecord> out;
    SQLite::Statement st(impl_->db, "SELECT name, kind, design_text, design_path FROM studies ORDER BY name");
    while (st.executeStep())
      out.push_back({st.getColumn(0).getString(), st.getColumn(1).getString(), st.getColumn(2).getString(),
                     st.getColumn(3).getString()});
    return out;
  });
}

void ResultsDb::attach_run(const std::string& study, int point, const RunRecord& run) {
  const std::string params = parameters_object(run.key, run.parameters_json);
  impl_->write("attach_run", [&] {
    auto& db = impl_->db;
    SQLite::Statement has(db, "SELECT 1 FROM studies WHERE name = ?");
    has.bind(1, study);
    if (!has.executeStep())
      throw std::runtime_error(fmt::format("results database {}: attach_run: no study named '{}' (store it first)",
                                           impl_->path, study));
    // A new run is pending; a known one keeps everything but learns the
    // study's factor values (json_patch merges the objects).
    SQLite::Statement ins(db,
                          "INSERT INTO runs (key, status, parameters, seed, confining_pressure_kPa, spec_text, "
                          "engine_version, host, created_at) VALUES (?, 'pending', ?, ?, ?, ?, ?, NULLIF(?, ''), ?) "
                          "ON CONFLICT (key) DO UPDATE SET parameters = json_patch(runs.parameters, excluded.parameters)");
    ins.bind(1, run.key);
    ins.bind(2, params);
    ins.bind(3, detail::seed_to_sql(run.seed));
    ins.bind(4, run.confining_pressure_kPa);
    ins.bind(5, run.spec_text);
    ins.bind(6, run.engine_version);
    ins.bind(7, run.host);
    ins.bind(8, utc_now());
    ins.exec();
    SQLite::Statement link(db,
                           "INSERT INTO study_runs (study, key, point, parameters) VALUES (?, ?, ?, ?) "
                           "ON CONFLICT (study, key) DO UPDATE SET point = excluded.point, "
                           "parameters = excluded.parameters");
    link.bind(1, study);
    link.bind(2, run.key);
    link.bind(3, point);
    link.bind(4, params);
    link.exec();
  });
}

std::optional<RunRecord> ResultsDb::find_run(const std::string& key) const {
  return impl_->read("find_run", [&]() -> std::optional<RunRecord> {
    SQLite::Statement st(impl_->db, "SELECT " + run_select("r.parameters") + " FROM runs AS r WHERE r.key = ?");
    st.bind(1, key);
    if (!st.executeStep()) return std::nullopt;
    return run_from_row(st);
  });
}

std::vector<RunRecord> ResultsDb::study_runs(const std::string& study) const {
  return impl_->read("study_runs", [&] {
    std::vector<RunRecord> out;
    SQLite::Statement st(impl_->db, "SELECT " + run_select("s.parameters") +
                                        " FROM study_runs AS s JOIN runs AS r ON r.key = s.key WHERE s.study = ? "
                                        "ORDER BY s.point, r.confining_pressure_kPa, r.seed, r.key");
    st.bind(1, study);
    while (st.executeStep()) out.push_back(run_from_row(st));
    return out;
  });
}

void ResultsDb::mark_running(const std::string& key, const std::string& host) {
  impl_->write("mark_running", [&] {
    if (impl_->status_of("mark_running", key) == RunStatus::done)
      throw std::runtime_error(
          fmt::format("results database {}: mark_running: run {} is already done", impl_->path, key));
    SQLite::Statement st(impl_->db,
                         "UPDATE runs SET status = 'running', host = NULLIF(?, ''), started_at = ?, "
                         "finished_at = NULL, error = NULL WHERE key = ?");
    st.bind(1, host);
    st.bind(2, utc_now());
    st.bind(3, key);
    st.exec();
  });
}

void ResultsDb::store_result(const std::string& key, const RunOutcome& outcome) {
  detail::check_curve(outcome.curve, key);
  impl_->write("store_result", [&] {
    auto& db = impl_->db;
    impl_->status_of("store_result", key);
    detail::write_curve(db, key, outcome.curve);
    SQLite::Statement del(db, "DELETE FROM responses WHERE key = ?");
    del.bind(1, key);
    del.exec();
    SQLite::Statement resp(db, "INSERT INTO responses (key, name, value) VALUES (?, ?, ?)");
    for (const auto& [name, value] : outcome.responses) {
      resp.bind(1, key);
      resp.bind(2, name);
      bind_real(resp, 3, value);
      resp.exec();
      resp.reset();
    }
    const std::string now = utc_now();
    SQLite::Statement st(db,
                         "UPDATE runs SET status = 'done', error = NULL, finished_at = ?1, "
                         "started_at = COALESCE(started_at, ?1), wall_seconds = ?2, particle_steps = ?3, "
                         "particles = ?4 WHERE key = ?5");
    st.bind(1, now);
    bind_real(st, 2, outcome.wall_seconds);
    bind_real(st, 3, outcome.particle_steps);
    st.bind(4, outcome.particles);
    st.bind(5, key);
    st.exec();
  });
}

void ResultsDb::store_failure(const std::string& key, RunStatus status, const std::string& error,
                              double wall_seconds) {
  if (status != RunStatus::failed && status != RunStatus::interrupted)
    throw std::invalid_argument(fmt::format("store_failure: status {} is neither failed nor interrupted",
                                            to_string(status)));
  impl_->write("store_failure", [&] {
    if (impl_->status_of("store_failure", key) == RunStatus::done) return;
    SQLite::Statement st(impl_->db,
                         "UPDATE runs SET status = ?, error = ?, wall_seconds = ?, finished_at = ? WHERE key = ?");
    st.bind(1, to_string(status));
    st.bind(2, error);
    bind_real(st, 3, wall_seconds);
    st.bind(4, utc_now());
    st.bind(5, key);
    st.exec();
  });
}

int ResultsDb::recover_stale_runs() {
  int changed = 0;
  impl_->write("recover_stale_runs", [&] {
    SQLite::Statement st(impl_->db,
                         "UPDATE runs SET status = 'interrupted', error = ?, finished_at = ? WHERE status = 'running'");
    st.bind(1, kInterruptedReason);
    st.bind(2, utc_now());
    changed = st.exec();
  });
  return changed;
}

std::optional<CurveData> ResultsDb::curve(const std::string& key) const {
  return impl_->read("curve", [&] { return detail::read_curve(impl_->db, key); });
}

std::map<std::string, double> ResultsDb::responses(const std::string& key) const {
  return impl_->read("responses", [&] {
    std::map<std::string, double> out;
    SQLite::Statement st(impl_->db, "SELECT name, value FROM responses WHERE key = ?");
    st.bind(1, key);
    while (st.executeStep()) out[st.getColumn(0).getString()] = detail::real_or_nan(st.getColumn(1));
    return out;
  });
}

QueryResult ResultsDb::query(const std::string& sql) const { return detail::read_only_query(impl_->db, sql); }

QueryResult ResultsDb::runs_table(const std::string& study) const {
  return impl_->read("runs_table", [&] { return detail::runs_table(impl_->db, impl_->path, study); });
}

QueryResult ResultsDb::responses_table(const std::string& study) const {
  return impl_->read("responses_table", [&] { return detail::responses_table(impl_->db, impl_->path, study); });
}

}  // namespace triaxcal::results_db
