#pragma once
// The concealed-data generator (issue 7): synthetic laboratory recordings
// from the DEM with one piece of physics of the catalog switched on and not
// said, so that `triaxcal diagnose` can be benchmarked on a case whose
// answer is known. The recordings look like a laboratory's: another packing
// (seed) and particle count than the diagnosis uses, noise on q and eps_v,
// a modest number of rows, and headers that do not reveal the effect.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "engine/measure/recording.hpp"
#include "engine/measure/test_curve.hpp"
#include "engine/protocol/triaxial_spec.hpp"

namespace triaxcal::study::diagnosis {

struct ConcealOptions {
  std::string effect = "none";            // a catalog name or "none"
  std::vector<double> pressures_kPa{50, 200, 400};
  std::uint64_t seed = 101;                // a seed different from the diagnosis'
  int particle_count = 0;                  // 0: the base spec's count x 1.25 (a different count from the diagnosis')
  double q_noise_fraction = 0.01;          // Gaussian noise on q: this fraction of the test's peak q (plus 0.3 kPa)
  double volumetric_noise = 1.5e-4;        // Gaussian noise on eps_v (absolute)
  int rows = 120;                          // rows written per recording (resampled from the run's curve)
  std::uint64_t noise_seed = 7;
  double value_scale = 1.0;                // multiplies the candidate's hidden values (for sensitivity checks)
};

struct ConcealedRecording {
  engine::Recording recording;
  std::string file_name;  // cid_200kPa.csv
};

// The spec a concealed test runs: `base` with the effect switched on (its
// set_choices and set_values, its parameters at hidden_value x value_scale),
// options.seed, the particle count, confining pressure `pressure_kPa`, and
// at least options.rows output rows. Throws engine::InputError for an
// unknown effect (the message lists the catalog) or a value the parameter
// table rejects.
engine::TriaxialSpec concealed_spec(const engine::TriaxialSpec& base, const ConcealOptions& options,
                                    double pressure_kPa);

// The parameter values and settings the effect switches on, in key units
// (empty for "none"), for a truth file.
std::vector<std::pair<std::string, double>> concealed_values(const ConcealOptions& options);

// One run's curve made into a recording: resampled by linear interpolation
// to options.rows rows evenly spaced in axial strain from the first row
// (kept as it is: the zero reading) to the last, Gaussian noise added to q
// (sd = q_noise_fraction x peak q + 0.3 kPa) and eps_v (sd =
// volumetric_noise) on every row but the first, then rounded to a
// laboratory's resolution (strains 1e-6, q 0.01 kPa). The noise comes from a
// std::mt19937_64 seeded with (noise_seed, pressure in Pa) through a
// Box-Muller transform written here, so a file is reproducible across
// standard libraries and each pressure's noise is independent of the
// others. The header holds only the neutral keys (recording, material,
// source, specimen shape and size, drainage) and the curve's pressure and
// measurement.
engine::Recording concealed_recording(const engine::TestCurve& run_curve, const engine::TriaxialSpec& spec,
                                      const ConcealOptions& options);

// "cid_200kPa.csv" for 200 kPa.
std::string concealed_file_name(double pressure_kPa);

// Runs engine::run_triaxial_test at each pressure with the effect on and
// returns the recordings in pressure order. `log` (optional) receives one
// line per run. Throws InputError (bad options), SimulationError (a run that
// cannot finish) or engine::RunCancelled when `cancelled` returns true.
std::vector<ConcealedRecording> make_concealed_recordings(const engine::TriaxialSpec& base,
                                                          const ConcealOptions& options,
                                                          const std::function<bool()>& cancelled = {},
                                                          const std::function<void(const std::string&)>& log = {});

// The truth file of a benchmark (JSON): the effect, its title, the values
// and settings switched on, and the generator's options.
std::string truth_json(const engine::TriaxialSpec& base, const ConcealOptions& options);

}  // namespace triaxcal::study::diagnosis
