#include "engine/neighbor/cell_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/core/errors.hpp"

namespace triaxcal::engine {

void CellGrid::build(const Particles& p, double cell_size) {
  const std::size_t n = p.size();
  double lo[3] = {std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
                  std::numeric_limits<double>::max()};
  double hi[3] = {std::numeric_limits<double>::lowest(), std::numeric_limits<double>::lowest(),
                  std::numeric_limits<double>::lowest()};
  const std::vector<double>* c[3] = {&p.x, &p.y, &p.z};
  for (int d = 0; d < 3; ++d)
    for (std::size_t i = 0; i < n; ++i) {
      const double v = (*c[d])[i];
      // std::min/max would drop a NaN silently: test each coordinate.
      if (!std::isfinite(v)) throw SimulationError("a particle position is not finite (the run diverged)");
      lo[d] = std::min(lo[d], v);
      hi[d] = std::max(hi[d], v);
    }
  if (n == 0) lo[0] = lo[1] = lo[2] = hi[0] = hi[1] = hi[2] = 0.0;
  inv_size_ = 1.0 / cell_size;
  constexpr long kMaxCells = 1L << 24;  // keeps the grid's memory bounded
  long total = 1;
  for (int d = 0; d < 3; ++d) {
    if (!std::isfinite(lo[d]) || !std::isfinite(hi[d]))
      throw SimulationError("a particle position is not finite (the run diverged)");
    origin_[d] = lo[d];
    dims_[d] = std::max(1, static_cast<int>(std::floor((hi[d] - lo[d]) * inv_size_)) + 1);
    total *= dims_[d];
  }
  if (total > kMaxCells)
    throw SimulationError("particles spread over too large a region (a particle escaped?)");

  // Counting sort of particles by cell: ascending particle index within a cell.
  std::vector<std::uint32_t> cell(n);
  start_.assign(static_cast<std::size_t>(total) + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    cell[i] = cell_of(p.x[i], p.y[i], p.z[i]);
    ++start_[cell[i] + 1];
  }
  for (std::size_t k = 1; k < start_.size(); ++k) start_[k] += start_[k - 1];
  particles_.resize(n);
  std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) particles_[fill[cell[i]]++] = static_cast<std::uint32_t>(i);
}

std::array<int, 3> CellGrid::coords_of(double x, double y, double z) const {
  const double v[3] = {x, y, z};
  std::array<int, 3> out{};
  for (int d = 0; d < 3; ++d)
    out[d] = std::clamp(static_cast<int>((v[d] - origin_[d]) * inv_size_), 0, dims_[d] - 1);
  return out;
}

std::uint32_t CellGrid::cell_of(double x, double y, double z) const {
  const auto c = coords_of(x, y, z);
  return index(c[0], c[1], c[2]);
}

}  // namespace triaxcal::engine
