#include "engine/protocol/triaxial_cell.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "engine/core/errors.hpp"

namespace triaxcal::engine {
namespace {

const PlaneGeometry& plane(const Simulation& sim, std::size_t w) {
  return std::get<PlaneGeometry>(sim.walls()[w].geometry);
}

Wall plane_wall(std::string name, Vec3 point, Vec3 normal, const ContactCoefficients& c) {
  Wall w;
  w.name = std::move(name);
  w.geometry = PlaneGeometry{point, normal};
  w.coefficients = c;
  return w;
}

}  // namespace

void TriaxialCell::attach_servos(Simulation& sim, double lateral_stress, bool axial_servo,
                                 double axial_stress) const {
  auto& servos = sim.servos();
  servos.clear();
  for (std::size_t w : servo_walls()) servos.push_back({w, lateral_stress, 0.0});
  if (axial_servo) servos.push_back({kTopPlaten, axial_stress, 0.0});
  update_servo_areas(sim);
}

void TriaxialCell::update_servo_areas(Simulation& sim) const {
  for (auto& s : sim.servos())
    s.area = s.wall == kTopPlaten ? cross_section(sim) : wall_area(sim, s.wall);
}

double TriaxialCell::height(const Simulation& sim) const {
  return plane(sim, kTopPlaten).point.z - plane(sim, kBottomPlaten).point.z;
}

double TriaxialCell::confining_stress(const Simulation& sim) const {
  double force = 0.0, area = 0.0;
  for (std::size_t w : servo_walls()) {
    force += sim.walls()[w].normal_force;
    area += wall_area(sim, w);
  }
  return force / area;
}

double TriaxialCell::axial_stress(const Simulation& sim) const {
  const auto& w = sim.walls();
  return 0.5 * (w[kBottomPlaten].normal_force + w[kTopPlaten].normal_force) / cross_section(sim);
}

// --- cylinder --------------------------------------------------------------

CylinderCell::CylinderCell(double radius, double height, int rings)
    : radius_(radius), height_(height), rings_(rings) {
  if (!(radius > 0.0) || !(height > 0.0)) throw InputError("cylinder cell needs a positive radius and height");
  if (rings < 1) throw InputError("boundary.lateral_rings must be at least 1");
}

std::vector<Wall> CylinderCell::make_walls(const ParticleMaterial& particles, const WallMaterial& platens,
                                           const WallMaterial& lateral) const {
  const ContactCoefficients cp = particle_wall_coefficients(particles, platens);
  const ContactCoefficients cl = particle_wall_coefficients(particles, lateral);
  std::vector<Wall> walls;
  walls.push_back(plane_wall("bottom_platen", {0, 0, 0}, {0, 0, 1}, cp));
  walls.push_back(plane_wall("top_platen", {0, 0, height_}, {0, 0, -1}, cp));
  const double h = height_ / rings_;
  for (int k = 0; k < rings_; ++k) {
    Wall w;
    w.name = "ring_" + std::to_string(k + 1);
    // The bands update() keeps current, from the start: the first
    // neighbour list is built with them.
    w.geometry = CylinderGeometry{0.0, 0.0, radius_, k == 0 ? -INFINITY : k * h,
                                  k == rings_ - 1 ? INFINITY : (k + 1) * h, (k + 0.5) * h, 0.5 * h};
    w.coefficients = cl;
    walls.push_back(std::move(w));
  }
  return walls;
}

void CylinderCell::update(Simulation& sim) const {
  const double z0 = plane(sim, kBottomPlaten).point.z;
  const double h = height(sim) / rings_;
  for (int k = 0; k < rings_; ++k) {
    auto& cyl = std::get<CylinderGeometry>(sim.walls()[first_lateral() + static_cast<std::size_t>(k)].geometry);
    // The end rings reach past the platens so that no particle escapes between bands.
    cyl.z_min = k == 0 ? -INFINITY : z0 + k * h;
    cyl.z_max = k == rings_ - 1 ? INFINITY : z0 + (k + 1) * h;
    // One continuous membrane: at each band edge both rings meet at the
    // mean of their radii (CylinderGeometry).
    cyl.z_centre = z0 + (k + 0.5) * h;
    cyl.half_height = 0.5 * h;
    cyl.offset_below = k == 0 ? 0.0 : 0.5 * (ring_radius(sim, k - 1) - cyl.radius);
    cyl.offset_above = k == rings_ - 1 ? 0.0 : 0.5 * (ring_radius(sim, k + 1) - cyl.radius);
  }
  update_servo_areas(sim);
}

double CylinderCell::ring_radius(const Simulation& sim, int k) {
  return std::get<CylinderGeometry>(sim.walls()[first_lateral() + static_cast<std::size_t>(k)].geometry).radius;
}

// The membrane's volume: per ring, two frustums of height h/2 from its
// radius r to the edge radii r + d (CylinderGeometry), pi L (a² + a b + b²) / 3
// each, that is pi (h/2) (r² + r d + d²/3): the cylinder pi r² h plus the
// terms in d (none for a single ring).
double CylinderCell::volume(const Simulation& sim) const {
  const double h = height(sim) / rings_;
  double v = 0.0;
  for (int k = 0; k < rings_; ++k) {
    const double r = ring_radius(sim, k);
    const double below = k == 0 ? 0.0 : 0.5 * (ring_radius(sim, k - 1) - r);
    const double above = k == rings_ - 1 ? 0.0 : 0.5 * (ring_radius(sim, k + 1) - r);
    v += std::numbers::pi * r * r * h +
         std::numbers::pi * 0.5 * h * (r * (below + above) + (below * below + above * above) / 3.0);
  }
  return v;
}

double CylinderCell::wall_area(const Simulation& sim, std::size_t wall) const {
  const int k = static_cast<int>(wall - first_lateral());
  return 2.0 * std::numbers::pi * ring_radius(sim, k) * height(sim) / rings_;
}

double CylinderCell::crossing_distance(const Simulation& sim, std::size_t wall) const {
  if (wall == kBottomPlaten || wall == kTopPlaten) return height(sim);
  return ring_radius(sim, static_cast<int>(wall - first_lateral()));
}

std::vector<std::size_t> CylinderCell::friction_locking_walls() const { return servo_walls(); }

std::vector<double> CylinderCell::lateral_stresses(const Simulation& sim) const {
  std::vector<double> out;
  for (int k = 0; k < rings_; ++k) {
    const std::size_t w = first_lateral() + static_cast<std::size_t>(k);
    out.push_back(sim.walls()[w].normal_force / wall_area(sim, w));
  }
  return out;
}

std::vector<std::size_t> CylinderCell::servo_walls() const {
  std::vector<std::size_t> out;
  for (int k = 0; k < rings_; ++k) out.push_back(first_lateral() + static_cast<std::size_t>(k));
  return out;
}

// --- box -------------------------------------------------------------------

BoxCell::BoxCell(double lx, double ly, double height, double x0, double y0, double z0)
    : lx_(lx), ly_(ly), height_(height), x0_(x0), y0_(y0), z0_(z0) {
  if (!(lx > 0.0) || !(ly > 0.0) || !(height > 0.0)) throw InputError("box cell needs positive sides");
}

std::vector<Wall> BoxCell::make_walls(const ParticleMaterial& particles, const WallMaterial& platens,
                                      const WallMaterial& lateral) const {
  const ContactCoefficients cp = particle_wall_coefficients(particles, platens);
  const ContactCoefficients cl = particle_wall_coefficients(particles, lateral);
  std::vector<Wall> walls;
  walls.push_back(plane_wall("bottom_platen", {0, 0, z0_}, {0, 0, 1}, cp));
  walls.push_back(plane_wall("top_platen", {0, 0, z0_ + height_}, {0, 0, -1}, cp));
  walls.push_back(plane_wall("x_min", {x0_, 0, 0}, {1, 0, 0}, cl));
  walls.push_back(plane_wall("x_max", {x0_ + lx_, 0, 0}, {-1, 0, 0}, cl));
  walls.push_back(plane_wall("y_min", {0, y0_, 0}, {0, 1, 0}, cl));
  walls.push_back(plane_wall("y_max", {0, y0_ + ly_, 0}, {0, -1, 0}, cl));
  return walls;
}

void BoxCell::update(Simulation& sim) const { update_servo_areas(sim); }

double BoxCell::side_x(const Simulation& sim) { return plane(sim, kXMax).point.x - plane(sim, kXMin).point.x; }
double BoxCell::side_y(const Simulation& sim) { return plane(sim, kYMax).point.y - plane(sim, kYMin).point.y; }

double BoxCell::volume(const Simulation& sim) const { return side_x(sim) * side_y(sim) * height(sim); }

double BoxCell::wall_area(const Simulation& sim, std::size_t wall) const {
  return (wall == kXMin || wall == kXMax ? side_y(sim) : side_x(sim)) * height(sim);
}

double BoxCell::crossing_distance(const Simulation& sim, std::size_t wall) const {
  if (wall == kXMin || wall == kXMax) return side_x(sim);
  if (wall == kYMin || wall == kYMax) return side_y(sim);
  return height(sim);
}

std::vector<std::size_t> BoxCell::friction_locking_walls() const {
  return {kBottomPlaten, kTopPlaten, kXMin, kXMax, kYMin, kYMax};
}

double BoxCell::wall_stress(const Simulation& sim, std::size_t wall) const {
  const double area = wall == kBottomPlaten || wall == kTopPlaten ? side_x(sim) * side_y(sim) : wall_area(sim, wall);
  return sim.walls().at(wall).normal_force / area;
}

std::vector<double> BoxCell::lateral_stresses(const Simulation& sim) const {
  std::vector<double> out;
  for (std::size_t w = kXMin; w <= kYMax; ++w) out.push_back(sim.walls()[w].normal_force / wall_area(sim, w));
  return out;
}

std::vector<std::size_t> BoxCell::servo_walls() const { return {kXMax, kYMax}; }

}  // namespace triaxcal::engine
