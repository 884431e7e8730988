#include "study/diagnosis/material_class.hpp"

#include <fmt/core.h>

#include "engine/core/errors.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <numbers>

namespace triaxcal::study::diagnosis {
namespace {

constexpr std::array<std::pair<MaterialClass, std::string_view>, 6> kNames{{
    {MaterialClass::saturated_sand, "saturated_sand"},
    {MaterialClass::dry_sand, "dry_sand"},
    {MaterialClass::moist_sand, "moist_sand"},
    {MaterialClass::cemented_sand, "cemented_sand"},
    {MaterialClass::clay, "clay"},
    {MaterialClass::unknown, "unknown"},
}};

constexpr double kNoLimit = std::numeric_limits<double>::infinity();

}  // namespace

std::string to_string(MaterialClass c) {
  for (const auto& [k, name] : kNames)
    if (k == c) return std::string(name);
  return "unknown";
}

std::optional<MaterialClass> material_class_from(std::string_view name) {
  for (const auto& [k, n] : kNames)
    if (n == name) return k;
  return std::nullopt;
}

std::string material_class_names() {
  std::string out;
  for (const auto& [k, name] : kNames) out += (out.empty() ? "" : ", ") + std::string(name);
  return out;
}

bool grain_ranges_apply(MaterialClass c) {
  switch (c) {
    case MaterialClass::saturated_sand:
    case MaterialClass::dry_sand:
    case MaterialClass::moist_sand:
    case MaterialClass::cemented_sand:
      return true;
    case MaterialClass::clay:
    case MaterialClass::unknown:
      return false;
  }
  return false;
}

std::vector<std::string> held_beyond_physical_range(MaterialClass c,
                                                    const std::vector<calibration::BeyondPhysicalRange>& beyond) {
  std::vector<std::string> out;
  if (!grain_ranges_apply(c)) return out;
  for (const auto& b : beyond)
    if (b.whole_valley_beyond && b.valley)
      out.push_back(fmt::format("{} = {:.4g} (valley {:.4g} to {:.4g}), beyond the physical range {:g} to {:g} of {}'s "
                                "grains ({})",
                                b.key, b.value, (*b.valley)[0], (*b.valley)[1], b.physical_min, b.physical_max,
                                to_string(c), b.source));
  return out;
}

ClassIntercept apparent_cohesion_limit(MaterialClass c) {
  switch (c) {
    case MaterialClass::saturated_sand:
      return {0.0, "a clean saturated sand tested drained has no effective cohesion: its strength is phi' alone "
                   "(Terzaghi's effective stress; Bolton 1986, Geotechnique 36(1))"};
    case MaterialClass::dry_sand:
      return {0.0, "a clean dry sand has no cohesion: no water, no suction, its strength is phi' alone (Bolton 1986, "
                   "Geotechnique 36(1))"};
    case MaterialClass::moist_sand:
      return {5.0, "capillary suction gives a moist sand an apparent cohesion of a few kPa at most (suction stress of "
                   "sands about 1-5 kPa: Lu & Likos 2006, J. Geotech. Geoenviron. Eng. 132(2))"};
    case MaterialClass::cemented_sand:
      return {kNoLimit, "cementation gives intercepts from a few kPa to several hundred kPa (Clough, Sitar, Bachus & "
                        "Rad 1981, J. Geotech. Eng. Div. 107(6)): no limit"};
    case MaterialClass::clay:
      return {25.0, "the effective cohesion of clays is small, about 0 for normally consolidated clays and up to "
                    "about 15-25 kPa for stiff overconsolidated ones (Skempton 1964, Geotechnique 14(2): London "
                    "Clay c' about 15 kPa peak)"};
    case MaterialClass::unknown:
      break;
  }
  return {kNoLimit, "the material class is not declared: nothing is ruled out"};
}

double largest_deviator_at_failure_kPa(MaterialClass c, double sigma3_kPa, double phi_cs_deg) {
  const double cohesion = apparent_cohesion_limit(c).apparent_cohesion_kPa;
  if (!std::isfinite(cohesion) || !std::isfinite(phi_cs_deg)) return kNoLimit;
  const double phi = (phi_cs_deg + kLargestPeakExcessDeg) * std::numbers::pi / 180.0;
  const double n = (1.0 + std::sin(phi)) / (1.0 - std::sin(phi));
  return sigma3_kPa * (n - 1.0) + 2.0 * cohesion * std::sqrt(n);
}

std::optional<MaterialClass> material_class_of_recordings(const std::vector<calibration::Target>& targets,
                                                          const std::vector<int>& fitted) {
  std::optional<MaterialClass> found;
  std::string found_in;
  for (int t : fitted) {
    const auto& target = targets.at(static_cast<std::size_t>(t));
    const auto it = target.header.find("material_class");
    if (it == target.header.end()) continue;
    const auto c = material_class_from(it->second);
    if (!c)
      throw engine::InputError(fmt::format("{}: header material_class: {} is not a material class ({})", target.source,
                                           it->second, material_class_names()));
    if (found && *found != *c)
      throw engine::InputError(fmt::format(
          "{}: header material_class: {} disagrees with {} in {}: the recordings of one diagnosis are of one "
          "material (or set [diagnosis] material_class)",
          target.source, it->second, to_string(*found), found_in));
    if (!found) found_in = target.source;
    found = c;
  }
  return found;
}

}  // namespace triaxcal::study::diagnosis
