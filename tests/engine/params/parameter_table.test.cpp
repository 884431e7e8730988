#include "engine/params/parameter_table.hpp"

#include <catch2/catch.hpp>
#include <fstream>
#include <set>
#include <sstream>

#include "engine/core/errors.hpp"

using namespace triaxcal::engine;

TEST_CASE("every parameter is declared once with a usable range and default", "[params]") {
  std::set<std::string> keys;
  for (const auto& p : parameter_table()) {
    INFO(p.key);
    CHECK(keys.insert(std::string(p.key)).second);
    CHECK(p.key.find('.') != std::string_view::npos);
    CHECK(!p.meaning.empty());
    if (p.numeric()) {
      CHECK(p.min <= p.default_value);
      CHECK(p.default_value <= p.max);
      CHECK_NOTHROW(check_in_range(p, p.default_value));
    }
    if (p.kind == ParameterKind::choice) CHECK(p.default_value < static_cast<double>(p.choices.size()));
  }
}

TEST_CASE("out-of-range values are refused with the key named", "[params]") {
  const auto& e = parameter("material.poisson_ratio");
  CHECK_THROWS_AS(check_in_range(e, 0.7), InputError);
  CHECK_THROWS_WITH(check_in_range(e, 0.7, "spec.toml:3"), Catch::Matchers::Contains("spec.toml:3") &&
                                                                Catch::Matchers::Contains("material.poisson_ratio"));
  CHECK_THROWS_WITH(check_in_range(parameter("specimen.particle_count"), 10.5), Catch::Matchers::Contains("whole"));
  CHECK_FALSE(find_parameter("material.no_such_key").has_value());
}

TEST_CASE("docs/parameters.md is the table as triaxcal params prints it", "[params]") {
  std::ifstream in(std::string(TRIAXCAL_SOURCE_DIR) + "/docs/parameters.md");
  REQUIRE(in);
  std::stringstream text;
  text << in.rdbuf();
  INFO("regenerate with: triaxcal params, under the file's heading");
  CHECK(text.str().find(parameter_table_markdown()) != std::string::npos);
}
