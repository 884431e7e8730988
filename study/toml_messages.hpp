#pragma once
// Wording shared by the spec and design readers' messages: what a TOML
// value is ("a string"), how it was written, and "did you mean" hints.
#include <algorithm>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <string_view>

#include <toml++/toml.h>

namespace triaxcal::study::detail {

// Levenshtein distance, for "did you mean" on misspelt keys.
std::size_t edit_distance(std::string_view a, std::string_view b);

template <typename Range>
std::string list_of(const Range& names) {
  std::string list;
  for (const auto& c : names) list += (list.empty() ? "" : ", ") + std::string(c);
  return list;
}

// "(did you mean X?)" when one candidate is close, else "(one of: ...)".
template <typename Range>
std::string suggestion(std::string_view given, const Range& candidates) {
  std::string_view best;
  std::size_t best_distance = std::numeric_limits<std::size_t>::max();
  for (const auto& c : candidates) {
    const std::size_t d = edit_distance(given, c);
    if (d < best_distance) best_distance = d, best = c;
  }
  if (!best.empty() && (best.starts_with(given) || given.starts_with(best) ||
                        best_distance <= std::max<std::size_t>(3, given.size() / 3)))
    return "(did you mean " + std::string(best) + "?)";
  return "(one of: " + list_of(candidates) + ")";
}

std::string type_phrase(const toml::node& n);          // "a string", "an array", ...
std::string value_text(const toml::node& n);           // the value as written, strings quoted
std::optional<double> number_of(const toml::node& n);  // a TOML float or integer

}  // namespace triaxcal::study::detail
