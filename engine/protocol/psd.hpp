#pragma once
// Particle size distributions: a grading curve (diameter, fraction passing
// by mass) sampled into particle diameters whose mass distribution follows
// the curve, then scaled up to fill a specimen with a set particle count.
#include <cstdint>
#include <random>
#include <vector>

#include "engine/protocol/triaxial_spec.hpp"

namespace triaxcal::engine {

// Throws InputError unless the rows are usable: at least two, diameters
// strictly ascending and positive, fractions non-decreasing in [0, 1],
// starting below and ending at 1.
void validate_psd(const std::vector<PsdPoint>& psd);

// Diameter at a fraction passing (by mass), interpolated linearly in the
// grading curve: d50 is diameter_at_fraction(psd, 0.5).
double diameter_at_fraction(const std::vector<PsdPoint>& psd, double fraction);

// Draws `count` diameters whose mass distribution is the grading curve.
// Between two rows the curve's mass density is uniform in d, so the number
// density there is proportional to 1/d³ (a particle of diameter d weighs
// ~d³); each row interval is chosen with its share of the number, then d is
// drawn by inverting the 1/d³ distribution on it.
std::vector<double> sample_diameters(const std::vector<PsdPoint>& psd, std::size_t count,
                                     std::mt19937_64& rng);

// Mass-median diameter of a set of spheres: half the total mass is in
// spheres of this diameter or smaller (d50 of the grading by mass).
double mass_median_diameter(std::vector<double> diameters);

}  // namespace triaxcal::engine
