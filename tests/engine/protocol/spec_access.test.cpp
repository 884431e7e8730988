#include "engine/protocol/spec_access.hpp"

#include <catch2/catch.hpp>
#include <random>
#include <string>

#include "engine/core/errors.hpp"

using namespace triaxcal::engine;

namespace {

// Values to try for a numeric key: its bounds, its default, interior points.
std::vector<double> probe_values(const ParameterInfo& p) {
  std::vector<double> v = {p.min, p.max, p.default_value};
  if (p.kind == ParameterKind::integer) {
    v.push_back(std::floor((p.min + p.max) / 2.0));
    v.push_back(std::min(p.max, p.min + 1.0));
  } else {
    v.push_back((p.min + p.max) / 2.0);
    v.push_back(p.min + (p.max - p.min) / 3.0);
    v.push_back(p.min + 0.7 * (p.max - p.min));
  }
  return v;
}

}  // namespace

TEST_CASE("every numeric table key round-trips set -> get in its own units", "[spec]") {
  for (const auto& p : parameter_table()) {
    if (!p.numeric()) continue;
    for (const double value : probe_values(p)) {
      INFO(p.key << " = " << value);
      auto spec = TriaxialSpec::from_table_defaults();
      set_parameter(spec, p.key, value);
      CHECK(get_parameter(spec, p.key) == value);
    }
  }
}

TEST_CASE("keys with units round-trip decimal values exactly as typed", "[spec]") {
  // 0.35 mm must come back as 0.35, not 0.35000000000000003: the canonical
  // text and the run key are written from get_parameter.
  std::mt19937_64 rng(42);
  for (const auto& p : parameter_table()) {
    if (p.kind != ParameterKind::real || p.unit.empty()) continue;
    std::uniform_real_distribution<double> u(p.min, std::min(p.max, p.min + 1000.0));
    for (int i = 0; i < 2000; ++i) {
      // A value with three decimals, as a user would type it.
      const double typed = std::stod(std::to_string(std::round(u(rng) * 1000.0) / 1000.0));
      if (typed < p.min || typed > p.max) continue;
      auto spec = TriaxialSpec::from_table_defaults();
      set_parameter(spec, p.key, typed);
      INFO(p.key << " = " << typed);
      REQUIRE(get_parameter(spec, p.key) == typed);
    }
  }
}

TEST_CASE("every choice key round-trips each declared choice", "[spec]") {
  int choice_keys = 0;
  for (const auto& p : parameter_table()) {
    if (p.kind != ParameterKind::choice) continue;
    ++choice_keys;
    for (const auto choice : p.choices) {
      INFO(p.key << " = " << choice);
      auto spec = TriaxialSpec::from_table_defaults();
      set_choice(spec, p.key, choice);
      CHECK(get_choice(spec, p.key) == choice);
    }
  }
  CHECK(choice_keys == 4);
}

TEST_CASE("from_table_defaults reads back as the table's defaults", "[spec]") {
  const auto spec = TriaxialSpec::from_table_defaults();
  for (const auto& p : parameter_table()) {
    INFO(p.key);
    if (p.numeric()) CHECK(get_parameter(spec, p.key) == p.default_value);
    if (p.kind == ParameterKind::choice) CHECK(get_choice(spec, p.key) == p.default_choice());
  }
}

TEST_CASE("set_parameter converts key units to SI", "[spec]") {
  auto spec = TriaxialSpec::from_table_defaults();
  set_parameter(spec, "material.young_modulus_MPa", 123.5);
  CHECK(spec.material.young_modulus == 123.5e6);
  set_parameter(spec, "specimen.diameter_mm", 50.0);
  CHECK(spec.diameter == 0.05);
  set_parameter(spec, "specimen.height_mm", 100.0);
  CHECK(spec.height == 0.1);
  set_parameter(spec, "test.confining_pressure_kPa", 300.0);
  CHECK(spec.confining_pressure == 3.0e5);
  set_parameter(spec, "material.density_kg_m3", 2650.0);
  CHECK(spec.material.density == 2650.0);
  set_parameter(spec, "boundary.servo_max_speed_m_s", 0.5);
  CHECK(spec.servo.max_speed == 0.5);
  set_parameter(spec, "boundary.servo_relaxation", 0.1);
  CHECK(spec.servo.relaxation == 0.1);
  set_parameter(spec, "specimen.particle_count", 5000);
  CHECK(spec.particle_count == 5000);
  set_parameter(spec, "run.seed", 2147483647.0);
  CHECK(spec.seed == 2147483647u);
  set_choice(spec, "material.rolling_model", "cdt");
  CHECK(spec.material.rolling_model == RollingModel::cdt);
  set_choice(spec, "material.rolling_stiffness", "liggghts");
  CHECK(spec.material.rolling_stiffness == RollingStiffness::liggghts);
  set_choice(spec, "specimen.shape", "box");
  CHECK(spec.shape == SpecimenShape::box);
  set_choice(spec, "test.measurement", "global");
  CHECK(spec.measurement == StrainMeasurement::global);
}

TEST_CASE("every unit in the table has an SI conversion", "[spec]") {
  for (const auto& p : parameter_table()) {
    if (p.kind == ParameterKind::table) continue;
    INFO(p.key << " [" << p.unit << "]");
    CHECK_NOTHROW(key_units_to_si(p.unit, 1.0));
  }
  CHECK(key_units_to_si("mm", 0.35) == 0.35 / 1000.0);
  CHECK(si_to_key_units("mm", 0.35 / 1000.0) == 0.35);
  CHECK(si_to_key_units("kPa", 1.0e5) == 100.0);
}

TEST_CASE("spec_access rejects what it cannot set, naming the key", "[spec]") {
  auto spec = TriaxialSpec::from_table_defaults();
  using Catch::Matchers::Contains;
  CHECK_THROWS_WITH(set_parameter(spec, "material.youngs_modulus", 1.0),
                    Contains("material.youngs_modulus"));
  CHECK_THROWS_AS(set_parameter(spec, "material.youngs_modulus", 1.0), InputError);
  CHECK_THROWS_WITH(set_parameter(spec, "material.poisson_ratio", 0.7),
                    Contains("material.poisson_ratio = 0.7 is outside its valid range"));
  CHECK_THROWS_WITH(set_parameter(spec, "specimen.particle_count", 10.5),
                    Contains("specimen.particle_count") && Contains("whole number"));
  CHECK_THROWS_WITH(set_parameter(spec, "material.rolling_model", 1.0),
                    Contains("material.rolling_model is a choice"));
  CHECK_THROWS_WITH(set_parameter(spec, "specimen.psd", 1.0), Contains("specimen.psd is a table"));
  CHECK_THROWS_WITH(get_parameter(spec, "specimen.psd"), Contains("specimen.psd"));
  CHECK_THROWS_WITH(set_choice(spec, "material.rolling_model", "epsd3"),
                    Contains("material.rolling_model = \"epsd3\" is not one of: none, epsd2, cdt"));
  CHECK_THROWS_WITH(set_choice(spec, "material.poisson_ratio", "x"),
                    Contains("material.poisson_ratio is a real number"));
  CHECK_THROWS_AS(get_choice(spec, "run.seed"), InputError);
  // A rejected value leaves the spec as it was.
  CHECK(spec.material.poisson_ratio == default_of("material.poisson_ratio"));
}

namespace {

// Every numeric key's value in its own units, and every choice key's.
std::vector<double> numeric_readings(const TriaxialSpec& spec) {
  std::vector<double> v;
  for (const auto& p : parameter_table())
    if (p.numeric()) v.push_back(get_parameter(spec, p.key));
  return v;
}
std::vector<std::string> choice_readings(const TriaxialSpec& spec) {
  std::vector<std::string> v;
  for (const auto& p : parameter_table())
    if (p.kind == ParameterKind::choice) v.push_back(get_choice(spec, p.key));
  return v;
}

}  // namespace

TEST_CASE("every table key reaches a member of its own through the key map", "[spec]") {
  // Setting one key to a value off its default changes that key's reading
  // and no other: two keys mapped to one member would show here.
  const auto defaults = TriaxialSpec::from_table_defaults();
  const auto numeric_before = numeric_readings(defaults);
  const auto choices_before = choice_readings(defaults);
  std::size_t numeric_index = 0, choice_index = 0;
  for (const auto& p : parameter_table()) {
    INFO(p.key);
    auto spec = defaults;
    auto expected_numeric = numeric_before;
    auto expected_choices = choices_before;
    if (p.numeric()) {
      const double other = p.default_value == p.max ? p.min : p.max;
      set_parameter(spec, p.key, other);
      expected_numeric[numeric_index++] = other;
    } else if (p.kind == ParameterKind::choice) {
      const std::string other(p.choices[(static_cast<std::size_t>(p.default_value) + 1) % p.choices.size()]);
      set_choice(spec, p.key, other);
      expected_choices[choice_index++] = other;
    } else {
      continue;  // the psd table is read by the spec reader, not the key map
    }
    CHECK(numeric_readings(spec) == expected_numeric);
    CHECK(choice_readings(spec) == expected_choices);
  }
  CHECK(numeric_index == numeric_before.size());
  CHECK(choice_index == choices_before.size());
}

TEST_CASE("the key map converts units once: TriaxialSpec's SI initializers read back as the table's defaults",
          "[spec]") {
  // TriaxialSpec's member initializers are written in SI by hand (0.0391 m,
  // 1e5 Pa, 1e8 Pa); read through the key map they must give the table's
  // defaults in the keys' units. A conversion missing or applied twice, or
  // an initializer that drifted from the table, fails here.
  const TriaxialSpec initialized{};
  for (const auto& p : parameter_table()) {
    INFO(p.key);
    if (p.numeric()) CHECK(get_parameter(initialized, p.key) == p.default_value);
    if (p.kind == ParameterKind::choice) CHECK(get_choice(initialized, p.key) == p.default_choice());
  }
}
