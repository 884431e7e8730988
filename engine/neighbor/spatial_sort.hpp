#pragma once
// Reorders particles so that neighbours in space are neighbours in memory
// (cells of one particle diameter, visited in z-y-x order): the contact
// loop then reads mostly cached data. Identity is kept in Particles::id.
#include "engine/core/particles.hpp"

namespace triaxcal::engine {

void spatial_sort(Particles& p);

}  // namespace triaxcal::engine
