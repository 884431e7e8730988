#pragma once
// Walls behind one geometric interface (docs/design.md section 10, item 5, after
// MercuryDPM's BaseWall::getDistanceAndNormal): each wall answers, for a
// particle centre, the distance to its surface and the unit normal from
// the wall towards the particle. Walls reuse the particle contact law.
#include <algorithm>
#include <cmath>
#include <string>
#include <variant>

#include "engine/contact/contact_law.hpp"
#include "engine/core/vec3.hpp"

namespace triaxcal::engine {

// An infinite plane; particles live on the side the normal points to.
struct PlaneGeometry {
  Vec3 point;
  Vec3 normal;  // unit
};

// The inside of a vertical cylinder (axis parallel to z through (cx, cy)),
// acting only on particles whose centre lies in z_min <= z < z_max: one
// ring of a stacked lateral boundary.
//
// Stacked rings form one membrane: the surface radius runs linearly from
// `radius` at the band's centre z_centre to radius + offset_below (offset_above)
// at half_height below (above) it, the midpoint with the neighbouring ring,
// and stays there beyond. Rings with steps between them instead kicked a
// particle whose centre crossed a band edge into the smaller ring by the
// whole step (up to 0.4 mm against overlaps of 0.02 mm): such a particle
// chattered across the edge, and its kicks held that ring's mean stress 2-3 %
// off sigma3 for good. Offsets 0: a plain cylinder.
struct CylinderGeometry {
  double cx = 0.0, cy = 0.0;
  double radius = 0.0;
  double z_min = -INFINITY, z_max = INFINITY;
  double z_centre = 0.0, half_height = INFINITY;
  double offset_below = 0.0, offset_above = 0.0;  // [m]

  // Surface radius at height z.
  [[nodiscard]] double radius_at(double z) const {
    const double t = std::min(1.0, std::abs(z - z_centre) / half_height);
    return radius + t * (z < z_centre ? offset_below : offset_above);
  }
};

using WallGeometry = std::variant<PlaneGeometry, CylinderGeometry>;

struct SurfacePoint {
  double distance;  // from the particle centre to the surface (negative: behind it)
  Vec3 normal;      // unit, from the wall towards the particle
  bool active;      // false when the particle is outside the wall's extent
};

struct Wall {
  std::string name;
  WallGeometry geometry;
  ContactCoefficients coefficients;  // particle-wall pair (wall's E, nu, friction)
  Vec3 velocity;                     // translation speed of a plane [m/s]
  double radial_velocity = 0.0;      // growth rate of a cylinder's radius [m/s]

  // Sums over this wall's contacts at the last force evaluation.
  Vec3 force;                   // force of the particles on the wall [N]
  double normal_force = 0.0;    // sum of contact normal forces, compressive > 0 [N]
  double stiffness = 0.0;       // sum of contact normal stiffnesses kn [N/m]
  double damping = 0.0;         // sum of contact normal damping coefficients gn [N s/m]
  int contacts = 0;

  double travel_since_build = 0.0;  // for the neighbour-list rebuild rule [m]
};

inline SurfacePoint surface_point(const WallGeometry& g, const Vec3& c) {
  if (const auto* plane = std::get_if<PlaneGeometry>(&g)) {
    return {dot(c - plane->point, plane->normal), plane->normal, true};
  }
  const auto& cyl = std::get<CylinderGeometry>(g);
  const double dx = c.x - cyl.cx, dy = c.y - cyl.cy;
  const double rho = std::sqrt(dx * dx + dy * dy);
  const bool active = c.z >= cyl.z_min && c.z < cyl.z_max && rho > 0.0;
  const Vec3 inward = rho > 0.0 ? Vec3{-dx / rho, -dy / rho, 0.0} : Vec3{1.0, 0.0, 0.0};
  // The radial distance: the membrane's slope between rings (a few %) is
  // left out of the normal, so a ring carries radial force only.
  return {cyl.radius_at(c.z) - rho, inward, active};
}

// Velocity of the wall surface where it touches a particle with normal n.
inline Vec3 surface_velocity(const Wall& w, const Vec3& n) {
  if (std::holds_alternative<PlaneGeometry>(w.geometry)) return w.velocity;
  return -w.radial_velocity * n;  // n points inwards; growth moves the surface outwards
}

// Moves a wall by its velocity over dt.
inline void advance(Wall& w, double dt) {
  if (auto* plane = std::get_if<PlaneGeometry>(&w.geometry)) {
    plane->point += dt * w.velocity;
    w.travel_since_build += std::abs(dot(w.velocity, plane->normal)) * dt;
  } else {
    auto& cyl = std::get<CylinderGeometry>(w.geometry);
    cyl.radius += dt * w.radial_velocity;
    w.travel_since_build += std::abs(w.radial_velocity) * dt;
  }
}

}  // namespace triaxcal::engine
