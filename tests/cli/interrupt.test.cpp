// Interruption of the long verbs by Ctrl-C (SIGINT) or a batch system's
// SIGTERM: exit 128 + signal, finished runs kept, and nothing written or
// stored that reads as an answer (no calibration.json, diagnosis.json,
// report, curve.csv or database artifact). Each case runs the real
// executable and signals it once it has done real work.
#include <catch2/catch.hpp>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include "results_db/results_db.hpp"
#include "study/calibration/resumed_runs.hpp"

using namespace triaxcal;
namespace fs = std::filesystem;

namespace {

const std::string kTriaxcal = std::string(TRIAXCAL_BINARY_DIR) + "/cli/triaxcal";
const std::string kRecordings = std::string(TRIAXCAL_SOURCE_DIR) + "/designs/data/dobrany_sand_cid";
constexpr const char* kStudy = "interrupt-test";

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("triaxcal_interrupt_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// A calibration of two parameters on the repository's recordings, small
// enough that a run takes about a second and large enough (a budget of 40
// runs) that it is still working when the signal comes.
fs::path write_design(const fs::path& dir) {
  const fs::path path = dir / "design.toml";
  std::ofstream(path) << "[study]\nname = \"" << kStudy << "\"\nkind = \"diagnose\"\nseeds = [1]\n"
                      << R"(
[base.material]
young_modulus_MPa = 100.0
sliding_friction = 0.5
[base.specimen]
diameter_mm = 38.0
height_mm = 76.0
particle_count = 300
porosity = 0.39
psd = [[0.25, 0.0], [0.5, 0.517], [1.0, 1.0]]
[base.boundary]
lateral_rings = 4
[base.test]
axial_strain_rate_per_s = 2.0
final_axial_strain = 0.04
measurement = "global"
[calibration]
recordings = ")" << kRecordings << R"("
free = { "material.sliding_friction" = [0.2, 1.0], "material.young_modulus_MPa" = [50.0, 500.0] }
budget_runs = 40
[diagnosis]
budget_runs = 80
)";
  return path;
}

pid_t start(const std::vector<std::string>& args, const fs::path& log) {
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(kTriaxcal.c_str()));
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    std::freopen(log.c_str(), "w", stdout);
    std::freopen(log.c_str(), "a", stderr);
    execv(kTriaxcal.c_str(), argv.data());
    _exit(127);
  }
  return pid;
}

int done_runs(const fs::path& db_path) {
  if (!fs::exists(db_path)) return 0;
  try {
    const auto db = results_db::ResultsDb::open(db_path.string(), true);
    int n = 0;
    for (const auto& r : db.study_runs(kStudy)) n += r.status == results_db::RunStatus::done;
    return n;
  } catch (const std::exception&) {
    return 0;  // the writer may be creating the schema
  }
}

// Waits (at most a minute) until `ready` holds or the process has ended;
// true when the process is still running.
template <class Ready>
bool wait_until(pid_t pid, Ready ready) {
  for (int i = 0; i < 600; ++i) {
    if (ready()) return true;
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return true;
}

int exit_code_after(pid_t pid, int sig) {
  kill(pid, sig);
  int status = 0;
  waitpid(pid, &status, 0);
  REQUIRE(WIFEXITED(status));  // handled, not killed by the signal
  return WEXITSTATUS(status);
}

}  // namespace

TEST_CASE("calibrate and diagnose, interrupted, keep their runs and write no conclusion", "[cli][interrupt][dem]") {
  for (const std::string verb : {"calibrate", "diagnose"}) {
    for (const int sig : {SIGINT, SIGTERM}) {
      DYNAMIC_SECTION(verb << " after signal " << sig) {
        const fs::path dir = fresh_dir(verb + std::to_string(sig));
        const fs::path design = write_design(dir), db = dir / "runs.db", out = dir / "out";
        const pid_t pid = start({verb, design.string(), "--db", db.string(), "--out", out.string(), "--jobs", "1"},
                                dir / "log.txt");
        REQUIRE(wait_until(pid, [&] { return done_runs(db) >= 1; }));
        CHECK(exit_code_after(pid, sig) == 128 + sig);
        CHECK_FALSE(fs::exists(out / "calibration.json"));
        CHECK_FALSE(fs::exists(out / "diagnosis.json"));
        CHECK_FALSE(fs::exists(out / "index.md"));
        const auto stored = results_db::ResultsDb::open(db.string(), true);
        // No artifact that reads as an answer; a diagnosis keeps only the
        // note of when its first attempt began, which the next start replays
        // from (study/calibration/resumed_runs.hpp).
        const std::string marker = std::string(study::calibration::ResumedRuns::kResumeArtifactKind);
        const auto answers = stored.query(std::string("SELECT COUNT(*) FROM artifacts WHERE study = '") + kStudy +
                                          "' AND kind != '" + marker + "'");
        CHECK(answers.rows.at(0).at(0).value_or("") == "0");
        const auto markers = stored.query(std::string("SELECT COUNT(*) FROM artifacts WHERE study = '") + kStudy +
                                          "' AND kind = '" + marker + "'");
        CHECK(markers.rows.at(0).at(0).value_or("") == (verb == "diagnose" ? "1" : "0"));
        // The runs finished before the signal are kept for the next start.
        int done = 0;
        for (const auto& r : stored.study_runs(kStudy)) {
          done += r.status == results_db::RunStatus::done;
          CHECK(r.status != results_db::RunStatus::running);
        }
        CHECK(done >= 1);
        fs::remove_all(dir);
      }
    }
  }
}

TEST_CASE("simulate, ended by SIGTERM, exits 143 and writes no curve", "[cli][interrupt][dem]") {
  const fs::path dir = fresh_dir("simulate"), out = dir / "out";
  const std::string spec = std::string(TRIAXCAL_SOURCE_DIR) + "/designs/examples/single_test.toml";
  const pid_t pid = start({"simulate", spec, "--out", out.string()}, dir / "log.txt");
  // The output folder is made after the handler is installed and before the run starts.
  REQUIRE(wait_until(pid, [&] { return fs::exists(out); }));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  CHECK(exit_code_after(pid, SIGTERM) == 143);
  CHECK_FALSE(fs::exists(out / "curve.csv"));
  CHECK_FALSE(fs::exists(out / "responses.json"));
  fs::remove_all(dir);
}
