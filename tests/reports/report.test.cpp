// triaxcal report: a report generated for a small stored study; every figure
// it references exists and is a valid SVG or PNG, and the tables exist.
#include "reports/report.hpp"

#include <catch2/catch.hpp>

#include "tests/support/files.hpp"
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <unistd.h>

#include "reports/tables.hpp"
#include "tests/study/analyze_fixture.hpp"

using namespace triaxcal;
namespace fs = std::filesystem;

namespace {

using test_support::read_all;
using test_support::starts_with;

// Checks every local link of index.md; returns the number of figures (SVG + PNG).
int check_report(const fs::path& dir) {
  const fs::path index = dir / "index.md";
  REQUIRE(fs::exists(index));
  const std::string md = read_all(index);
  const std::regex link(R"(\]\(([^)\s]+)\))");
  int figures = 0;
  for (auto it = std::sregex_iterator(md.begin(), md.end(), link); it != std::sregex_iterator(); ++it) {
    const std::string target = (*it)[1];
    INFO(target);
    const fs::path p = dir / target;
    REQUIRE(fs::exists(p));
    const std::string bytes = read_all(p);
    if (p.extension() == ".svg") {
      CHECK((starts_with(bytes, "<?xml") || starts_with(bytes, "<svg")));
      CHECK(bytes.find("</svg>") != std::string::npos);
      ++figures;
    } else if (p.extension() == ".png") {
      CHECK(starts_with(bytes, std::string("\x89PNG\r\n\x1a\n", 8)));
      ++figures;
    } else if (p.extension() == ".pdf") {
      CHECK(starts_with(bytes, "%PDF-"));
      ++figures;
    }
  }
  for (const char* t : {"design", "sensitivity", "coupling", "quality", "sobol", "unfinished"}) {
    INFO(t);
    CHECK(fs::exists(dir / "tables" / (std::string(t) + ".csv")));
    const std::string tex = read_all(dir / "tables" / (std::string(t) + ".tex"));
    CHECK(tex.find("\\toprule") != std::string::npos);
    CHECK(tex.find("\\bottomrule") != std::string::npos);
  }
  for (const auto& e : fs::directory_iterator(dir / "figures"))
    CHECK(e.path().string().find(".tmp-") == std::string::npos);  // no temporary left behind
  return figures;
}

fs::path out_dir(const std::string& name) { return test_support::fresh_temp_dir("triaxcal_report_" + name); }

}  // namespace

TEST_CASE("tables render as Markdown, CSV and LaTeX booktabs", "[report]") {
  reports::Table t{"x", "A caption with 5 % and mu_r", {"name", "R²"}, {{"mu_r", "0.5"}, {"a,b", "n/a"}}, {false, true}};
  CHECK(reports::to_csv(t) == "name,R²\nmu_r,0.5\n\"a,b\",\n");
  const auto tex = reports::to_latex(t);
  CHECK(tex.find("mu\\_r & 0.5 \\\\") != std::string::npos);
  CHECK(tex.find("R$^2$") != std::string::npos);
  CHECK(tex.find("5 \\% and") != std::string::npos);
  CHECK(reports::to_markdown(t).find("| mu_r | 0.5 |") != std::string::npos);
  CHECK(reports::fmt_num(std::nan("")) == "n/a");
  CHECK(reports::short_name("material.rolling_friction") == "rolling_friction");
}

TEST_CASE("a report of an oat study: curves, tornado charts, tables", "[report]") {
  const auto db = results_db::ResultsDb::open(test::tiny_study_db("tiny_oat.toml"), true);
  const auto dir = out_dir("oat");
  const auto r = reports::write_report(db, "tiny-oat", dir.string());
  INFO(r.notes.size());
  for (const auto& n : r.notes) UNSCOPED_INFO(n);
  CHECK(r.notes.empty());
  CHECK(r.index_path == (dir / "index.md").string());
  const int figures = check_report(dir);
  CHECK(figures == static_cast<int>(r.figures.size()));
  // Two factors x (q, eps_v) curves, and a tornado chart per response and pressure.
  CHECK(fs::exists(dir / "figures" / "stress_strain_sliding_friction.svg"));
  CHECK(fs::exists(dir / "figures" / "volumetric_rolling_friction.png"));
  CHECK(fs::exists(dir / "figures" / "tornado_phi_peak_deg_100kPa.svg"));
  const std::string md = read_all(dir / "index.md");
  CHECK(md.find("## Sensitivity") != std::string::npos);
  CHECK(md.find("## Coupled effects") != std::string::npos);
  CHECK(md.find("## Response surface quality") != std::string::npos);
  CHECK(md.find("| 12 | 12 | 0 | 0 |") != std::string::npos);
  // A figure's script regenerates it in its folder, under its own name.
  const fs::path svg = dir / "figures" / "tornado_phi_peak_deg_100kPa.svg";
  fs::remove(svg);
  CHECK(std::system(("cd '" + (dir / "figures").string() + "' && gnuplot tornado_phi_peak_deg_100kPa.gp >/dev/null 2>&1").c_str()) == 0);
  CHECK(fs::exists(svg));
  fs::remove_all(dir);
}

TEST_CASE("a report of a pairwise study: the graphic method's interaction plots", "[report]") {
  const auto db = results_db::ResultsDb::open(test::tiny_study_db("tiny_pairwise.toml"), true);
  const auto dir = out_dir("pairwise");
  const auto r = reports::write_report(db, "tiny-pairwise", dir.string());
  for (const auto& n : r.notes) UNSCOPED_INFO(n);
  CHECK(r.notes.empty());
  check_report(dir);
  CHECK(fs::exists(dir / "figures" / "interaction_phi_peak_deg_sliding_friction_rolling_friction_100kPa.svg"));
  CHECK(fs::exists(dir / "figures" / "interaction_psi_max_deg_sliding_friction_rolling_friction_100kPa.png"));
  CHECK(fs::exists(dir / "figures" / "interaction_psi_max_deg_sliding_friction_rolling_friction_100kPa.pdf"));
  // The graphic method's tests, one row per pair, response and pressure, with
  // their false-coupling control; the surface tests carry their q-values too.
  const std::string graphic = read_all(dir / "tables" / "graphic_method.csv");
  CHECK_THAT(graphic, Catch::Matchers::StartsWith("sigma3 (kPa),pair,response,non-parallelism,F,dof,p,q (BH),coupled,packings\n"));
  CHECK_THAT(graphic, Catch::Matchers::Contains("sliding_friction x rolling_friction,phi_peak_deg,"));
  CHECK_THAT(read_all(dir / "tables" / "coupling.csv"), Catch::Matchers::Contains(",q (BH),coupled at the rate"));
  CHECK_THAT(read_all(dir / "index.md"), Catch::Matchers::Contains("## Graphic method"));
  CHECK_THAT(read_all(dir / "index.html"), Catch::Matchers::Contains("<table id=\"table-graphic_method\">"));
  CHECK_THAT(read_all(dir / "index.tex"), Catch::Matchers::Contains("\\label{tab:graphic_method}"));
  // The report is regenerated from the database alone: a second one is the same.
  const auto dir2 = out_dir("pairwise2");
  reports::write_report(db, "tiny-pairwise", dir2.string());
  CHECK(read_all(dir / "tables" / "coupling.csv") == read_all(dir2 / "tables" / "coupling.csv"));
  fs::remove_all(dir);
  fs::remove_all(dir2);
}

TEST_CASE("a report without PNG figures draws SVG and PDF only and links no PNG", "[report]") {
  const auto db = results_db::ResultsDb::open(test::tiny_study_db("tiny_oat.toml"), true);
  const auto dir = out_dir("oat_no_png");
  reports::ReportOptions o;
  o.png = false;
  const auto r = reports::write_report(db, "tiny-oat", dir.string(), o);
  CHECK(r.notes.empty());
  CHECK(check_report(dir) == static_cast<int>(r.figures.size()));
  CHECK(fs::exists(dir / "figures" / "tornado_phi_peak_deg_100kPa.svg"));
  CHECK(fs::exists(dir / "figures" / "tornado_phi_peak_deg_100kPa.pdf"));
  CHECK_FALSE(fs::exists(dir / "figures" / "tornado_phi_peak_deg_100kPa.png"));
  for (const auto& f : r.figures) CHECK_FALSE(f.ends_with(".png"));
  CHECK(read_all(dir / "index.md").find(".png") == std::string::npos);
  CHECK(read_all(dir / "index.html").find(".png") == std::string::npos);
  fs::remove_all(dir);
}
