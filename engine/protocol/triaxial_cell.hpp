#pragma once
// The cell around a triaxial specimen: two platens along z and a lateral
// boundary, each lateral wall (or ring) servo-controlled to the confining
// stress. Wall 0 is the bottom platen (fixed), wall 1 the top platen
// (servo-controlled in consolidation, driven in shear); the lateral walls
// follow. CylinderCell and BoxCell are the two shapes.
#include <memory>
#include <vector>

#include "engine/contact/materials.hpp"
#include "engine/sim/simulation.hpp"

namespace triaxcal::engine {

inline constexpr std::size_t kBottomPlaten = 0;
inline constexpr std::size_t kTopPlaten = 1;

class TriaxialCell {
 public:
  virtual ~TriaxialCell() = default;

  // The walls, platens first, in their initial positions.
  [[nodiscard]] virtual std::vector<Wall> make_walls(const ParticleMaterial& particles,
                                                     const WallMaterial& platens,
                                                     const WallMaterial& lateral) const = 0;

  // Keeps wall extents and servo areas current; call before every step.
  virtual void update(Simulation& sim) const = 0;

  // Servos on the lateral walls at `lateral_stress`, and on the top
  // platen at `axial_stress` when `axial_servo` (consolidation). Replaces
  // any servo attached before.
  void attach_servos(Simulation& sim, double lateral_stress, bool axial_servo, double axial_stress) const;

  // Gap between the platens [m].
  [[nodiscard]] double height(const Simulation& sim) const;
  // Enclosed volume [m³] and mean cross-section (volume / height) [m²].
  [[nodiscard]] virtual double volume(const Simulation& sim) const = 0;
  [[nodiscard]] double cross_section(const Simulation& sim) const { return volume(sim) / height(sim); }
  // Mean of the two platens' normal stresses [Pa], compressive positive.
  [[nodiscard]] double axial_stress(const Simulation& sim) const;
  // Normal stress on each lateral wall or ring [Pa].
  [[nodiscard]] virtual std::vector<double> lateral_stresses(const Simulation& sim) const = 0;
  // sigma3 of the test [Pa]: the area-weighted mean normal stress on the
  // servo-controlled lateral walls, the stress the test applies (a
  // laboratory's cell pressure). A box's fixed walls are reactions: with
  // friction on the platens they also carry the platens' shear traction,
  // which pushes the specimen toward them as it spreads out toward the
  // servo walls (platen friction 0.3, sigma3 100 kPa: the four lateral
  // walls' mean rose to 143 kPa by 10 % axial strain while the servo walls
  // held 100; bench/README.md), so that mean is not the confining
  // stress. For a cylinder every ring is servo-controlled.
  [[nodiscard]] double confining_stress(const Simulation& sim) const;

  // Lateral walls are walls first_lateral() .. walls().size() - 1.
  [[nodiscard]] static constexpr std::size_t first_lateral() { return 2; }
  // Which lateral walls carry a servo (the others stay fixed).
  [[nodiscard]] virtual std::vector<std::size_t> servo_walls() const = 0;
  // Current area of a servo-controlled wall [m²].
  [[nodiscard]] virtual double wall_area(const Simulation& sim, std::size_t wall) const = 0;
  // Distance a wall would travel to cross the specimen [m]: the gap to the
  // opposite wall (for a ring, its radius: the way to the axis).
  [[nodiscard]] virtual double crossing_distance(const Simulation& sim, std::size_t wall) const = 0;
  // Walls whose friction can hold a fixed wall off the stress of the
  // servo-controlled wall opposite it. In equilibrium a fixed wall carries
  // the servo's force less whatever the friction on walls not parallel to
  // it carries along its normal, and friction holds at rest whatever
  // imbalance the growth left (a box with platen friction 0.6 sat at
  // x_min = 98.6 kPa against x_max = 100 kPa for all 400 000 steps of its
  // budget; with the friction back for the second pass, a box of 1 696
  // spheres at platen friction 0.62 sat at x_min 98.7 kPa). These walls are
  // frictionless through both consolidation passes; their friction acts in
  // shear (engine/protocol/triaxial_test.cpp).
  [[nodiscard]] virtual std::vector<std::size_t> friction_locking_walls() const = 0;
  // Axis of the cell in the x-y plane (centre of the cylinder or box).
  [[nodiscard]] virtual double centre_x() const = 0;
  [[nodiscard]] virtual double centre_y() const = 0;

 protected:
  void update_servo_areas(Simulation& sim) const;
};

// A cylinder of radius R between z = 0 and z = H, the lateral boundary
// split into `rings` stacked rings, each with its own servo on its radius.
class CylinderCell final : public TriaxialCell {
 public:
  CylinderCell(double radius, double height, int rings);
  [[nodiscard]] std::vector<Wall> make_walls(const ParticleMaterial& particles, const WallMaterial& platens,
                                             const WallMaterial& lateral) const override;
  void update(Simulation& sim) const override;
  [[nodiscard]] double volume(const Simulation& sim) const override;
  [[nodiscard]] std::vector<double> lateral_stresses(const Simulation& sim) const override;
  [[nodiscard]] std::vector<std::size_t> servo_walls() const override;
  [[nodiscard]] double wall_area(const Simulation& sim, std::size_t wall) const override;
  [[nodiscard]] double crossing_distance(const Simulation& sim, std::size_t wall) const override;
  // The rings: their friction carries axial force between the fixed bottom
  // platen and the servo-controlled top one.
  [[nodiscard]] std::vector<std::size_t> friction_locking_walls() const override;
  [[nodiscard]] double centre_x() const override { return 0.0; }
  [[nodiscard]] double centre_y() const override { return 0.0; }
  [[nodiscard]] int rings() const { return rings_; }
  // Radius of ring k [m].
  [[nodiscard]] static double ring_radius(const Simulation& sim, int k);

 private:
  double radius_, height_;
  int rings_;
};

// A cuboid [x0, x0 + lx] x [y0, y0 + ly] x [z0, z0 + H]: walls x_min, y_min
// fixed, x_max and y_max servo-controlled (the geometry LIGGGHTS' in.triax
// uses).
class BoxCell final : public TriaxialCell {
 public:
  BoxCell(double lx, double ly, double height, double x0 = 0.0, double y0 = 0.0, double z0 = 0.0);
  [[nodiscard]] std::vector<Wall> make_walls(const ParticleMaterial& particles, const WallMaterial& platens,
                                             const WallMaterial& lateral) const override;
  void update(Simulation& sim) const override;
  [[nodiscard]] double volume(const Simulation& sim) const override;
  [[nodiscard]] std::vector<double> lateral_stresses(const Simulation& sim) const override;
  [[nodiscard]] std::vector<std::size_t> servo_walls() const override;
  [[nodiscard]] double wall_area(const Simulation& sim, std::size_t wall) const override;
  [[nodiscard]] double crossing_distance(const Simulation& sim, std::size_t wall) const override;
  // All six: platen friction carries the lateral force between x_min and
  // x_max (y_min and y_max), lateral friction the axial force between the
  // platens and the force along the other lateral axis.
  [[nodiscard]] std::vector<std::size_t> friction_locking_walls() const override;
  [[nodiscard]] double centre_x() const override { return x0_ + 0.5 * lx_; }
  [[nodiscard]] double centre_y() const override { return y0_ + 0.5 * ly_; }
  // Current side lengths along x and y [m].
  [[nodiscard]] static double side_x(const Simulation& sim);
  [[nodiscard]] static double side_y(const Simulation& sim);
  // Normal stress on one wall [Pa], compressive positive: a platen's force
  // on side_x * side_y, a lateral wall's on its wall_area.
  [[nodiscard]] double wall_stress(const Simulation& sim, std::size_t wall) const;

  // Wall indices of the lateral walls.
  static constexpr std::size_t kXMin = 2, kXMax = 3, kYMin = 4, kYMax = 5;

 private:
  double lx_, ly_, height_, x0_, y0_, z0_;
};

}  // namespace triaxcal::engine
