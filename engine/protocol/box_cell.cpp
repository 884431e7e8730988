#include "engine/protocol/box_cell.hpp"

#include <string>

namespace triaxcal::engine {

std::vector<Wall> make_box_walls(const BoxBounds& b, const ParticleMaterial& particles,
                                 const WallMaterial& platens, const WallMaterial& lateral) {
  const ContactCoefficients side = particle_wall_coefficients(particles, lateral);
  const ContactCoefficients platen = particle_wall_coefficients(particles, platens);
  const char* names[6] = {"x_min", "x_max", "y_min", "y_max", "z_min", "z_max"};
  std::vector<Wall> walls(box_wall_count);
  for (int d = 0; d < 3; ++d)
    for (int side_hi = 0; side_hi < 2; ++side_hi) {
      Wall& w = walls[static_cast<std::size_t>(2 * d + side_hi)];
      w.name = names[2 * d + side_hi];
      Vec3 point{0, 0, 0}, normal{0, 0, 0};
      double* pc[3] = {&point.x, &point.y, &point.z};
      double* nc[3] = {&normal.x, &normal.y, &normal.z};
      *pc[d] = side_hi ? b.hi[d] : b.lo[d];
      *nc[d] = side_hi ? -1.0 : 1.0;  // normals point into the box
      w.geometry = PlaneGeometry{point, normal};
      w.coefficients = d == 2 ? platen : side;
    }
  return walls;
}

namespace {
double coordinate(const Wall& w, int d) {
  const auto& pl = std::get<PlaneGeometry>(w.geometry);
  return d == 0 ? pl.point.x : (d == 1 ? pl.point.y : pl.point.z);
}
}  // namespace

BoxBounds box_bounds(const Simulation& sim) {
  const auto& w = sim.walls();
  BoxBounds b{};
  for (int d = 0; d < 3; ++d) {
    b.lo[d] = coordinate(w[static_cast<std::size_t>(2 * d)], d);
    b.hi[d] = coordinate(w[static_cast<std::size_t>(2 * d + 1)], d);
  }
  return b;
}

void attach_lateral_servos(Simulation& sim, double confining_stress) {
  sim.servos().push_back({x_max, confining_stress, 0.0});
  sim.servos().push_back({y_max, confining_stress, 0.0});
  update_lateral_servo_areas(sim);
}

void update_lateral_servo_areas(Simulation& sim) {
  const BoxBounds b = box_bounds(sim);
  const double lx = b.hi[0] - b.lo[0], ly = b.hi[1] - b.lo[1], lz = b.hi[2] - b.lo[2];
  for (auto& s : sim.servos()) {
    if (s.wall == x_max) s.area = ly * lz;
    if (s.wall == y_max) s.area = lx * lz;
  }
}

std::array<double, 3> box_wall_stresses(const Simulation& sim) {
  const BoxBounds b = box_bounds(sim);
  const double lx = b.hi[0] - b.lo[0], ly = b.hi[1] - b.lo[1], lz = b.hi[2] - b.lo[2];
  const auto& w = sim.walls();
  return {w[x_max].normal_force / (ly * lz), w[y_max].normal_force / (lx * lz),
          w[z_max].normal_force / (lx * ly)};
}

}  // namespace triaxcal::engine
