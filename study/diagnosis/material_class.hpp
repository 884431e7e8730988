#pragma once
// What the tested material can show, in macroscopic terms (issue 15, item 3;
// docs/diagnosis.md, "Plausibility"). A diagnosis names a candidate only
// when its fitted model stays within what the declared class of material
// can do: a cohesion that explains a clean sand's curves is a knob, not the
// missing physics.
//
// The class comes from `[diagnosis] material_class` or, when the design does
// not say, from the recordings' `# material_class:` header; `unknown` when
// neither does (nothing is then ruled implausible).
//
// The measure is the same for every catalog entry: the deviator at failure
// q_f of a simulated drained test at a low confining pressure (10 kPa, where
// an intercept dominates the strength) at the fitted values, against the
// largest q_f the class allows there (Mohr-Coulomb in triaxial compression,
// sigma1 = sigma3 N + 2 c sqrt(N), N = (1 + sin phi) / (1 - sin phi)):
//
//   q_allowed = sigma3 (N - 1) + 2 c_class sqrt(N),  phi = phi_cs + 12 deg
//
// phi_cs is the recordings' critical-state angle; 12 deg is the largest
// peak-over-critical excess a sand shows in triaxial compression (Bolton
// 1986, Geotechnique 36(1): phi_peak - phi_cs = 3 I_R with I_R <= 4), so
// phi alone is given its most generous low-pressure value; c_class is the
// intercept the class can show (apparent_cohesion_limit_kPa).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "study/calibration/calibration.hpp"

namespace triaxcal::study::diagnosis {

enum class MaterialClass { saturated_sand, dry_sand, moist_sand, cemented_sand, clay, unknown };

std::string to_string(MaterialClass c);
// nullopt for a name that is not a class.
std::optional<MaterialClass> material_class_from(std::string_view name);
// The names, comma separated, for messages.
std::string material_class_names();

// The class the recordings declare in their `# material_class:` headers:
// nullopt when none does. Throws engine::InputError naming the recording
// when a header is not a class, and naming the recordings and their classes
// when they disagree (one specimen material per diagnosis: a class taken as
// unknown would silently switch the plausibility test off).
std::optional<MaterialClass> material_class_of_recordings(const std::vector<calibration::Target>& targets,
                                                          const std::vector<int>& fitted);

// The effective-stress intercept c' (kPa) a material of the class can show,
// infinite where the class sets no limit (cemented_sand, unknown); with its
// source in words.
struct ClassIntercept {
  double apparent_cohesion_kPa = 0.0;
  std::string source;
};
ClassIntercept apparent_cohesion_limit(MaterialClass c);

// Whether the parameter table's physical ranges of the grains (engine/params/
// parameter_table.cpp: quartz grain contacts' friction, grain shape's
// rolling resistance, quartz's moduli and density, grain impacts'
// restitution) bind a material of the
// class: they do for the four sands, whose grains are quartz-like mineral
// grains whatever their water or cement; not for clay (sheet minerals with
// their own, lower contact friction) nor for unknown, which declares
// nothing. Where they bind, a fitted value whose whole calibration valley
// lies beyond them is implausible (rule c) and cannot give `none`.
bool grain_ranges_apply(MaterialClass c);

// The findings that count against an answer (rule c, and no `none`): of a
// calibration's findings beyond the physical range, those whose whole
// valley lies beyond it, where the class's grains have the table's ranges;
// in words with their numbers for the decision (decision_rules.hpp).
std::vector<std::string> held_beyond_physical_range(MaterialClass c,
                                                    const std::vector<calibration::BeyondPhysicalRange>& beyond);

// Bolton (1986): the largest phi_peak - phi_cs in triaxial compression
// (3 I_R with the relative dilatancy index I_R capped at 4), degrees.
inline constexpr double kLargestPeakExcessDeg = 12.0;

// q_allowed above (kPa) at confining pressure sigma3_kPa for a material of
// critical-state angle phi_cs_deg; infinite when the class sets no limit.
double largest_deviator_at_failure_kPa(MaterialClass c, double sigma3_kPa, double phi_cs_deg);

}  // namespace triaxcal::study::diagnosis
