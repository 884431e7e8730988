#pragma once
// Straight-line least-squares fits over a range of points: the robust
// derivative the responses use on recorded curves, whose volume gauge moves
// in steps and whose axial strain repeats or steps back (docs/design.md
// section 5; designs/data/dobrany_sand_cid/README.md).
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace triaxcal::engine {

// Slope b of y = a + b x fitted to points [first, last) (ordinary least
// squares: b = sum (x - xm)(y - ym) / sum (x - xm)²). Repeated x values are
// fine; NaN when the x values in the range do not spread (fewer than two
// distinct values), so no division by zero ever happens.
inline double least_squares_slope(const std::vector<double>& x, const std::vector<double>& y,
                                  std::size_t first, std::size_t last) {
  const std::size_t n = last > first ? last - first : 0;
  if (n < 2) return std::numeric_limits<double>::quiet_NaN();
  double xm = 0.0, ym = 0.0;
  for (std::size_t i = first; i < last; ++i) {
    xm += x[i];
    ym += y[i];
  }
  xm /= static_cast<double>(n);
  ym /= static_cast<double>(n);
  double sxx = 0.0, sxy = 0.0;
  for (std::size_t i = first; i < last; ++i) {
    sxx += (x[i] - xm) * (x[i] - xm);
    sxy += (x[i] - xm) * (y[i] - ym);
  }
  if (!(sxx > 0.0)) return std::numeric_limits<double>::quiet_NaN();
  return sxy / sxx;
}

}  // namespace triaxcal::engine
