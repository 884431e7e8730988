#include "engine/measure/recording.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "engine/core/errors.hpp"

using namespace triaxcal::engine;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

namespace {

// A fresh folder per test case, removed at the end.
struct TempDir {
  std::filesystem::path path;
  explicit TempDir(const std::string& name)
      : path(std::filesystem::temp_directory_path() /
             ("triaxcal-" + name + "-" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
  [[nodiscard]] std::string file(const std::string& name) const { return (path / name).string(); }
};

Recording sample_recording() {
  Recording rec;
  rec.header["recording"] = "drained triaxial compression";
  rec.header["material"] = "Fujian-like sand";
  rec.header["source"] = "unit test";
  rec.header["lab_operator"] = "an unknown key, kept";
  rec.curve.confining_pressure_kPa = 150.5;
  rec.curve.measurement = "middle_layers";
  for (int i = 0; i < 50; ++i) {
    const double ea = 0.003 * i + 1e-17 * i;  // values with long decimal forms
    rec.curve.axial_strain.push_back(ea);
    rec.curve.deviator_stress_kPa.push_back(400.0 * ea / (0.01 + ea) + 1.0 / 3.0);
    rec.curve.volumetric_strain.push_back(0.002 * std::sin(40.0 * ea) - 0.1 * ea);
    rec.curve.radial_strain.push_back(i == 7 ? std::nan("") : -0.4 * ea);
  }
  std::vector<double> time(50);
  for (int i = 0; i < 50; ++i) time[i] = 0.1 * i;
  add_column(rec, "time_s", time);
  return rec;
}

}  // namespace

TEST_CASE("a recording survives a write/read round trip exactly", "[measure]") {
  const TempDir dir("roundtrip");
  const auto path = dir.file("curve.csv");
  const Recording rec = sample_recording();
  write_recording(path, rec);
  const Recording back = read_recording(path);

  CHECK(back.header == rec.header);
  CHECK(back.curve.confining_pressure_kPa == rec.curve.confining_pressure_kPa);
  CHECK(back.curve.measurement == "middle_layers");
  CHECK(back.curve.axial_strain == rec.curve.axial_strain);  // bit for bit: shortest round-trip text
  CHECK(back.curve.deviator_stress_kPa == rec.curve.deviator_stress_kPa);
  CHECK(back.curve.volumetric_strain == rec.curve.volumetric_strain);
  REQUIRE(back.curve.radial_strain.size() == 50);
  CHECK(std::isnan(back.curve.radial_strain[7]));  // not measured: an empty cell
  CHECK(back.curve.radial_strain[8] == rec.curve.radial_strain[8]);
  REQUIRE(back.extra_columns.size() == 1);
  CHECK(back.extra_columns[0].name == "time_s");
  CHECK(back.extra_columns[0].cells == rec.extra_columns[0].cells);

  // Atomic write: only the target is left in the folder.
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir.path)) {
    (void)entry;
    ++files;
  }
  CHECK(files == 1);
}

TEST_CASE("the recording format of docs/design.md section 6 reads as documented", "[measure]") {
  const std::string text =
      "\xEF\xBB\xBF# recording: drained triaxial compression\r\n"
      "# material: Dobrany sand\n"
      "# a free comment without a key\n"
      "# confining_pressure_kPa: 150\n"
      "# specimen_shape: cylinder\n"
      "# lab_note: value: with a colon\n"
      "\n"
      "axial_strain, deviator_stress_kPa ,volumetric_strain,stage\n"
      "0.0000,0.0,0.00000,consolidated\r\n"
      "+1e-3,12.5,-2.4e-5,shear\n"
      "\n";
  const Recording rec = parse_recording(text, "example.csv");
  CHECK(rec.curve.confining_pressure_kPa == 150.0);
  CHECK(rec.curve.measurement == "global");  // the default
  CHECK(rec.curve.radial_strain.empty());
  CHECK(rec.header.at("material") == "Dobrany sand");
  CHECK(rec.header.at("lab_note") == "value: with a colon");
  CHECK(rec.header.at("specimen_shape") == "cylinder");
  CHECK_FALSE(rec.header.contains("confining_pressure_kPa"));  // lives in the curve
  REQUIRE(rec.curve.size() == 2);
  CHECK(rec.curve.axial_strain[1] == 1e-3);
  CHECK(rec.curve.volumetric_strain[1] == -2.4e-5);
  REQUIRE(rec.extra_columns.size() == 1);
  CHECK(rec.extra_columns[0].name == "stage");
  CHECK(rec.extra_columns[0].cells == std::vector<std::string>{"consolidated", "shear"});
}

TEST_CASE("bad recordings name the file and the line at fault", "[measure]") {
  const std::string head = "# confining_pressure_kPa: 100\n";
  const std::string columns = "axial_strain,deviator_stress_kPa,volumetric_strain\n";
  auto fails = [](const std::string& text, const std::string& where, const std::string& why) {
    CHECK_THROWS_AS(parse_recording(text, "bad.csv"), InputError);
    CHECK_THROWS_WITH(parse_recording(text, "bad.csv"), StartsWith("bad.csv:" + where + ": ") && Contains(why));
  };
  SECTION("empty file") { fails("", "1", "empty file"); }
  SECTION("only blank lines") { fails("\n  \n", "1", "empty file"); }
  SECTION("a header and no column header") { fails(head, "1", "no column header"); }
  SECTION("missing required column") {
    fails(head + "axial_strain,deviator_stress_kPa\n0,0\n", "2", "volumetric_strain");
  }
  SECTION("non-numeric cell") { fails(head + columns + "0,0,0\n0.001,1O.5,0\n", "4", "'1O.5' is not a finite number"); }
  SECTION("empty required cell") { fails(head + columns + "0,,0\n", "3", "deviator_stress_kPa"); }
  SECTION("non-finite cell") { fails(head + columns + "0,nan,0\n", "3", "not a finite number"); }
  SECTION("missing confining pressure") {
    fails("# material: sand\n" + columns + "0,0,0\n", "2", "confining_pressure_kPa");
  }
  SECTION("confining pressure not a number") { fails("# confining_pressure_kPa: 100 kPa\n" + columns, "1", "not a number"); }
  SECTION("confining pressure not positive") { fails("# confining_pressure_kPa: -5\n" + columns, "1", "positive"); }
  SECTION("too few cells") { fails(head + columns + "0,0,0\n0.001,1\n", "4", "2 cells, the column header has 3"); }
  SECTION("too many cells") { fails(head + columns + "0,0,0,9\n", "3", "4 cells"); }
  SECTION("duplicate header key") { fails(head + "# material: a\n# material: b\n" + columns, "3", "appears twice (first on line 2)"); }
  SECTION("unknown measurement") { fails(head + "# measurement: camera\n" + columns, "2", "measurement must be"); }
  SECTION("duplicate column") { fails(head + "axial_strain,deviator_stress_kPa,volumetric_strain,axial_strain\n", "2", "appears twice"); }
  SECTION("header line among the rows") { fails(head + columns + "0,0,0\n# source: late\n", "4", "after the column header"); }
  SECTION("no rows") { fails(head + columns, "2", "no data rows"); }
  SECTION("semicolons instead of commas") { fails(head + "axial_strain;deviator_stress_kPa;volumetric_strain\n", "2", "commas"); }
}

TEST_CASE("reading a missing file names it", "[measure]") {
  CHECK_THROWS_AS(read_recording("/nonexistent/triaxcal/none.csv"), InputError);
  CHECK_THROWS_WITH(read_recording("/nonexistent/triaxcal/none.csv"),
                    StartsWith("/nonexistent/triaxcal/none.csv: cannot open"));
}

TEST_CASE("a failed write leaves the old recording in place", "[measure]") {
  const TempDir dir("atomic");
  const auto path = dir.file("curve.csv");
  write_recording(path, sample_recording());
  Recording broken = sample_recording();
  broken.curve.volumetric_strain.pop_back();  // columns of different lengths
  CHECK_THROWS_AS(write_recording(path, broken), InputError);
  Recording bad_value = sample_recording();
  bad_value.header["source"] = "two\nlines";
  CHECK_THROWS_WITH(write_recording(path, bad_value), Contains("newline"));
  CHECK(read_recording(path).curve.size() == 50);

  // Replacing an existing file works and changes it.
  Recording shorter = sample_recording();
  for (auto* v : {&shorter.curve.axial_strain, &shorter.curve.deviator_stress_kPa,
                  &shorter.curve.volumetric_strain, &shorter.curve.radial_strain})
    v->resize(10);
  shorter.extra_columns.clear();
  write_recording(path, shorter);
  CHECK(read_recording(path).curve.size() == 10);
}
