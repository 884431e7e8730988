// The engine-throughput cache (study/throughput_cache.hpp): entries keyed by
// build and host, kept across builds, a damaged file read as empty, and a
// cached entry used without measuring.
#include "study/throughput_cache.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fmt/core.h>
#include <fstream>
#include <unistd.h>

#include "engine/version.hpp"

using namespace triaxcal;
namespace fs = std::filesystem;

namespace {

fs::path fresh_file(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("triaxcal_throughput_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(d);
  return d / "cache" / "engine_throughput.json";
}

study::CachedThroughput entry(const std::string& build, double scale) {
  return {{1.0e7 * scale, 8.0e6 * scale, 9.0e6 * scale, 6.0e6 * scale}, build, "host-a", "2026-01-01T00:00:00Z"};
}

}  // namespace

TEST_CASE("the build key names the engine version and this executable's build", "[study][cost]") {
  const std::string key = study::engine_build_key();
  CHECK(key.rfind(fmt::format("engine {}, build ", engine::kEngineVersion), 0) == 0);
  CHECK(key.find("unknown") == std::string::npos);
  CHECK(study::engine_build_key() == key);  // the same on every call
}

TEST_CASE("cached figures are found by build and host, other builds' kept", "[study][cost]") {
  const fs::path file = fresh_file("roundtrip");
  CHECK_FALSE(study::read_cached_throughput(file, "b1", "host-a"));  // no file yet
  study::store_cached_throughput(file, entry("b1", 1.0));
  study::store_cached_throughput(file, entry("b2", 2.0));
  const auto b1 = study::read_cached_throughput(file, "b1", "host-a");
  REQUIRE(b1);
  CHECK(b1->figures.dense == 8.0e6);
  CHECK(b1->figures.growth_rolling == 9.0e6);
  CHECK(b1->measured_at == "2026-01-01T00:00:00Z");
  REQUIRE(study::read_cached_throughput(file, "b2", "host-a"));
  CHECK(study::read_cached_throughput(file, "b2", "host-a")->figures.growth == 2.0e7);
  CHECK_FALSE(study::read_cached_throughput(file, "b1", "host-b"));
  // A new measurement of a build replaces its entry.
  study::store_cached_throughput(file, entry("b1", 3.0));
  CHECK(study::read_cached_throughput(file, "b1", "host-a")->figures.dense == 2.4e7);
  // At most 8 entries: the oldest go.
  for (int k = 0; k < 10; ++k) study::store_cached_throughput(file, entry(fmt::format("n{}", k), 1.0));
  CHECK_FALSE(study::read_cached_throughput(file, "b1", "host-a"));
  CHECK(study::read_cached_throughput(file, "n9", "host-a"));
  CHECK(study::read_cached_throughput(file, "n2", "host-a"));
  CHECK_FALSE(study::read_cached_throughput(file, "n1", "host-a"));
  fs::remove_all(file.parent_path().parent_path());
}

TEST_CASE("a damaged cache reads as empty and is rewritten whole", "[study][cost]") {
  const fs::path file = fresh_file("damaged");
  fs::create_directories(file.parent_path());
  std::ofstream(file) << "{\"entries\": [ {\"build\": ";
  CHECK_FALSE(study::read_cached_throughput(file, "b1", "host-a"));
  study::store_cached_throughput(file, entry("b1", 1.0));
  CHECK(study::read_cached_throughput(file, "b1", "host-a"));
  // A non-positive figure is no measurement.
  std::ofstream(file) << R"({"entries": [{"build": "b1", "host": "host-a", "measured_at": "x",
    "particle_steps_per_s": {"growth": 1, "dense": 0, "growth_rolling": 1, "dense_rolling": 1}}]})";
  CHECK_FALSE(study::read_cached_throughput(file, "b1", "host-a"));
  fs::remove_all(file.parent_path().parent_path());
}

TEST_CASE("this build's cached figures are used without measuring", "[study][cost]") {
  const fs::path file = fresh_file("use");
  study::CachedThroughput mine = entry(study::engine_build_key(), 1.0);
  mine.host = study::this_host();
  study::store_cached_throughput(file, mine);
  const auto source = study::throughput_for_this_build(file, false);
  CHECK_FALSE(source.measured_now);
  CHECK(source.throughput.figures.dense == 8.0e6);
  CHECK(source.file == file);
  fs::remove_all(file.parent_path().parent_path());
}

TEST_CASE("without a cached entry the throughput is measured and cached", "[study][cost][slow]") {
  const fs::path file = fresh_file("measure");
  const auto source = study::throughput_for_this_build(file, false);
  CHECK(source.measured_now);
  CHECK(source.note.empty());
  const auto& f = source.throughput.figures;
  // One core does 1e5 to 1e9 particle-timesteps a second (bench/README.md).
  for (double v : {f.growth, f.dense, f.growth_rolling, f.dense_rolling}) {
    CHECK(v > 1e5);
    CHECK(v < 1e9);
  }
  const auto again = study::throughput_for_this_build(file, false);
  CHECK_FALSE(again.measured_now);
  CHECK(again.throughput.figures.dense == f.dense);
  fs::remove_all(file.parent_path().parent_path());
}
