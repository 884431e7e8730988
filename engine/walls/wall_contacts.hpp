#pragma once
// Candidate particle-wall contacts (surface gap below the skin), sorted by
// particle then wall, each with its contact history; rebuilt together with
// the particle neighbour list and carrying history over.
#include <cstdint>
#include <vector>

#include "engine/contact/contact_law.hpp"
#include "engine/core/particles.hpp"
#include "engine/walls/wall.hpp"

namespace triaxcal::engine {

struct WallContactEntry {
  std::uint32_t particle;
  std::uint32_t wall;
  ContactHistory history;
};

class WallContactList {
 public:
  void build(const Particles& p, std::vector<Wall>& walls, double skin, int threads);
  [[nodiscard]] std::vector<WallContactEntry>& entries() { return entries_; }
  [[nodiscard]] const std::vector<WallContactEntry>& entries() const { return entries_; }

 private:
  std::vector<WallContactEntry> entries_;
};

}  // namespace triaxcal::engine
