// Packing files (engine/io/packing_io.hpp): a round trip, and bad files
// give an InputError that names the file and, for bad content, the line.
#include "engine/io/packing_io.hpp"

#include <filesystem>
#include <fstream>
#include <string>

#include <catch2/catch.hpp>

#include "engine/core/errors.hpp"

using namespace triaxcal::engine;
using Catch::Matchers::Contains;

namespace {

// A scratch directory for this test case, removed afterwards.
struct ScratchDir {
  std::filesystem::path path;
  explicit ScratchDir(const std::string& name)
      : path(std::filesystem::temp_directory_path() / ("triaxcal-packing-io-" + name)) {
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  std::string file(const std::string& name, const std::string& text) const {
    const std::string f = (path / name).string();
    std::ofstream(f) << text;
    return f;
  }
};

}  // namespace

TEST_CASE("a packing survives a write and read", "[io][packing]") {
  ScratchDir dir("roundtrip");
  Packing p;
  p.spheres = {{{1e-3, 2e-3, 3e-3}, 0.5e-3}, {{-1e-3, 0.0, 4.25e-3}, 0.75e-3}};
  p.walls = std::array<double, 6>{-1e-2, 1e-2, -2e-2, 2e-2, 0.0, 3e-2};
  const std::string f = (dir.path / "p.txt").string();
  write_packing(f, p);
  const Packing q = read_packing(f);
  REQUIRE(q.spheres.size() == 2);
  CHECK(q.spheres[1].centre.z == Approx(4.25e-3).epsilon(1e-9));
  CHECK(q.spheres[1].radius == Approx(0.75e-3).epsilon(1e-9));
  REQUIRE(q.walls);
  CHECK((*q.walls)[5] == Approx(3e-2).epsilon(1e-9));
}

TEST_CASE("a missing packing file names the file", "[io][packing][input]") {
  ScratchDir dir("missing");
  const std::string f = (dir.path / "no_such_packing.txt").string();
  CHECK_THROWS_AS(read_packing(f), InputError);
  CHECK_THROWS_WITH(read_packing(f), Contains(f));
}

TEST_CASE("a malformed packing line names the file and the line", "[io][packing][input]") {
  ScratchDir dir("malformed");
  const std::string head = "# N 3\n# walls xmin xmax ymin ymax zmin zmax 0 1 0 1 0 1\n";
  struct Case {
    const char* name;
    std::string body;  // the bad line is line 4
    const char* why;
  };
  const Case cases[] = {
      {"too_few", "0.1 0.1 0.1 0.01\n0.2 0.2 0.01\n", "four numbers"},
      {"not_a_number", "0.1 0.1 0.1 0.01\n0.2 abc 0.2 0.01\n", "four numbers"},
      {"extra_text", "0.1 0.1 0.1 0.01\n0.2 0.2 0.2 0.01 7\n", "unexpected text"},
      {"negative_radius", "0.1 0.1 0.1 0.01\n0.2 0.2 0.2 -0.01\n", "radius"},
      {"zero_radius", "0.1 0.1 0.1 0.01\n0.2 0.2 0.2 0\n", "radius"},
      {"nan_position", "0.1 0.1 0.1 0.01\n0.2 nan 0.2 0.01\n", ""},
  };
  for (const Case& c : cases) {
    const std::string f = dir.file(std::string(c.name) + ".txt", head + c.body);
    CAPTURE(c.name);
    CHECK_THROWS_AS(read_packing(f), InputError);
    CHECK_THROWS_WITH(read_packing(f), Contains(f + ":4:"));
    CHECK_THROWS_WITH(read_packing(f), Contains(c.why));
  }
}

TEST_CASE("a bad walls header names the file and the line", "[io][packing][input]") {
  ScratchDir dir("walls");
  const std::string inverted = dir.file("inverted.txt", "# walls xmin xmax ymin ymax zmin zmax 0 1 1 0 0 1\n0.5 0.5 0.5 0.1\n");
  CHECK_THROWS_AS(read_packing(inverted), InputError);
  CHECK_THROWS_WITH(read_packing(inverted), Contains(inverted + ":1:"));
  const std::string short_header = dir.file("short.txt", "# N 1\n# walls xmin xmax ymin ymax zmin zmax 0 1 0 1\n0.5 0.5 0.5 0.1\n");
  CHECK_THROWS_WITH(read_packing(short_header), Contains(short_header + ":2:"));
}

TEST_CASE("a packing without spheres names the file", "[io][packing][input]") {
  ScratchDir dir("empty");
  const std::string f = dir.file("empty.txt", "# N 0\n\n");
  CHECK_THROWS_AS(read_packing(f), InputError);
  CHECK_THROWS_WITH(read_packing(f), Contains(f));
}
