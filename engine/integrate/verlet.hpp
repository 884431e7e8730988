#pragma once
// Velocity Verlet for translation and rotation (docs/design.md section 3):
//   v(t + dt/2) = v(t) + F(t)/m dt/2,   x(t + dt) = x(t) + v(t + dt/2) dt,
//   v(t + dt)   = v(t + dt/2) + F(t + dt)/m dt/2, and the same for w with T/I.
// Spheres need no orientation for their contacts, so none is integrated.
#include <cstddef>

#include "engine/core/particles.hpp"

namespace triaxcal::engine::verlet {

// Each function updates the particles [begin, end) only: a step splits the
// particles over the members of its thread team, and each particle's update
// is independent of the others'.

// v += F/m h and w += T/I h.
void kick(Particles& p, double h, std::size_t begin, std::size_t end);

// x += v dt.
void drift(Particles& p, double dt, std::size_t begin, std::size_t end);

// Non-viscous local damping (Cundall; YADE's NewtonIntegrator.damping):
// each force component is reduced by `coefficient` times its size against
// the direction of the velocity component, F -= c |F| sign(v); likewise the
// torque with w. Used in quasi-static preparation, off by default in shear.
void local_damping(Particles& p, double coefficient, std::size_t begin, std::size_t end);

}  // namespace triaxcal::engine::verlet
