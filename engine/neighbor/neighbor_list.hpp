#pragma once
// Verlet neighbour list with a skin (half list: each pair once, i < j),
// in compressed-row form sorted by i then j, with the per-contact history
// stored beside each pair and carried over when the list is rebuilt.
//
// The list is rebuilt when any particle has moved more than half the skin
// since the last build, so no pair can come into contact unseen.
#include <cstdint>
#include <vector>

#include "engine/contact/contact_law.hpp"
#include "engine/contact/pair_kernel.hpp"
#include "engine/core/particles.hpp"
#include "engine/neighbor/cell_grid.hpp"

namespace triaxcal::engine {

class NeighborList {
 public:
  // Pairs whose surface gap is below `skin`. History of pairs present in
  // the previous list is kept; new pairs start with none.
  void build(const Particles& p, double skin, int threads);

  // Largest displacement of any particle since the last build [m].
  [[nodiscard]] double max_displacement(const Particles& p, int threads) const;

  [[nodiscard]] std::size_t pair_count() const { return partner_.size(); }
  [[nodiscard]] std::size_t particle_count() const { return offset_.empty() ? 0 : offset_.size() - 1; }
  [[nodiscard]] std::uint64_t builds() const { return builds_; }

  // Pairs with i as first member: indices offset()[i] .. offset()[i+1].
  [[nodiscard]] const std::vector<std::uint32_t>& offset() const { return offset_; }
  [[nodiscard]] const std::vector<std::uint32_t>& first() const { return first_; }
  [[nodiscard]] const std::vector<std::uint32_t>& partner() const { return partner_; }

  // Per-pair contact history, structure of arrays (for the pair kernel).
  [[nodiscard]] PairHistoryArrays history_arrays();
  [[nodiscard]] ContactHistory history(std::size_t k) const {
    return {{sx_[k], sy_[k], sz_[k]}, {mx_[k], my_[k], mz_[k]}};
  }

  // Pairs with i as second member, ascending pair index:
  // reverse_pair()[reverse_offset()[i] .. reverse_offset()[i+1]].
  [[nodiscard]] const std::vector<std::uint32_t>& reverse_offset() const { return rev_offset_; }
  [[nodiscard]] const std::vector<std::uint32_t>& reverse_pair() const { return rev_pair_; }

 private:
  CellGrid grid_;
  std::vector<std::uint32_t> offset_, first_, partner_;
  std::vector<double> sx_, sy_, sz_, mx_, my_, mz_;
  std::vector<std::uint32_t> rev_offset_, rev_pair_;
  std::vector<double> x0_, y0_, z0_;
  std::uint64_t builds_ = 0;
};

}  // namespace triaxcal::engine
