#pragma once
// Orders particles so that neighbours in space are neighbours in memory:
// the contact loop and the force gather then read mostly cached data.
// The order is the Morton (Z-order) curve through the particles' centres,
// quantised on a cube around their bounding box: every block of 2^k x 2^k
// x 2^k quantisation cells is one contiguous run of indices, at every k, so
// the particles near any particle sit near it in memory whatever the
// specimen's size (a row-by-row cell order puts the layer above a particle
// a whole layer of cells away). Identity is kept in Particles::id.
#include <cstddef>
#include <vector>

#include "engine/core/particles.hpp"

namespace triaxcal::engine {

// The spatial order of the particles as they are now: new index k holds
// old particle order[k]. Ties (equal quantised centres) keep index order,
// so the order is a pure function of the positions. Throws SimulationError
// for a position that is not finite.
[[nodiscard]] std::vector<std::size_t> spatial_order(const Particles& p);

// Reorders the particles into spatial_order.
void spatial_sort(Particles& p);

}  // namespace triaxcal::engine
