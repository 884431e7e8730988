#pragma once
// The results database (DESIGN.md section 7; issue 4): every study, every
// run with its inputs, status and timings, every run's sampled curve and
// scalar responses. This module owns all SQL of the project; nothing else
// writes a query.
//
// Schema (version in PRAGMA user_version, migrated forward on open):
//   studies(name PRIMARY KEY, kind, design_text, design_path, created_at, updated_at)
//   runs(key PRIMARY KEY, status CHECK IN (pending, running, done, failed,
//        interrupted), parameters JSON, seed, confining_pressure_kPa,
//        spec_text, engine_version, host, error, started_at, finished_at,
//        wall_seconds, particle_steps, particles)
//   study_runs(study, key, point, PRIMARY KEY (study, key))   a run may serve several studies
//   curves(key, row, column, value)  or one row per sample with named columns
//   responses(key, name, value, PRIMARY KEY (key, name))
//   packings(key PRIMARY KEY, created_at, particles, data BLOB)   specimen cache
// Opened in WAL mode; every write below is one transaction, so a crash
// (even kill -9) leaves each run either fully stored or not at all.
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace triaxcal::results_db {

enum class RunStatus { pending, running, done, failed, interrupted };
std::string to_string(RunStatus s);
RunStatus run_status_from_string(const std::string& s);

struct StudyRecord {
  std::string name;
  std::string kind;         // oat | pairwise | factorial | lhs | calibrate | diagnose
  std::string design_text;  // the design file as read
  std::string design_path;
};

struct RunRecord {
  std::string key;                  // hash of the complete canonical inputs
  RunStatus status = RunStatus::pending;
  std::string parameters_json;      // the design point: {"material.rolling_friction": 0.2, ...}
  std::uint64_t seed = 0;
  double confining_pressure_kPa = 0.0;
  std::string spec_text;            // canonical spec text (reproduces the run)
  std::string engine_version;
  std::string host;
  std::string error;                // reason of a failed or interrupted run
  double wall_seconds = 0.0;
  double particle_steps = 0.0;      // particles x time steps, for cost estimates
  std::int64_t particles = 0;
  std::string started_at, finished_at;  // ISO 8601 UTC
};

// A run's sampled curve: named columns of equal length.
struct CurveData {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> values;  // values[c][row]
};

struct RunOutcome {
  CurveData curve;
  std::map<std::string, double> responses;  // NaN allowed (stored as NULL)
  double wall_seconds = 0.0;
  double particle_steps = 0.0;
  std::int64_t particles = 0;
};

// The result of a read-only query, as text cells (NULL as empty optional).
struct QueryResult {
  std::vector<std::string> columns;
  std::vector<std::vector<std::optional<std::string>>> rows;
};

class ResultsDb {
 public:
  // Opens (creating and migrating when not read-only) the database at path.
  // Throws std::runtime_error with the path for an unusable file or a
  // schema newer than this program knows.
  static ResultsDb open(const std::string& path, bool read_only = false);
  ~ResultsDb();
  ResultsDb(ResultsDb&&) noexcept;
  ResultsDb& operator=(ResultsDb&&) noexcept;

  [[nodiscard]] int schema_version() const;
  [[nodiscard]] const std::string& path() const;

  // Studies.
  void upsert_study(const StudyRecord& study);
  [[nodiscard]] std::optional<StudyRecord> find_study(const std::string& name) const;
  [[nodiscard]] std::vector<StudyRecord> studies() const;

  // Runs. `attach_run` records that `study` uses the run (point index in
  // the design) and inserts the run as pending when it is new; an existing
  // run keeps its status and results.
  void attach_run(const std::string& study, int point, const RunRecord& run);
  [[nodiscard]] std::optional<RunRecord> find_run(const std::string& key) const;
  [[nodiscard]] std::vector<RunRecord> study_runs(const std::string& study) const;
  void mark_running(const std::string& key, const std::string& host);
  // Stores a finished run: status done, timings, curve and responses, in one transaction.
  void store_result(const std::string& key, const RunOutcome& outcome);
  // Stores a run that did not finish: status failed or interrupted, with the reason.
  void store_failure(const std::string& key, RunStatus status, const std::string& error, double wall_seconds);
  // Runs left `running` by a process that died: set them interrupted.
  // Returns how many.
  int recover_stale_runs();

  [[nodiscard]] std::optional<CurveData> curve(const std::string& key) const;
  [[nodiscard]] std::map<std::string, double> responses(const std::string& key) const;

  // Packing cache (specimens keyed by their inputs).
  [[nodiscard]] std::optional<std::string> find_packing(const std::string& key) const;
  void store_packing(const std::string& key, std::int64_t particles, const std::string& data);

  // Measured throughput of stored runs: sum of particle_steps / sum of
  // wall_seconds over done runs (nullopt when none), for cost estimates.
  [[nodiscard]] std::optional<double> measured_particle_steps_per_second() const;

  // Any read-only SQL statement; throws std::runtime_error for a statement
  // that would write (checked with sqlite3_stmt_readonly) or fails.
  [[nodiscard]] QueryResult query(const std::string& sql) const;

  // Generic key-value storage for analyses (surfaces, calibrations):
  // `kind` + `name` -> JSON text, replaced on store.
  void store_artifact(const std::string& study, const std::string& kind, const std::string& name,
                      const std::string& json);
  [[nodiscard]] std::optional<std::string> find_artifact(const std::string& study, const std::string& kind,
                                                         const std::string& name) const;
  [[nodiscard]] std::vector<std::pair<std::string, std::string>> artifacts(const std::string& study,
                                                                          const std::string& kind) const;

 private:
  struct Impl;
  explicit ResultsDb(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// Current time as ISO 8601 UTC, e.g. 2026-12-12T06:30:00Z.
std::string utc_now();

}  // namespace triaxcal::results_db
