#include "engine/neighbor/spatial_sort.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

#include "engine/core/errors.hpp"

namespace triaxcal::engine {
namespace {

// Bits per axis of the quantised centres: 3 x 21 bits fill a 64-bit code,
// and 2^21 cells along the cube's side are far finer than any particle.
constexpr int kBitsPerAxis = 21;

// Spreads the low 21 bits of v so that bit b lands on bit 3b.
std::uint64_t spread_bits(std::uint64_t v) {
  v &= 0x1fffffULL;
  v = (v | (v << 32)) & 0x1f00000000ffffULL;
  v = (v | (v << 16)) & 0x1f0000ff0000ffULL;
  v = (v | (v << 8)) & 0x100f00f00f00f00fULL;
  v = (v | (v << 4)) & 0x10c30c30c30c30c3ULL;
  v = (v | (v << 2)) & 0x1249249249249249ULL;
  return v;
}

}  // namespace

std::vector<std::size_t> spatial_order(const Particles& p) {
  const std::size_t n = p.size();
  const std::vector<double>* c[3] = {&p.x, &p.y, &p.z};
  double lo[3], extent = 0.0;
  for (int d = 0; d < 3; ++d) {
    double lo_d = std::numeric_limits<double>::max(), hi_d = std::numeric_limits<double>::lowest();
    for (std::size_t i = 0; i < n; ++i) {
      const double v = (*c[d])[i];
      // std::min/max would drop a NaN silently: test each coordinate.
      if (!std::isfinite(v)) throw SimulationError("a particle position is not finite (the run diverged)");
      lo_d = std::min(lo_d, v);
      hi_d = std::max(hi_d, v);
    }
    lo[d] = n > 0 ? lo_d : 0.0;
    if (n > 0) extent = std::max(extent, hi_d - lo_d);
  }
  // One scale on all three axes: the curve's blocks are cubes, so a block
  // holds the particles nearest each other in every direction.
  constexpr double kTopCell = static_cast<double>((1U << kBitsPerAxis) - 1);
  const double scale = extent > 0.0 ? kTopCell / extent : 0.0;

  std::vector<std::pair<std::uint64_t, std::size_t>> keyed(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::uint64_t code = 0;
    for (int d = 0; d < 3; ++d) {
      const double q = std::clamp(((*c[d])[i] - lo[d]) * scale, 0.0, kTopCell);
      code |= spread_bits(static_cast<std::uint64_t>(q)) << d;
    }
    keyed[i] = {code, i};
  }
  // Keys are unique (code, then index): any sort gives the same order.
  std::sort(keyed.begin(), keyed.end());
  std::vector<std::size_t> order(n);
  for (std::size_t k = 0; k < n; ++k) order[k] = keyed[k].second;
  return order;
}

void spatial_sort(Particles& p) {
  if (p.size() < 2) return;
  p.permute(spatial_order(p));
}

}  // namespace triaxcal::engine
