#pragma once
// Uniform cell grid over the particles' bounding box: each particle is
// binned once (counting sort), and candidate neighbours of a particle are
// the particles of its own and the 26 surrounding cells.
#include <array>
#include <cstdint>
#include <vector>

#include "engine/core/particles.hpp"

namespace triaxcal::engine {

class CellGrid {
 public:
  // Bins every particle; `cell_size` must be at least the largest
  // interaction range (2 r_max + skin).
  void build(const Particles& p, double cell_size);

  [[nodiscard]] std::uint32_t cell_of(double x, double y, double z) const;
  [[nodiscard]] std::array<int, 3> coords_of(double x, double y, double z) const;
  [[nodiscard]] std::uint32_t index(int ix, int iy, int iz) const {
    return static_cast<std::uint32_t>((iz * dims_[1] + iy) * dims_[0] + ix);
  }
  [[nodiscard]] const std::array<int, 3>& dims() const { return dims_; }

  // Particles of cell c: cell_particles()[cell_start()[c] .. cell_start()[c+1]).
  [[nodiscard]] const std::vector<std::uint32_t>& cell_start() const { return start_; }
  [[nodiscard]] const std::vector<std::uint32_t>& cell_particles() const { return particles_; }

 private:
  double origin_[3] = {0, 0, 0};
  double inv_size_ = 1.0;
  std::array<int, 3> dims_{1, 1, 1};
  std::vector<std::uint32_t> start_;
  std::vector<std::uint32_t> particles_;
};

}  // namespace triaxcal::engine
