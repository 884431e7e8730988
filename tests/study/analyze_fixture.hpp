#pragma once
// The tiny studies of tests/data run once per test process into a temporary
// database, shared by the analysis and report tests.
#include <filesystem>
#include <map>
#include <string>
#include <unistd.h>

#include "results_db/results_db.hpp"
#include "study/design.hpp"
#include "study/runner.hpp"

namespace triaxcal::test {

inline std::string tiny_design_path(const std::string& file) {
  return std::string(TRIAXCAL_SOURCE_DIR) + "/tests/data/" + file;
}

// The path of a database holding the design's study, every run done.
inline std::string tiny_study_db(const std::string& file) {
  static std::map<std::string, std::string> done;
  if (const auto it = done.find(file); it != done.end()) return it->second;
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("triaxcal_analyze_" + std::to_string(getpid()));
  fs::create_directories(dir);
  // Removed when the test process ends.
  struct RemoveAtExit {
    fs::path dir;
    ~RemoveAtExit() {
      std::error_code ec;
      fs::remove_all(dir, ec);
    }
  };
  static const RemoveAtExit cleanup{dir};
  const std::string db_path = (dir / (file + ".db")).string();
  fs::remove(db_path);
  const auto design = study::read_design_file(tiny_design_path(file));
  auto db = results_db::ResultsDb::open(db_path);
  study::RunnerOptions o;
  o.jobs = 2;
  study::run_study(design, db, o);
  done[file] = db_path;
  return db_path;
}

}  // namespace triaxcal::test
