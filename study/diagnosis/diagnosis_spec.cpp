#include "study/diagnosis/diagnosis_spec.hpp"

#include <algorithm>
#include <array>
#include <fmt/core.h>

#include "study/design_reader.hpp"
#include "study/diagnosis/catalog.hpp"

namespace triaxcal::study::diagnosis {
namespace {

constexpr std::array kKeys{"candidates",       "budget_runs",         "leading",          "replicate_seeds",
                           "material_class",   "min_score",           "significance",     "packing_quantile",
                           "min_relative_gain", "min_strength",       "signature_share",  "plausibility_pressure_kPa"};

// The threshold a numeric key sets, with its admissible range.
struct Threshold {
  const char* key;
  double DecisionRules::*field;
  double lower, upper;
  bool lower_open, upper_open;  // an open end excludes the bound itself
};
constexpr std::array kThresholds{
    Threshold{"min_score", &DecisionRules::min_score, 0.0, 1.0, false, false},
    Threshold{"significance", &DecisionRules::significance, 0.0, 0.5, true, false},
    Threshold{"packing_quantile", &DecisionRules::packing_quantile, 0.5, 1.0, true, true},
    Threshold{"min_relative_gain", &DecisionRules::min_relative_gain, 0.0, 1.0, false, false},
    Threshold{"min_strength", &DecisionRules::min_strength, 0.0, 10.0, false, false},
    Threshold{"signature_share", &DecisionRules::signature_share, 0.0, 1.0, true, false},
    Threshold{"plausibility_pressure_kPa", &DecisionRules::plausibility_pressure_kPa, 0.0, 1.0e5, true, false},
};

}  // namespace

DiagnosisSpec read_diagnosis_spec(const Design& design) {
  DiagnosisSpec s;
  for (const auto& c : catalog()) s.candidates.push_back(c.name);
  const toml::node* node = design.extra.get("diagnosis");
  if (node == nullptr) return s;
  const detail::Locator where(design.path.empty() ? design.name : design.path);
  if (!node->is_table()) where.fail(node->source(), "diagnosis must be a table");
  for (const auto& [k, v] : *node->as_table()) {
    const std::string key(k.str());
    if (std::find(kKeys.begin(), kKeys.end(), key) == kKeys.end())
      where.fail(v.source(), fmt::format("diagnosis.{}: unknown key {}", key, detail::suggestion(key, kKeys)));
    if (key == "candidates") {
      const auto* a = v.as_array();
      if (a == nullptr || a->empty()) where.fail(v.source(), "diagnosis.candidates must be a non-empty list of catalog names");
      std::vector<std::string> names;
      for (const auto& e : *a) {
        const auto* str = e.as_string();
        if (str == nullptr || find_candidate(str->get()) == nullptr)
          where.fail(detail::located(e, v), fmt::format("diagnosis.candidates: {} is not in the catalog ({})",
                                                        detail::value_text(e), candidate_names()));
        names.push_back(str->get());
      }
      s.candidates.clear();
      for (const auto& c : catalog())  // catalog order, once each
        if (std::find(names.begin(), names.end(), c.name) != names.end()) s.candidates.push_back(c.name);
    } else if (key == "material_class") {
      const auto* str = v.as_string();
      const auto c = str ? material_class_from(str->get()) : std::nullopt;
      if (!c)
        where.fail(v.source(), fmt::format("diagnosis.material_class: {} is not a material class ({})",
                                           detail::value_text(v), material_class_names()));
      s.material_class = *c;
    } else if (key == "budget_runs" || key == "leading" || key == "replicate_seeds") {
      const auto* i = v.as_integer();
      const long long least = key == "replicate_seeds" ? 2 : 1;
      if (i == nullptr || i->get() < least || i->get() > 1000000)
        where.fail(v.source(), fmt::format("diagnosis.{}: {} must be an integer of at least {}", key,
                                           detail::value_text(v), least));
      (key == "leading" ? s.leading : key == "budget_runs" ? s.budget_runs : s.replicate_seeds) =
          static_cast<int>(i->get());
    } else {
      const auto t = std::find_if(kThresholds.begin(), kThresholds.end(), [&](const Threshold& x) { return x.key == key; });
      const auto x = detail::number_of(v);
      const bool above = x && (t->lower_open ? *x > t->lower : *x >= t->lower);
      const bool below = x && (t->upper_open ? *x < t->upper : *x <= t->upper);
      if (!x || !above || !below)
        where.fail(v.source(), fmt::format("diagnosis.{}: {} must be a number in {}{:g}, {:g}{}", key,
                                           detail::value_text(v), t->lower_open ? "(" : "[", t->lower, t->upper,
                                           t->upper_open ? ")" : "]"));
      s.rules.*(t->field) = *x;
    }
  }
  return s;
}

}  // namespace triaxcal::study::diagnosis
