#include "reports/mismatch_figure.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>

using namespace triaxcal;
namespace fs = std::filesystem;

namespace {

engine::TestCurve curve(double sigma3, double scale, double dilation) {
  engine::TestCurve c;
  c.confining_pressure_kPa = sigma3;
  for (int i = 0; i < 120; ++i) {
    const double e = 0.12 * i / 119.0;
    c.axial_strain.push_back(e);
    c.deviator_stress_kPa.push_back(scale * sigma3 * 2.5 * (1.0 - std::exp(-e / 0.008)) * (1.0 + 0.2 * std::sin(7.0 * e)));
    c.volumetric_strain.push_back(0.003 * (1.0 - std::exp(-e / 0.004)) - dilation * e);
  }
  return c;
}

}  // namespace

TEST_CASE("the mismatch heat map and the overlay figures are drawn", "[diagnosis][figures]") {
  const fs::path dir = fs::path(TRIAXCAL_BINARY_DIR) / "mismatch_figure_test";
  fs::remove_all(dir);
  reports::Plotter plotter(dir, "gnuplot");
  if (!plotter.available()) {
    WARN("gnuplot not found: figures not checked");
    return;
  }
  const auto map = study::diagnosis::mismatch_map(
      {{50.0, curve(50.0, 1.0, 0.2), {curve(50.0, 1.1, 0.2), curve(50.0, 1.12, 0.2)}},
       {200.0, curve(200.0, 1.0, 0.1), {curve(200.0, 1.0, 0.15), curve(200.0, 1.0, 0.16)}}});
  std::string why;
  const auto f = reports::draw_mismatch_figure(plotter, map, "mismatch_map", why);
  INFO(why);
  REQUIRE(f.has_value());
  CHECK(f->stem == "mismatch_map");
  CHECK(fs::exists(dir / "mismatch_map.svg"));
  CHECK(fs::exists(dir / "mismatch_map.png"));

  std::vector<reports::OverlayTest> tests;
  for (const double p : {50.0, 200.0})
    tests.push_back({p, {{"recorded", curve(p, 1.0, 0.2)}, {"before", curve(p, 1.1, 0.1)}, {"after", curve(p, 1.02, 0.19)}}});
  const auto figs = reports::draw_overlay_figure(plotter, tests, "overlay", why);
  INFO(why);
  REQUIRE(figs.size() == 2);
  CHECK(fs::exists(dir / "overlay_q.png"));
  CHECK(fs::exists(dir / "overlay_eps_v.svg"));

  std::string why_empty;
  CHECK_FALSE(reports::draw_mismatch_figure(plotter, {}, "empty", why_empty).has_value());
  CHECK_FALSE(why_empty.empty());
}
