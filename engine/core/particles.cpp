#include "engine/core/particles.hpp"

namespace triaxcal::engine {
namespace {
template <class T>
void apply(std::vector<T>& v, const std::vector<std::size_t>& order) {
  std::vector<T> out(v.size());
  for (std::size_t k = 0; k < order.size(); ++k) out[k] = v[order[k]];
  v.swap(out);
}
}  // namespace

void Particles::permute(const std::vector<std::size_t>& order) {
  for (auto* v : {&x, &y, &z, &vx, &vy, &vz, &wx, &wy, &wz, &fx, &fy, &fz, &tx, &ty, &tz, &radius,
                  &inv_mass, &inv_inertia})
    apply(*v, order);
  apply(id, order);
}

}  // namespace triaxcal::engine
