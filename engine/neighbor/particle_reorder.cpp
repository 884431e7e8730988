#include "engine/neighbor/particle_reorder.hpp"

#include <algorithm>

#include "engine/neighbor/spatial_sort.hpp"

namespace triaxcal::engine {

void renumber_wall_contacts(WallContactList& wall_contacts, const std::vector<std::size_t>& new_index) {
  auto& entries = wall_contacts.entries();
  for (auto& e : entries) e.particle = static_cast<std::uint32_t>(new_index[e.particle]);
  // (particle, wall) is unique per entry: the sort has one result, the
  // order WallContactList::build merges histories in.
  std::sort(entries.begin(), entries.end(), [](const WallContactEntry& a, const WallContactEntry& b) {
    return a.particle != b.particle ? a.particle < b.particle : a.wall < b.wall;
  });
}

void resort_particles(Particles& p, NeighborList& pairs, WallContactList& wall_contacts) {
  const std::vector<std::size_t> order = spatial_order(p);
  std::vector<std::size_t> new_index(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) new_index[order[k]] = k;
  p.permute(order);
  pairs.renumber(new_index);
  renumber_wall_contacts(wall_contacts, new_index);
}

bool resort_due(const Particles& p, const NeighborList& pairs) {
  if (p.size() < 2) return false;
  double r_max = 0.0;
  for (double r : p.radius) r_max = std::max(r_max, r);
  return pairs.drift_since_renumber() >= 2.0 * r_max;
}

bool resort_if_drifted(Particles& p, NeighborList& pairs, WallContactList& wall_contacts) {
  if (!resort_due(p, pairs)) return false;
  resort_particles(p, pairs, wall_contacts);
  return true;
}

}  // namespace triaxcal::engine
