// The text of a study's plan (study/plan_text.hpp): runs grouped by kind,
// the wall time at a cached throughput, and the machine-readable last line.
#include "study/plan_text.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <sstream>
#include <unistd.h>

#include "results_db/results_db.hpp"

using namespace triaxcal;
namespace fs = std::filesystem;

namespace {

const std::string kTinyDesign = std::string(TRIAXCAL_SOURCE_DIR) + "/tests/data/tiny_oat.toml";

std::string last_line(const std::string& text) {
  std::istringstream in(text);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

}  // namespace

TEST_CASE("durations read in seconds, minutes or hours", "[study][cost]") {
  CHECK(study::duration_text(-1.0) == "unknown");
  CHECK(study::duration_text(0.194) == "0.19 s");
  CHECK(study::duration_text(4.24) == "4.2 s");
  CHECK(study::duration_text(42.0) == "42 s");
  CHECK(study::duration_text(210.0) == "3.5 min");
  CHECK(study::duration_text(7560.0) == "2.1 h");
}

TEST_CASE("a plan with a cached throughput prints the wall time per run and in total", "[study][cost]") {
  const fs::path file =
      fs::temp_directory_path() / ("triaxcal_plan_text_" + std::to_string(getpid())) / "engine_throughput.json";
  study::CachedThroughput cached{{1.0e7, 5.0e6, 1.0e7, 5.0e6}, study::engine_build_key(), study::this_host(),
                                 "2026-01-01T00:00:00Z"};
  study::store_cached_throughput(file, cached);
  const auto source = study::throughput_for_this_build(file, false);
  REQUIRE_FALSE(source.measured_now);

  const study::Design design = study::read_design_file(kTinyDesign);
  auto db = results_db::ResultsDb::open(":memory:");
  const study::StudyPlan plan = study::plan_study(design, db);
  const std::string text = study::study_plan_text(design, plan, source, 2);
  INFO(text);
  // Four kinds of run: at each seed (its own smallest particle, so its own
  // time step), those that grow their packing and those that reuse one.
  CHECK(text.find("2 runs of 300 particles x (1000 growth + ") != std::string::npos);
  CHECK(text.find("4 runs of 300 particles x (0 growth + ") != std::string::npos);
  CHECK(text.find(" each; dt ") != std::string::npos);
  CHECK(text.find("on 2 workers") != std::string::npos);
  CHECK(text.find("measured 2026-01-01T00:00:00Z") != std::string::npos);
  CHECK(text.find(file.string()) != std::string::npos);

  std::vector<double> seconds;
  for (const auto& r : plan.runs) seconds.push_back(study::run_seconds(r, cached.figures));
  const double wall = study::makespan_seconds(seconds, 2);
  REQUIRE(wall > 0.0);
  CHECK(last_line(text) + "\n" == study::estimate_line(12, plan.particle_steps, wall, 2));
  CHECK(last_line(text).find("wall_s=unknown") == std::string::npos);
  fs::remove_all(file.parent_path());
}

TEST_CASE("a plan without a throughput says its wall time is unknown", "[study][cost]") {
  const study::Design design = study::read_design_file(kTinyDesign);
  auto db = results_db::ResultsDb::open(":memory:");
  const std::string text = study::study_plan_text(design, study::plan_study(design, db), std::nullopt, 1);
  CHECK(text.find("wall time unknown") != std::string::npos);
  CHECK(text.find(" each;") == std::string::npos);
  CHECK(last_line(text).find("estimate runs=12 particle_steps=") == 0);
  CHECK(last_line(text).find("wall_s=unknown workers=1") != std::string::npos);
}

TEST_CASE("many kinds of run are summarised after the first lines", "[study][cost]") {
  std::vector<study::RunCost> runs;
  for (int k = 0; k < 5; ++k) {
    study::RunCost c;
    c.particles = 100 + k;
    c.shear_steps = 1000;
    runs.push_back(c);
    runs.push_back(c);
  }
  const std::string text = study::run_cost_lines(runs, std::nullopt, "  ", 3);
  CHECK(text.find("2 runs of 100 particles") != std::string::npos);
  CHECK(text.find("2 runs of 102 particles") != std::string::npos);
  CHECK(text.find("103 particles") == std::string::npos);
  CHECK(text.find("... 4 more runs of 2 other kinds") != std::string::npos);
}

TEST_CASE("a busy machine is said to make the wall times longer", "[study][cost]") {
  CHECK(study::machine_load_text(0.2, 2, 1).empty());
  CHECK(study::machine_load_text(0.9, 2, 1).empty());
  CHECK(study::machine_load_text(1.5, 2, 1).find("load average is 1.5 on 2 cores") != std::string::npos);
  CHECK_FALSE(study::machine_load_text(0.5, 2, 2).empty());
  CHECK(study::machine_load_text(3.0, 0, 1).empty());  // cores unknown: nothing to say
}
