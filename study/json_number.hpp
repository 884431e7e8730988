#pragma once
// A double as JSON. JSON has no NaN and no infinities, and nlohmann::json
// would write them as null anyway but only when dumping; converting here
// keeps the in-memory document what is written, whichever JSON type
// (json, ordered_json) the caller builds.
#include <cmath>

#include <nlohmann/json.hpp>

namespace triaxcal::study {

// `value` when finite, else JSON null (NaN: not computed; inf: undefined).
template <typename Json = nlohmann::json>
Json number_or_null(double value) {
  return std::isfinite(value) ? Json(value) : Json(nullptr);
}

}  // namespace triaxcal::study
