// The real laboratory recordings of designs/data/dobrany_sand_cid: the
// responses must give the peak friction angles the data imply (README
// there: 48.1 deg at 50 kPa, 39.6 deg at 200 kPa) despite their quirks
// (repeated and backward axial strain rows, 1.2e-5 volume-gauge steps).
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>

#include "engine/measure/recording.hpp"
#include "engine/measure/responses.hpp"

using namespace triaxcal::engine;

namespace {

std::string dobrany(const std::string& file) {
  return std::string(TRIAXCAL_SOURCE_DIR) + "/designs/data/dobrany_sand_cid/" + file;
}

}  // namespace

TEST_CASE("Dobrany sand at 50 kPa: phi_peak 48.1 deg", "[measure]") {
  const auto path = dobrany("cid_50kPa.csv");
  REQUIRE(std::filesystem::exists(path));
  const auto rec = read_recording(path);
  CHECK(rec.curve.size() == 203);
  CHECK(rec.curve.confining_pressure_kPa == 50.0);
  CHECK(rec.header.at("initial_void_ratio") == "0.5242");
  const auto r = compute_responses(rec.curve);
  CHECK(r.phi_peak_deg == Approx(48.1).margin(0.1));
  CHECK(r.q_peak_kPa == Approx(291.7).margin(0.1));
  CHECK(r.axial_strain_at_peak == Approx(0.027).margin(0.0005));
  // Dense and dilating from the first gauge step: never contracts, nu0 > 0.5.
  CHECK(r.max_contraction == 0.0);
  CHECK(r.nu0 > 0.5);
  CHECK(r.psi_max_deg > 0.0);
  CHECK(r.phi_cs_deg < r.phi_peak_deg);
  for (const auto& [name, value] : named_values(r)) {
    INFO(name);
    CHECK(std::isfinite(value));
  }
}

TEST_CASE("Dobrany sand at 200 kPa: phi_peak 39.6 deg", "[measure]") {
  const auto path = dobrany("cid_200kPa.csv");
  REQUIRE(std::filesystem::exists(path));
  const auto rec = read_recording(path);
  CHECK(rec.curve.size() == 180);
  const auto r = compute_responses(rec.curve);
  CHECK(r.phi_peak_deg == Approx(39.6).margin(0.1));
  CHECK(r.q_peak_kPa == Approx(701.0).margin(0.1));
  CHECK(r.axial_strain_at_peak == Approx(0.063).margin(0.0005));
  // Looser and at a higher pressure: contracts first, then dilates less.
  CHECK(r.max_contraction > 0.003);
  CHECK(r.psi_max_deg > 0.0);
  CHECK(r.phi_cs_deg < r.phi_peak_deg);
  for (const auto& [name, value] : named_values(r)) {
    INFO(name);
    CHECK(std::isfinite(value));
  }
}
