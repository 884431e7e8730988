#pragma once
// Particle snapshots as legacy VTK polydata (.vtk), for ParaView: points
// with radius, velocity and particle id (use a Glyph filter with spheres
// scaled by radius).
#include <string>

#include "engine/core/particles.hpp"

namespace triaxcal::engine {

void write_vtk_snapshot(const std::string& path, const Particles& p);

}  // namespace triaxcal::engine
