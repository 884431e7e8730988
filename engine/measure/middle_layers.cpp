#include "engine/measure/middle_layers.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <unordered_map>

#include "engine/core/errors.hpp"

namespace triaxcal::engine {
namespace {

// Storage index of each particle id, built per call: tagging is by id, and
// storage order may change between calls (Particles::permute).
class IndexOf {
 public:
  explicit IndexOf(const Particles& p) {
    index_.reserve(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) index_.emplace(p.id[i], i);
  }
  std::size_t operator()(std::int64_t id) const {
    const auto it = index_.find(id);
    if (it == index_.end())
      throw SimulationError("middle layers: tagged particle " + std::to_string(id) + " is gone");
    return it->second;
  }

 private:
  std::unordered_map<std::int64_t, std::size_t> index_;
};

double mean_z(const Particles& p, const IndexOf& at, const std::vector<std::int64_t>& ids) {
  double sum = 0.0;
  for (auto id : ids) sum += p.z[at(id)];
  return sum / static_cast<double>(ids.size());
}

// Distance of the surface point farthest from the axis: centre distance + radius.
double outer_reach(const Particles& p, std::size_t i, const SpecimenFrame& f) {
  return std::hypot(p.x[i] - f.axis_x, p.y[i] - f.axis_y) + p.radius[i];
}

double cylinder_radius(const Particles& p, const IndexOf& at, const std::vector<std::int64_t>& ids,
                       const SpecimenFrame& f) {
  double sum = 0.0;
  for (auto id : ids) sum += outer_reach(p, at(id), f);
  return sum / static_cast<double>(ids.size());
}

// Width of a box layer along x (axis 0) or y (axis 1): the mean outer face
// of the + side particles minus the mean outer face of the - side ones.
double box_width(const Particles& p, const IndexOf& at, const std::vector<std::int64_t>& plus,
                 const std::vector<std::int64_t>& minus, int axis) {
  const auto& c = axis == 0 ? p.x : p.y;
  double hi = 0.0, lo = 0.0;
  for (auto id : plus) {
    const auto i = at(id);
    hi += c[i] + p.radius[i];
  }
  for (auto id : minus) {
    const auto i = at(id);
    lo += c[i] - p.radius[i];
  }
  return hi / static_cast<double>(plus.size()) - lo / static_cast<double>(minus.size());
}

void check_settings(const Particles& p, const SpecimenFrame& f, const MiddleLayerSettings& s) {
  if (s.layers < 3 || s.layers % 2 == 0)
    throw InputError("middle layers: layers must be odd and at least 3, got " + std::to_string(s.layers));
  if (!(s.span_fraction > 0.0 && s.span_fraction <= 1.0))
    throw InputError("middle layers: span_fraction must lie in (0, 1]");
  if (!(s.plane_band_diameters > 0.0) || !(s.outer_band_diameters > 0.0))
    throw InputError("middle layers: band widths must be positive");
  if (!(f.z_top > f.z_bottom)) throw InputError("middle layers: z_top must lie above z_bottom");
  if (p.size() == 0) throw InputError("middle layers: no particles to tag");
}

// The outermost particles among `members` by a reach measure: those within
// `band` of the largest reach.
template <class Reach>
std::vector<std::int64_t> outermost(const Particles& p, const std::vector<std::size_t>& members, double band,
                                    Reach reach) {
  double top = -std::numeric_limits<double>::infinity();
  for (auto i : members) top = std::max(top, reach(i));
  std::vector<std::int64_t> ids;
  for (auto i : members)
    if (reach(i) >= top - band) ids.push_back(p.id[i]);
  return ids;
}

}  // namespace

MiddleLayers MiddleLayers::tag(const Particles& p, const SpecimenFrame& frame, const MiddleLayerSettings& s) {
  check_settings(p, frame, s);
  MiddleLayers g;
  g.frame_ = frame;
  const int L = s.layers;
  const double span = s.span_fraction * (frame.z_top - frame.z_bottom);
  const double z_first = 0.5 * (frame.z_bottom + frame.z_top) - 0.5 * span;
  auto plane_height = [&](int k) { return z_first + span * k / L; };

  double radius_sum = 0.0;
  for (double r : p.radius) radius_sum += r;
  const double mean_diameter = 2.0 * radius_sum / static_cast<double>(p.size());
  const double plane_half = s.plane_band_diameters * mean_diameter;
  const double outer_band = s.outer_band_diameters * mean_diameter;

  // Bounding planes: particles centred within plane_half of each plane.
  g.planes_.resize(L + 1);
  for (int k = 0; k <= L; ++k) {
    const double zk = plane_height(k);
    for (std::size_t i = 0; i < p.size(); ++i)
      if (std::abs(p.z[i] - zk) <= plane_half) g.planes_[k].push_back(p.id[i]);
    if (g.planes_[k].empty())
      throw InputError("middle layers: no particle centre within " + std::to_string(plane_half) +
                       " m of plane " + std::to_string(k) + " (z = " + std::to_string(zk) +
                       " m); use fewer layers or a wider plane band");
  }

  // Layer members: centres between the layer's two planes.
  std::vector<std::vector<std::size_t>> members(L);
  for (std::size_t i = 0; i < p.size(); ++i)
    for (int k = 0; k < L; ++k)
      if (p.z[i] >= plane_height(k) && (p.z[i] < plane_height(k + 1) || (k == L - 1 && p.z[i] <= plane_height(L)))) {
        members[k].push_back(i);
        break;
      }

  const IndexOf at(p);
  g.layers_.resize(L);
  for (int k = 0; k < L; ++k) {
    auto& layer = g.layers_[k];
    if (members[k].empty())
      throw InputError("middle layers: layer " + std::to_string(k + 1) + " holds no particle centre; use fewer layers");
    if (frame.shape == SpecimenShape::cylinder) {
      layer.outer = outermost(p, members[k], outer_band, [&](std::size_t i) { return outer_reach(p, i, frame); });
      layer.size0 = cylinder_radius(p, at, layer.outer, frame);
    } else {
      layer.sides[0] = outermost(p, members[k], outer_band, [&](std::size_t i) { return p.x[i] + p.radius[i]; });
      layer.sides[1] = outermost(p, members[k], outer_band, [&](std::size_t i) { return -(p.x[i] - p.radius[i]); });
      layer.sides[2] = outermost(p, members[k], outer_band, [&](std::size_t i) { return p.y[i] + p.radius[i]; });
      layer.sides[3] = outermost(p, members[k], outer_band, [&](std::size_t i) { return -(p.y[i] - p.radius[i]); });
      layer.size0 = box_width(p, at, layer.sides[0], layer.sides[1], 0);
      layer.size0_y = box_width(p, at, layer.sides[2], layer.sides[3], 1);
    }
  }

  for (const auto& ids : g.planes_) g.plane_z0_.push_back(mean_z(p, at, ids));
  for (int k = 0; k < L; ++k)
    if (!(g.plane_z0_[k + 1] > g.plane_z0_[k]))
      throw InputError("middle layers: the particles of planes " + std::to_string(k) + " and " +
                       std::to_string(k + 1) + " do not stack; use fewer layers or a narrower plane band");
  return g;
}

std::array<int, 3> MiddleLayers::middle_layer_indices() const {
  const int mid = layer_count() / 2;  // L odd: the centre layer
  return {mid - 1, mid, mid + 1};
}

MiddleLayerStrains MiddleLayers::measure(const Particles& p) const {
  const IndexOf at(p);
  const int L = layer_count();
  std::vector<double> z(L + 1);
  for (int k = 0; k <= L; ++k) z[k] = mean_z(p, at, planes_[k]);

  MiddleLayerStrains out;
  out.layers.resize(L);
  for (int k = 0; k < L; ++k) {
    const auto& layer = layers_[k];
    // Extension positive here, as in docs/design.md section 5.
    const double ea = (z[k + 1] - z[k]) / (plane_z0_[k + 1] - plane_z0_[k]) - 1.0;
    double er = 0.0, ev = 0.0;
    if (frame_.shape == SpecimenShape::cylinder) {
      er = cylinder_radius(p, at, layer.outer, frame_) / layer.size0 - 1.0;
      ev = (1.0 + ea) * (1.0 + er) * (1.0 + er) - 1.0;  // eps_vi = (1 + eps_ai)(1 + eps_ri)² - 1
    } else {
      const double ex = box_width(p, at, layer.sides[0], layer.sides[1], 0) / layer.size0 - 1.0;
      const double ey = box_width(p, at, layer.sides[2], layer.sides[3], 1) / layer.size0_y - 1.0;
      er = 0.5 * (ex + ey);
      // The box's volume is exact with both lateral strains; (1 + er)² would
      // differ from it by ((ex - ey) / 2)².
      ev = (1.0 + ea) * (1.0 + ex) * (1.0 + ey) - 1.0;
    }
    // Output convention: compression and contraction positive.
    out.layers[k] = {-ea, -er, -ev};
  }
  for (int k : middle_layer_indices()) {
    out.middle.axial += out.layers[k].axial / 3.0;
    out.middle.radial += out.layers[k].radial / 3.0;
    out.middle.volumetric += out.layers[k].volumetric / 3.0;
  }
  return out;
}

}  // namespace triaxcal::engine
