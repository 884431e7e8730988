// The spatial order (engine/neighbor/spatial_sort.hpp): a pure function of
// the positions, and the Morton property its locality rests on, that every
// aligned block of the curve is one contiguous run of indices.
#include "engine/neighbor/spatial_sort.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <vector>

#include <catch2/catch.hpp>

#include "engine/core/errors.hpp"
#include "tests/support/split_mix64.hpp"

using namespace triaxcal::engine;
using triaxcal::test_support::SplitMix64;

namespace {

// A side x side x side lattice of spacing 1 mm, stored in a scrambled order
// (the lattice coordinates of particle i are lattice[i]).
struct Lattice {
  Particles particles;
  std::vector<std::array<int, 3>> coords;
};

Lattice scrambled_lattice(int side) {
  std::vector<std::array<int, 3>> coords;
  for (int z = 0; z < side; ++z)
    for (int y = 0; y < side; ++y)
      for (int x = 0; x < side; ++x) coords.push_back({x, y, z});
  SplitMix64 rng{7};
  for (std::size_t k = coords.size() - 1; k > 0; --k) std::swap(coords[k], coords[rng.next() % (k + 1)]);
  Lattice out;
  for (const auto& c : coords) out.particles.add({1e-3 * c[0], 1e-3 * c[1], 1e-3 * c[2]}, 0.4e-3, 2650.0);
  out.coords = coords;
  return out;
}

}  // namespace

TEST_CASE("spatial order is a permutation that depends on the positions only", "[neighbor]") {
  Lattice a = scrambled_lattice(8);
  const auto order = spatial_order(a.particles);
  std::vector<std::size_t> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  std::vector<std::size_t> identity(order.size());
  std::iota(identity.begin(), identity.end(), 0);
  REQUIRE(sorted == identity);

  // The same particles in another storage order land in the same spatial
  // order: the sorted positions agree one for one, and so do the ids,
  // which travel with their particles.
  Particles b = a.particles;
  std::vector<std::size_t> reversed(identity.rbegin(), identity.rend());
  b.permute(reversed);
  Particles sa = a.particles, sb = b;
  spatial_sort(sa);
  spatial_sort(sb);
  CHECK(sa.x == sb.x);
  CHECK(sa.y == sb.y);
  CHECK(sa.z == sb.z);
  CHECK(sa.id == sb.id);
  CHECK(sa.id != a.particles.id);  // the scrambled storage order was changed
}

TEST_CASE("every aligned block of the spatial order is one contiguous run of indices", "[neighbor]") {
  constexpr int side = 16;
  Lattice l = scrambled_lattice(side);
  const auto order = spatial_order(l.particles);
  // Blocks of 2 x 2 x 2, 4 x 4 x 4 and 8 x 8 x 8 lattice sites: the k-th
  // run of block^3 sorted particles is exactly one block.
  for (const int block : {2, 4, 8}) {
    const std::size_t per_block = static_cast<std::size_t>(block * block * block);
    for (std::size_t start = 0; start < order.size(); start += per_block) {
      const auto& c0 = l.coords[order[start]];
      for (std::size_t k = start; k < start + per_block; ++k) {
        const auto& c = l.coords[order[k]];
        for (int d = 0; d < 3; ++d) REQUIRE(c[static_cast<std::size_t>(d)] / block == c0[static_cast<std::size_t>(d)] / block);
      }
    }
  }
}

TEST_CASE("spatial order refuses a position that is not finite", "[neighbor]") {
  Lattice l = scrambled_lattice(3);
  l.particles.y[5] = std::nan("");
  CHECK_THROWS_AS(spatial_order(l.particles), SimulationError);
}
