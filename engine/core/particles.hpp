#pragma once
// Spheres in structure-of-arrays storage: each field is one contiguous
// array, so loops over one quantity stream through memory and vectorise.
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <vector>

#include "engine/core/vec3.hpp"

namespace triaxcal::engine {

struct Particles {
  std::vector<double> x, y, z;     // position [m]
  std::vector<double> vx, vy, vz;  // velocity [m/s]
  std::vector<double> wx, wy, wz;  // angular velocity [rad/s]
  std::vector<double> fx, fy, fz;  // force [N]
  std::vector<double> tx, ty, tz;  // torque [N m]
  std::vector<double> radius;      // [m]
  std::vector<double> inv_mass;    // 1/m [1/kg]
  std::vector<double> inv_inertia; // 1/I, I = 2/5 m r² (solid sphere) [1/(kg m²)]
  std::vector<std::int64_t> id;    // stable identity (storage order may change)

  [[nodiscard]] std::size_t size() const { return radius.size(); }

  // Adds a solid sphere at rest.
  void add(const Vec3& position, double r, double density) {
    const double mass = density * (4.0 / 3.0) * std::numbers::pi * r * r * r;
    id.push_back(static_cast<std::int64_t>(size()));
    x.push_back(position.x); y.push_back(position.y); z.push_back(position.z);
    for (auto* v : {&vx, &vy, &vz, &wx, &wy, &wz, &fx, &fy, &fz, &tx, &ty, &tz}) v->push_back(0.0);
    radius.push_back(r);
    inv_mass.push_back(1.0 / mass);
    inv_inertia.push_back(1.0 / (0.4 * mass * r * r));
  }

  [[nodiscard]] Vec3 position(std::size_t i) const { return {x[i], y[i], z[i]}; }
  [[nodiscard]] Vec3 velocity(std::size_t i) const { return {vx[i], vy[i], vz[i]}; }
  [[nodiscard]] Vec3 omega(std::size_t i) const { return {wx[i], wy[i], wz[i]}; }
  void set_velocity(std::size_t i, const Vec3& v) { vx[i] = v.x; vy[i] = v.y; vz[i] = v.z; }
  void set_omega(std::size_t i, const Vec3& w) { wx[i] = w.x; wy[i] = w.y; wz[i] = w.z; }
  void set_position(std::size_t i, const Vec3& p) { x[i] = p.x; y[i] = p.y; z[i] = p.z; }
  [[nodiscard]] double mass(std::size_t i) const { return 1.0 / inv_mass[i]; }

  // Reorders every field by `order` (new index k holds old particle order[k]).
  void permute(const std::vector<std::size_t>& order);
};

}  // namespace triaxcal::engine
