#pragma once
// Candidate particle-wall contacts (surface gap below the skin), sorted by
// particle then wall, each with its contact history; rebuilt together with
// the particle neighbour list and carrying history over.
#include <cstdint>
#include <vector>

#include "engine/contact/contact_law.hpp"
#include "engine/core/particles.hpp"
#include "engine/parallel/thread_team.hpp"
#include "engine/walls/wall.hpp"

namespace triaxcal::engine {

struct WallContactEntry {
  std::uint32_t particle;
  std::uint32_t wall;
  ContactHistory history;
};

class WallContactList {
 public:
  // The candidates are flagged on `team` (one slot per particle-wall pair,
  // so any team size gives the same list).
  void build(const Particles& p, std::vector<Wall>& walls, double skin, ThreadTeam& team);
  // The same on a team of its own (for callers outside a simulation).
  void build(const Particles& p, std::vector<Wall>& walls, double skin, int threads) {
    ThreadTeam team(threads);
    build(p, walls, skin, team);
  }
  [[nodiscard]] std::vector<WallContactEntry>& entries() { return entries_; }
  [[nodiscard]] const std::vector<WallContactEntry>& entries() const { return entries_; }

 private:
  std::vector<WallContactEntry> entries_;
};

}  // namespace triaxcal::engine
