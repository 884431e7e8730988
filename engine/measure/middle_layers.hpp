#pragma once
// The middle-layer measurement, the DEM analogue of tracking a grid printed
// on the membrane with a camera (docs/design.md section 5): at the start of
// shear, particles are tagged for L layers spanning the central part of the
// specimen; later their positions give each layer's axial and radial strain
// (Lagrangian, like grid nodes), and the reported strains are those of the
// middle three layers, away from the end restraint of the platens.
//
//   MiddleLayers gauge = MiddleLayers::tag(particles, frame);   // once
//   MiddleLayerStrains s = gauge.measure(particles);            // each output
//
// Particles are found again by Particles::id, so reordering the storage
// (spatial sorting) between tag and measure does no harm.
#include <array>
#include <cstdint>
#include <vector>

#include "engine/core/particles.hpp"
#include "engine/protocol/triaxial_spec.hpp"  // SpecimenShape

namespace triaxcal::engine {

struct MiddleLayerSettings {
  // L, odd, >= 3. The reference study: 11 layers of 7 mm.
  int layers = 11;
  // Height the L layers span over the specimen height, centred on
  // mid-height. The reference study: the middle 77 mm of 80 mm.
  double span_fraction = 77.0 / 80.0;
  // A plane's particles are those whose centre lies within this many mean
  // diameters of the plane (half a diameter: one row of particles).
  double plane_band_diameters = 0.5;
  // A layer's outermost particles reach to within this many mean diameters
  // of the layer's lateral surface (one diameter: the particles that touch
  // the membrane or wall, and those just behind them).
  double outer_band_diameters = 1.0;
};

// The specimen at the start of shear.
struct SpecimenFrame {
  SpecimenShape shape = SpecimenShape::cylinder;
  double axis_x = 0.0, axis_y = 0.0;  // cylinder axis, parallel to z [m]; unused for a box
  double z_bottom = 0.0, z_top = 0.0; // platen faces [m]
};

// Strains of one layer or of the middle part, in the output convention
// (compression and contraction positive).
struct LayerStrains {
  double axial = 0.0;       // -(h / h0 - 1)
  double radial = 0.0;      // -(R / R0 - 1); box: the mean of the x and y strains
  double volumetric = 0.0;  // -((1 + eps_a)(1 + eps_r)² - 1), extension-positive strains inside
};

struct MiddleLayerStrains {
  std::vector<LayerStrains> layers;  // bottom to top
  LayerStrains middle;               // mean over the middle three layers
};

// The particles that carry one layer's lateral size, and that size at tag time.
struct LayerTag {
  // Cylinder: the outermost shell; its size is the mean of (distance of the
  // centre from the axis + radius), the radius a membrane grid node sees.
  std::vector<std::int64_t> outer;
  // Box: the outermost particles on each side (+x, -x, +y, -y); the widths
  // are mean(x + r) on +x minus mean(x - r) on -x, and the same in y.
  std::array<std::vector<std::int64_t>, 4> sides;
  double size0 = 0.0;    // cylinder: R0; box: width in x [m]
  double size0_y = 0.0;  // box: width in y [m]
};

class MiddleLayers {
 public:
  // Tags planes and layers on the particles as they are now. Throws
  // InputError for settings out of range or a plane or layer side that
  // catches no particle (too many layers for the particle size).
  static MiddleLayers tag(const Particles& particles, const SpecimenFrame& frame,
                          const MiddleLayerSettings& settings = {});

  // Strains of every layer and of the middle part, from the tagged
  // particles' current positions. Throws SimulationError if a tagged
  // particle is gone.
  [[nodiscard]] MiddleLayerStrains measure(const Particles& particles) const;

  [[nodiscard]] int layer_count() const { return static_cast<int>(layers_.size()); }
  // 0-based indices of the middle three layers (4, 5, 6 of 11: layers 5-7).
  [[nodiscard]] std::array<int, 3> middle_layer_indices() const;
  // Tagged sets, for checks and for colouring snapshots.
  [[nodiscard]] const std::vector<std::vector<std::int64_t>>& plane_ids() const { return planes_; }
  [[nodiscard]] const std::vector<double>& plane_z0() const { return plane_z0_; }
  [[nodiscard]] const std::vector<LayerTag>& layer_tags() const { return layers_; }
  [[nodiscard]] const SpecimenFrame& frame() const { return frame_; }

 private:
  SpecimenFrame frame_;
  std::vector<std::vector<std::int64_t>> planes_;  // L + 1 bounding planes, bottom to top
  std::vector<double> plane_z0_;                   // their mean z at tag time [m]
  std::vector<LayerTag> layers_;                   // L layers, bottom to top
};

}  // namespace triaxcal::engine
