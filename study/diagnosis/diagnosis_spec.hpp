#pragma once
// The design's [diagnosis] section (optional; docs/diagnosis.md, "The
// [diagnosis] keys"):
//   [diagnosis]
//   candidates = ["rolling_resistance", "cohesion"]   # default: the whole catalog
//   budget_runs = 200        # all DEM runs of the diagnosis, base calibration included
//   leading = 2              # candidates re-calibrated
//   replicate_seeds = 3      # packings that judge every model (at least 2)
//   material_class = "saturated_sand"   # default: the recordings' header, else unknown
//   # the thresholds (decision_rules.hpp), defaults shown:
//   min_score = 0.15
//   significance = 0.05
//   packing_quantile = 0.95
//   min_relative_gain = 0.1
//   min_strength = 0.1
//   signature_share = 0.5
//   plausibility_pressure_kPa = 10.0
#include <optional>
#include <string>
#include <vector>

#include "study/design.hpp"
#include "study/diagnosis/decision_rules.hpp"
#include "study/diagnosis/material_class.hpp"

namespace triaxcal::study::diagnosis {

struct DiagnosisSpec {
  std::vector<std::string> candidates;  // catalog names, in catalog order
  int budget_runs = 200;
  int leading = 2;
  // The replicate packings (seeds the search never saw) at which base and
  // candidates are judged: three, the fewest for which the paired t test
  // has two degrees of freedom (t_{0.95} = 2.92; with two pairs it is 6.31,
  // and only huge gains pass).
  int replicate_seeds = 3;
  std::optional<MaterialClass> material_class;  // nullopt: from the recordings' headers, else unknown
  DecisionRules rules;
};

// Reads [diagnosis] (absent: defaults). Throws engine::InputError naming the
// file, line and key at fault (unknown key, unknown candidate name with the
// catalog's names, unknown material class with the classes, values out of
// range).
DiagnosisSpec read_diagnosis_spec(const Design& design);

}  // namespace triaxcal::study::diagnosis
