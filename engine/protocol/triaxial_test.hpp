#pragma once
// One consolidated drained triaxial compression test, as a laboratory runs
// it (docs/design.md section 4): generate the specimen, grow it to full size in
// the cell (radius expansion at the preparation friction), consolidate it
// isotropically to sigma3 with servo-controlled walls, restore the real
// friction, then shear it at a constant axial strain rate with sigma3 held
// on the lateral boundary, measuring global and middle-layer strains.
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/io/packing_io.hpp"
#include "engine/measure/test_curve.hpp"
#include "engine/protocol/triaxial_spec.hpp"

namespace triaxcal::engine {

// One sampled state of the shear phase. Strains in the output convention
// (compression and contraction positive), stresses in kPa.
struct ShearRow {
  double time_s = 0.0;
  double axial_strain = 0.0;          // global, from the platen gap
  double volumetric_strain = 0.0;     // global, from the enclosed volume
  double radial_strain = 0.0;         // global, from volume and height
  double middle_axial_strain = 0.0;   // middle three layers
  double middle_volumetric_strain = 0.0;
  double middle_radial_strain = 0.0;
  double sigma1_kPa = 0.0;            // platen stress on the current cross-section
  double sigma3_kPa = 0.0;            // stress on the servo-controlled lateral walls (TriaxialCell::confining_stress)
  double deviator_kPa = 0.0;          // q = sigma1 - sigma3
  double middle_deviator_kPa = 0.0;   // q of the Love-Weber stress of the middle part
  double middle_mean_stress_kPa = 0.0;
  double porosity = 0.0;
  double coordination = 0.0;
  double inertial_number = 0.0;       // I = rate d50 sqrt(rho / p)
};

// The extra columns of a shear curve, in output order: the name written in
// curve.csv and stored in the database, and the ShearRow field it holds.
struct ShearColumn {
  const char* name;
  double ShearRow::*field;
};
inline constexpr ShearColumn kShearColumns[] = {
    {"global_axial_strain", &ShearRow::axial_strain},
    {"global_volumetric_strain", &ShearRow::volumetric_strain},
    {"global_radial_strain", &ShearRow::radial_strain},
    {"middle_axial_strain", &ShearRow::middle_axial_strain},
    {"middle_volumetric_strain", &ShearRow::middle_volumetric_strain},
    {"middle_radial_strain", &ShearRow::middle_radial_strain},
    {"sigma1_kPa", &ShearRow::sigma1_kPa},
    {"sigma3_kPa", &ShearRow::sigma3_kPa},
    {"middle_love_weber_q_kPa", &ShearRow::middle_deviator_kPa},
    {"middle_love_weber_p_kPa", &ShearRow::middle_mean_stress_kPa},
    {"porosity", &ShearRow::porosity},
    {"coordination", &ShearRow::coordination},
    {"inertial_number", &ShearRow::inertial_number},
    {"time_s", &ShearRow::time_s},
};

// One column of the shear rows.
inline std::vector<double> shear_column(const std::vector<ShearRow>& rows, double ShearRow::*field) {
  std::vector<double> v;
  v.reserve(rows.size());
  for (const auto& row : rows) v.push_back(row.*field);
  return v;
}

struct TriaxialProgress {
  std::string phase;      // "growth", "consolidation", "shear"
  double fraction = 0.0;  // of this phase, in [0, 1] (consolidation: of its step budget)
  std::uint64_t steps = 0;
  double axial_strain = 0.0;
  double deviator_kPa = 0.0;
};

struct TriaxialOptions {
  std::function<void(const TriaxialProgress&)> progress;  // called about 200 times a phase
  std::function<bool()> cancelled;                       // polled; true stops the run
  std::uint64_t vtk_every = 0;                           // 0: no snapshots
  std::string vtk_dir;                                   // where snapshots go
  // Start from this packing (spheres at full size, a `walls` header giving
  // the box) instead of generating one; needs specimen.shape = box, and
  // skips the radius expansion. The spec's PSD, size and count are unused.
  const Packing* initial_packing = nullptr;
  // false: shear straight away (the packing is already at sigma3).
  bool consolidate = true;
  // Called with the packing at the start of shear (after consolidation).
  std::function<void(const Packing&)> on_shear_start;
  // Called with the grown packing at rest, before consolidation (the
  // specimen cache stores it; pass it back as initial_packing with
  // from_cache = true to skip the growth and get the same numbers).
  std::function<void(const Packing&)> on_prepared;
  bool from_cache = false;
};

struct TriaxialResult {
  std::vector<ShearRow> rows;
  // Throughput of the shear phase: particles x steps / its wall time.
  double shear_particle_steps_per_s = 0.0;
  TestCurve curve;  // rows in the spec's measurement (recording format)
  std::size_t particles = 0;
  double d50 = 0.0, d_min = 0.0, d_max = 0.0;  // final particle diameters [m]
  double specimen_to_d50 = 0.0;                // D / d50 (box: side / d50)
  double scale_factor = 0.0;                   // particle diameter / grading-curve diameter
  double time_step = 0.0;                      // [s]
  double porosity_prepared = 0.0;              // after radius expansion
  double porosity_consolidated = 0.0;          // at the start of shear
  double porosity_target = 0.0;                // specimen.porosity
  double coordination_consolidated = 0.0;      // contacts per particle at the start of shear
  // The preparation friction the packing was grown at, and each trial of
  // the search for it when specimen.porosity_tolerance > 0: (friction,
  // porosity at the start of shear), in the order tried.
  double preparation_friction = 0.0;
  std::vector<std::pair<double, double>> porosity_trials;
  double inertial_number_max = 0.0;
  std::uint64_t preparation_steps = 0, shear_steps = 0;
  // Window-mean stress on each wall at the end of consolidation [Pa]
  // (platens first, then the lateral walls or rings), and the names.
  std::vector<double> consolidated_wall_stress;
  std::vector<std::string> wall_names;
  // Radius of each lateral ring at the end of shear [m] (cylinder only):
  // a barrelled specimen has wider middle rings.
  std::vector<double> final_ring_radii;
  double wall_seconds = 0.0;
  // Wall-clock seconds per stage of the time step over the whole run
  // (preparation and shear), by StageTimers name.
  std::vector<std::pair<std::string, double>> stage_seconds;
  std::vector<std::string> warnings;
};

// Thrown when TriaxialOptions::cancelled returns true.
class RunCancelled : public std::runtime_error {
 public:
  RunCancelled() : std::runtime_error("run cancelled") {}
};

// Quasi-static limit of the inertial number (docs/design.md section 4).
inline constexpr double kQuasiStaticInertialNumber = 1e-3;

// Throws InputError for an unusable spec, SimulationError when the run
// cannot go on (preparation that never reaches sigma3, divergence).
TriaxialResult run_triaxial_test(const TriaxialSpec& spec, const TriaxialOptions& options = {});

// Only the preparation: the generated specimen grown to full size in the
// cell, at rest (what on_prepared receives).
Packing prepare_packing(const TriaxialSpec& spec, const TriaxialOptions& options = {});

// The state at the start of shear (growth and consolidation, no shear): the
// result's porosity and coordination fields, preparation steps and
// warnings; its rows are empty.
TriaxialResult consolidated_state(const TriaxialSpec& spec, const TriaxialOptions& options = {});

}  // namespace triaxcal::engine
