#pragma once
// A cuboid cell: six plane walls around a box specimen, the axis along z.
// Bottom platen (z_min) and the x_min, y_min walls are fixed; the top
// platen (z_max) is driven; the x_max and y_max walls are servo-controlled
// to hold the confining stress on their current loaded area. This is the
// geometry both triaxcal and LIGGGHTS can express (peer comparisons).
#include <array>

#include "engine/contact/materials.hpp"
#include "engine/sim/simulation.hpp"

namespace triaxcal::engine {

enum BoxWall : std::size_t { x_min = 0, x_max, y_min, y_max, z_min, z_max, box_wall_count };

struct BoxBounds {
  double lo[3];
  double hi[3];
};

// The six walls, in BoxWall order.
std::vector<Wall> make_box_walls(const BoxBounds& b, const ParticleMaterial& particles,
                                 const WallMaterial& platens, const WallMaterial& lateral);

// Current bounds from the wall positions.
BoxBounds box_bounds(const Simulation& sim);

// Servos on x_max and y_max at `confining_stress` [Pa].
void attach_lateral_servos(Simulation& sim, double confining_stress);

// Updates the servos' loaded areas from the current bounds; call before each step.
void update_lateral_servo_areas(Simulation& sim);

// Stresses on the walls [Pa], compressive positive: {sigma_x, sigma_y, sigma_z}
// from the x_max, y_max and z_max walls' normal forces.
std::array<double, 3> box_wall_stresses(const Simulation& sim);

}  // namespace triaxcal::engine
