#include "engine/integrate/verlet.hpp"

#include <cmath>

namespace triaxcal::engine::verlet {

void kick(Particles& p, double h, std::size_t begin, std::size_t end) {
  for (std::size_t i = begin; i < end; ++i) {
    const double a = h * p.inv_mass[i];
    p.vx[i] += a * p.fx[i];
    p.vy[i] += a * p.fy[i];
    p.vz[i] += a * p.fz[i];
    const double b = h * p.inv_inertia[i];
    p.wx[i] += b * p.tx[i];
    p.wy[i] += b * p.ty[i];
    p.wz[i] += b * p.tz[i];
  }
}

void drift(Particles& p, double dt, std::size_t begin, std::size_t end) {
  for (std::size_t i = begin; i < end; ++i) {
    p.x[i] += dt * p.vx[i];
    p.y[i] += dt * p.vy[i];
    p.z[i] += dt * p.vz[i];
  }
}

namespace {
inline double damped(double f, double v, double c) {
  return v == 0.0 ? f : f - c * std::abs(f) * std::copysign(1.0, v);
}
}  // namespace

void local_damping(Particles& p, double c, std::size_t begin, std::size_t end) {
  for (std::size_t i = begin; i < end; ++i) {
    p.fx[i] = damped(p.fx[i], p.vx[i], c);
    p.fy[i] = damped(p.fy[i], p.vy[i], c);
    p.fz[i] = damped(p.fz[i], p.vz[i], c);
    p.tx[i] = damped(p.tx[i], p.wx[i], c);
    p.ty[i] = damped(p.ty[i], p.wy[i], c);
    p.tz[i] = damped(p.tz[i], p.wz[i], c);
  }
}

}  // namespace triaxcal::engine::verlet
