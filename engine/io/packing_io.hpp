#pragma once
// Packings as text: one sphere a line `x y z r` in metres, `#` comment
// lines, and an optional `# walls xmin xmax ymin ymax zmin zmax` header
// (the format of ../shared/peers/common/packing.txt).
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/vec3.hpp"

namespace triaxcal::engine {

struct Sphere {
  Vec3 centre;
  double radius;
};

struct Packing {
  std::vector<Sphere> spheres;
  std::optional<std::array<double, 6>> walls;  // xmin xmax ymin ymax zmin zmax [m]
};

// Throws InputError naming the file and line at fault.
Packing read_packing(const std::string& path);
void write_packing(const std::string& path, const Packing& packing);

}  // namespace triaxcal::engine
