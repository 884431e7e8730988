#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "study/diagnosis/material_class.hpp"

using namespace triaxcal::study::diagnosis;

TEST_CASE("material classes: names round-trip, unknown names are refused", "[diagnosis][plausibility]") {
  for (const auto c : {MaterialClass::saturated_sand, MaterialClass::dry_sand, MaterialClass::moist_sand,
                       MaterialClass::cemented_sand, MaterialClass::clay, MaterialClass::unknown})
    CHECK(material_class_from(to_string(c)) == c);
  CHECK_FALSE(material_class_from("sand").has_value());
  CHECK(material_class_names().find("saturated_sand") != std::string::npos);
}

TEST_CASE("the grains' physical ranges bind the sands but not clay nor an undeclared material", "[diagnosis][plausibility]") {
  for (const auto c : {MaterialClass::saturated_sand, MaterialClass::dry_sand, MaterialClass::moist_sand,
                       MaterialClass::cemented_sand})
    CHECK(grain_ranges_apply(c));
  CHECK_FALSE(grain_ranges_apply(MaterialClass::clay));
  CHECK_FALSE(grain_ranges_apply(MaterialClass::unknown));
  // Only a finding whose whole valley is beyond counts, and only where the
  // ranges bind.
  using triaxcal::study::calibration::BeyondPhysicalRange;
  const std::vector<BeyondPhysicalRange> beyond = {
      {"material.sliding_friction", 0.73, 0.1, 0.5, "quartz", std::array<double, 2>{0.66, 0.80}, true},
      {"material.rolling_friction", 0.54, 0.0, 0.5, "shape", std::array<double, 2>{0.45, 0.60}, false},
      {"material.poisson_ratio", 0.4, 0.08, 0.3, "quartz", std::nullopt, false},
      {"material.restitution", 0.3, 0.5, 0.95, "impacts", std::nullopt, true}};  // no valley: never counts
  const auto held = held_beyond_physical_range(MaterialClass::dry_sand, beyond);
  REQUIRE(held.size() == 1);
  CHECK(held[0].find("material.sliding_friction = 0.73 (valley 0.66 to 0.8)") != std::string::npos);
  CHECK(held[0].find("dry_sand") != std::string::npos);
  CHECK(held_beyond_physical_range(MaterialClass::unknown, beyond).empty());
  CHECK(held_beyond_physical_range(MaterialClass::clay, beyond).empty());
}

TEST_CASE("the largest deviator at failure a class allows at low pressure", "[diagnosis][plausibility]") {
  // Passive coefficient in the tan form: N = tan^2(45 deg + phi/2).
  const auto n_of = [](double phi_deg) {
    const double t = std::tan((45.0 + phi_deg / 2.0) * std::numbers::pi / 180.0);
    return t * t;
  };
  const double n = n_of(33.0 + kLargestPeakExcessDeg);
  // Clean sand: phi alone, no intercept.
  CHECK(largest_deviator_at_failure_kPa(MaterialClass::saturated_sand, 10.0, 33.0) == Approx(10.0 * (n - 1.0)));
  CHECK(largest_deviator_at_failure_kPa(MaterialClass::dry_sand, 10.0, 33.0) == Approx(10.0 * (n - 1.0)));
  // Moist sand: the suction intercept on top.
  const double c = apparent_cohesion_limit(MaterialClass::moist_sand).apparent_cohesion_kPa;
  CHECK(c > 0.0);
  CHECK(largest_deviator_at_failure_kPa(MaterialClass::moist_sand, 10.0, 33.0) ==
        Approx(10.0 * (n - 1.0) + 2.0 * c * std::sqrt(n)));
  // No limit where the class sets none.
  CHECK(std::isinf(largest_deviator_at_failure_kPa(MaterialClass::cemented_sand, 10.0, 33.0)));
  CHECK(std::isinf(largest_deviator_at_failure_kPa(MaterialClass::unknown, 10.0, 33.0)));
  // Each class's limit has a source.
  for (const auto k : {MaterialClass::saturated_sand, MaterialClass::moist_sand, MaterialClass::clay})
    CHECK_FALSE(apparent_cohesion_limit(k).source.empty());
}

TEST_CASE("the recordings declare one class or a clear error names the recording at fault", "[diagnosis][plausibility]") {
  using triaxcal::study::calibration::Target;
  const auto recording = [](std::string source, std::string declared) {
    Target t;
    t.source = std::move(source);
    if (!declared.empty()) t.header["material_class"] = std::move(declared);
    return t;
  };
  const std::vector<Target> agreeing = {recording("a.csv", "dry_sand"), recording("b.csv", ""),
                                        recording("c.csv", "dry_sand")};
  CHECK(material_class_of_recordings(agreeing, {0, 1, 2}) == MaterialClass::dry_sand);
  CHECK_FALSE(material_class_of_recordings(agreeing, {1}).has_value());

  const std::vector<Target> disagreeing = {recording("a.csv", "dry_sand"), recording("b.csv", "clay")};
  // Only the fitted tests count: b.csv is not fitted here.
  CHECK(material_class_of_recordings(disagreeing, {0}) == MaterialClass::dry_sand);
  CHECK_THROWS_WITH(material_class_of_recordings(disagreeing, {0, 1}),
                    Catch::Contains("b.csv") && Catch::Contains("clay") && Catch::Contains("a.csv") &&
                        Catch::Contains("dry_sand"));

  const std::vector<Target> misspelt = {recording("a.csv", "dry_sand"), recording("b.csv", "sandy")};
  CHECK_THROWS_WITH(material_class_of_recordings(misspelt, {0, 1}),
                    Catch::Contains("b.csv") && Catch::Contains("sandy") && Catch::Contains("saturated_sand"));
}
