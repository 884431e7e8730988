// [diagnosis] keys (diagnosis_spec.hpp): the thresholds are read from the
// design, each with its documented default.
#include <catch2/catch.hpp>

#include <fmt/core.h>

#include "engine/core/errors.hpp"
#include "study/design.hpp"
#include "study/diagnosis/diagnosis_spec.hpp"

using namespace triaxcal;
using namespace triaxcal::study;

namespace {
Design design_with(const std::string& diagnosis_section) {
  return design_from_text(fmt::format("[study]\nname = \"d\"\nkind = \"diagnose\"\nseeds = [1]\n"
                                      "[base.specimen]\npsd = [[0.25, 0.0], [0.5, 1.0]]\n{}",
                                      diagnosis_section),
                          "d.toml");
}
}  // namespace

TEST_CASE("[diagnosis] thresholds: defaults when absent, the design's values when given", "[diagnosis][rules]") {
  const auto defaults = diagnosis::read_diagnosis_spec(design_with(""));
  CHECK(defaults.replicate_seeds == 3);
  CHECK_FALSE(defaults.material_class.has_value());
  CHECK(defaults.rules.significance == 0.05);
  CHECK(defaults.rules.packing_quantile == 0.95);
  CHECK(defaults.rules.min_relative_gain == 0.1);
  CHECK(defaults.rules.min_strength == 0.1);
  CHECK(defaults.rules.min_score == 0.15);
  CHECK(defaults.rules.signature_share == 0.5);
  CHECK(defaults.rules.plausibility_pressure_kPa == 10.0);

  const auto given = diagnosis::read_diagnosis_spec(design_with(R"([diagnosis]
replicate_seeds = 4
material_class = "saturated_sand"
significance = 0.01
packing_quantile = 0.99
min_relative_gain = 0.2
min_strength = 0.3
min_score = 0.25
signature_share = 0.7
plausibility_pressure_kPa = 20
)"));
  CHECK(given.replicate_seeds == 4);
  CHECK(given.material_class == diagnosis::MaterialClass::saturated_sand);
  CHECK(given.rules.significance == 0.01);
  CHECK(given.rules.packing_quantile == 0.99);
  CHECK(given.rules.min_relative_gain == 0.2);
  CHECK(given.rules.min_strength == 0.3);
  CHECK(given.rules.min_score == 0.25);
  CHECK(given.rules.signature_share == 0.7);
  CHECK(given.rules.plausibility_pressure_kPa == 20.0);
}

TEST_CASE("[diagnosis] refuses a material class, a seed count or a threshold it cannot use", "[diagnosis][rules]") {
  CHECK_THROWS_WITH(diagnosis::read_diagnosis_spec(design_with("[diagnosis]\nmaterial_class = \"sandy\"\n")),
                    Catch::Contains("d.toml:") && Catch::Contains("sandy") && Catch::Contains("cemented_sand"));
  CHECK_THROWS_WITH(diagnosis::read_diagnosis_spec(design_with("[diagnosis]\nreplicate_seeds = 1\n")),
                    Catch::Contains("replicate_seeds") && Catch::Contains("at least 2"));
  CHECK_THROWS_WITH(diagnosis::read_diagnosis_spec(design_with("[diagnosis]\nsignificance = 0.0\n")),
                    Catch::Contains("significance"));
  CHECK_THROWS_WITH(diagnosis::read_diagnosis_spec(design_with("[diagnosis]\npacking_quantile = 1.5\n")),
                    Catch::Contains("packing_quantile"));
  // The chi-squared quantile at 1 is infinite: every diagnosis would read
  // "no packing scatter measured".
  CHECK_THROWS_WITH(diagnosis::read_diagnosis_spec(design_with("[diagnosis]\npacking_quantile = 1.0\n")),
                    Catch::Contains("packing_quantile") && Catch::Contains("(0.5, 1)"));
  CHECK(diagnosis::read_diagnosis_spec(design_with("[diagnosis]\npacking_quantile = 0.999\n")).rules.packing_quantile ==
        0.999);
  CHECK_THROWS_WITH(diagnosis::read_diagnosis_spec(design_with("[diagnosis]\nnone_ratio = 0.8\n")),
                    Catch::Contains("diagnosis.none_ratio"));
}
