#include "engine/neighbor/spatial_sort.hpp"

#include <algorithm>
#include <numeric>

#include "engine/neighbor/cell_grid.hpp"

namespace triaxcal::engine {

void spatial_sort(Particles& p) {
  if (p.size() < 2) return;
  double r_max = 0.0;
  for (double r : p.radius) r_max = std::max(r_max, r);
  CellGrid grid;
  grid.build(p, 2.0 * r_max);
  // The grid's counting sort already lists particles cell by cell.
  const auto& order32 = grid.cell_particles();
  std::vector<std::size_t> order(order32.begin(), order32.end());
  p.permute(order);
}

}  // namespace triaxcal::engine
