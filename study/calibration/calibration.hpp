#pragma once
// Calibration against recordings (issue 6): find the free microparameters
// that make the DEM reproduce recorded drained triaxial tests, verify the
// answer with real DEM runs, and say how unique it is.
//
// The design file (extends the study design format; docs/design.md section 7):
//
//   [study]
//   name = "dobrany-calibration"
//   kind = "calibrate"
//   seeds = [1]
//   [base.material] ...                        # the base spec
//   [calibration]
//   recordings = "data/dobrany_sand_cid"       # folder, relative to the design file
//   # targets = { "100" = { phi_peak_deg = 38.0, E50_MPa = 40.0 } }   (instead of recordings; kPa -> responses)
//   free = { "material.sliding_friction" = [0.1, 1.0], "material.rolling_friction" = [0.0, 0.6] }
//   objective = "curves"                       # curves | responses | both
//   budget_runs = 60
//   holdout_kPa = []                           # confining pressures left out of the fit
//   # Optional (defaults shown):
//   # budget_particle_steps = 2.0e11           # also a budget in particle-timesteps (none by default)
//   # extend_bounds = true                     # widen a bound the answer sits on, toward the physical range
//   # mode = "surrogate"                       # surrogate | direct (NLopt drives DEM runs)
//   # weights = { q = 1.0, volumetric = 1.0, responses = 1.0 }
//   # responses = ["phi_peak_deg", "phi_cs_deg", "psi_max_deg", "E50_MPa"]
//   # initial_samples = 0                      # space-filling points before the first fit (0: 2 x (free + 1))
//   # tolerance = 0.01                         # relative improvement that counts as progress
//   # patience = 4                             # verifications without progress before stopping
//   # grid_points = 40                         # common strain grid of the curve misfit
//   # void_ratio_limits = [0.35, 0.75]         # the sand's e_min, e_max (porosity mapping, below)
//   # sphere_porosity_limits = [0.36, 0.44]    # the spheres' densest and loosest porosity (default: measured)
//   # porosity_mapping = "auto"                # auto | direct | relative_density (below)
//   # porosity_tolerance = 0.003               # |n at shear - n mapped| a mapped test's runs reach
//   # replicate_seeds = 1                      # extra seeds run at the answer (replicate scatter)
//   # low_fidelity_particles = 0               # > 0: explore on specimens of this many particles (below)
//   # set = { "material.rolling_model" = "epsd2" }   # settings applied to every run (diagnosis uses it)
//
// Porosity (porosity_mapping.hpp, docs/calibration.md "Porosity from the
// initial void ratio"): where a recording gives `initial_void_ratio` e0,
// its test's runs are prepared to a porosity at the start of shear within
// porosity_tolerance. For recordings of spheres (the header `material`
// names spheres, or porosity_mapping = "direct") that porosity is the
// specimen's own, n = e0/(1 + e0). For a sand, whose n spheres cannot reach,
// it follows from the relative density Dr = (e_max - e0)/(e_max - e_min)
// (void_ratio_limits, or the headers `min_void_ratio`, `max_void_ratio`),
// mapped linearly onto the spheres' porosity range at shear: n = n_loose -
// Dr (n_loose - n_dense). That range is sphere_porosity_limits where the
// design gives it, else measured for each test (porosity_limits.hpp;
// assumed [0.36, 0.44] until then). Without e0 (or a sand's e_min, e_max)
// a test uses the base porosity (said in the report); `specimen.porosity`
// may also be a free parameter.
//
// Budgets: `budget_runs` counts new DEM runs; `budget_particle_steps`, when
// given, also bounds the particle-timesteps they cost, as the cost model
// estimates them before each point runs (study/cost_model.hpp: a stiffer E
// costs more per run, the shear steps growing as sqrt(E / p)). The search
// stops before a point either budget cannot pay for, the replicates and
// held-out tests at the answer paid for first.
//
// Multi-fidelity (low_fidelity_particles > 0): the space-filling points run
// on specimens of that many particles (the same shape, size and grading,
// so larger spheres: cheaper runs, noisier curves), the surrogate's
// candidates and the answer on the design's own. The surrogate knows each
// point's fidelity (surrogate.hpp: an indicator term, and its interactions
// with the linear terms once the large specimens allow them) and predicts
// the large specimens' curves; only points verified on them are answers.
//
// Bounds: a free parameter's bounds may reach its physical range
// (engine/params/parameter_table.hpp); bounds beyond it are warned of. An
// answer on a bound (study/analysis/bounds.hpp) is listed in `on_bound`;
// with extend_bounds the bound is widened (bound_extension.hpp) and the
// search goes on while the budget lasts.
#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "engine/measure/test_curve.hpp"
#include "engine/protocol/triaxial_spec.hpp"
#include "study/design.hpp"

namespace triaxcal::study::calibration {

enum class Objective { curves, responses, both };
enum class Mode { surrogate, direct };
// The specimen a point runs on: the design's own (high) or the smaller one
// of calibration.low_fidelity_particles (low).
enum class Fidelity { high, low };
std::string to_string(Fidelity f);
std::string to_string(Objective o);
std::string to_string(Mode m);

struct FreeParameter {
  std::string key;     // a numeric parameter-table key
  double lower = 0.0;  // key units
  double upper = 0.0;
  bool log_scale = false;  // searched in log space (positive bounds spanning a factor > 4)
};

// One widening of a bound (bound_extension.hpp).
struct BoundExtension {
  std::string key;
  std::string side;       // "lower" or "upper"
  double old_bound = 0.0;  // key units
  double new_bound = 0.0;
  bool at_limit = false;   // the new bound is the limit it may reach (physical, else valid range)
};

// The spheres' densest and loosest porosity at the start of shear, onto
// which a sand's relative density is mapped.
struct PorosityLimits {
  double densest = 0.0;
  double loosest = 0.0;
  std::string source;  // "measured" (porosity_limits.hpp), "design" (sphere_porosity_limits) or "assumed"
  std::string note;    // how they were found
};

// How a test's porosity was chosen (porosity_mapping.hpp).
enum class PorosityMapping { automatic, direct, relative_density, base, free };
std::string to_string(PorosityMapping m);

// One laboratory test to reproduce (one confining pressure).
struct Target {
  double confining_pressure_kPa = 0.0;
  std::string source;                        // the recording's path, or "targets"
  std::optional<engine::TestCurve> curve;    // from a recording
  std::map<std::string, double> responses;   // the recording's responses, or the given targets
  std::map<std::string, std::string> header; // the recording's header
  double porosity = 0.0;                     // specimen porosity this test runs at
  std::string porosity_note;                 // how it was chosen
  // The porosity's origin: direct (n = e0/(1 + e0)), relative_density,
  // base (the base spec's) or free (a free parameter).
  PorosityMapping porosity_mapping = PorosityMapping::base;
  std::optional<double> initial_void_ratio;                      // the header's e0
  std::optional<std::pair<double, double>> void_ratio_limits;    // the sand's e_min, e_max (relative_density)
  std::optional<double> relative_density;                        // Dr, clamped to [0, 1]
  std::optional<PorosityLimits> porosity_limits;                 // the spheres' limits Dr maps onto
  // Set where e0 gives the porosity: the runs are prepared until their
  // porosity at the start of shear is `porosity` within this
  // (specimen.porosity_tolerance); unset, the base spec's tolerance stays.
  std::optional<double> porosity_tolerance;
  bool held_out = false;
};

struct Weights {
  double q = 1.0;           // q/sigma3 curve
  double volumetric = 1.0;  // eps_v curve
  double responses = 1.0;
};

struct CalibrationSpec {
  std::vector<FreeParameter> free;
  std::vector<Target> targets;               // ascending pressure
  Objective objective = Objective::curves;
  Mode mode = Mode::surrogate;
  Weights weights;
  std::vector<std::string> responses{"phi_peak_deg", "phi_cs_deg", "psi_max_deg", "E50_MPa"};
  int budget_runs = 60;
  std::optional<double> budget_particle_steps;  // estimated particle-timesteps of the new runs
  bool extend_bounds = true;
  int initial_samples = 0;   // 0: 2 x (free + 1)
  double tolerance = 0.01;
  int patience = 4;
  int grid_points = 40;
  int replicate_seeds = 1;
  int low_fidelity_particles = 0;  // > 0: multi-fidelity, the space-filling points on this many particles
  std::map<std::string, double> set_values;        // numeric settings for every run
  std::map<std::string, std::string> set_choices;  // choice settings for every run
  std::string recordings_dir;                      // resolved folder ("" with targets)
  // Porosity from the recordings' initial void ratio (porosity_mapping.hpp).
  PorosityMapping porosity_mapping = PorosityMapping::automatic;  // automatic, direct or relative_density
  double porosity_tolerance = 0.003;
  std::optional<std::pair<double, double>> void_ratio_limits;     // the design's e_min, e_max
  std::optional<PorosityLimits> sphere_porosity_limits;           // the design's (source "design")
  // "FILE:LINE: ..." for inputs that are valid but doubtful (bounds beyond
  // the physical range, a specimen too small to tell): printed, and kept in
  // the result's notes.
  std::vector<std::string> warnings;
  // What the result's notes repeat about the inputs (measured porosity limits).
  std::vector<std::string> notes;
};

// Reads the [calibration] section of a calibrate/diagnose design (and the
// recordings it names). Throws engine::InputError naming the file, line and
// key at fault: unknown keys, a free key that is not numeric, bounds outside
// the key's declared range or not ascending, a missing or empty recordings
// folder, a recording that fails to read (its own file:line), a held-out
// pressure no recording has, an objective of curves with targets only.
CalibrationSpec read_calibration_spec(const Design& design);

// Replaces the design's holdout_kPa (`calibrate --holdout`): the tests at
// these pressures are held out, the others fitted. Throws
// engine::InputError for a pressure no test has, or when no test is left
// to fit.
void hold_out_pressures(CalibrationSpec& spec, const std::vector<double>& pressures_kPa);

// The complete inputs of one DEM run: the base spec with the settings, the
// free values (key units, in spec.free order), the target's pressure,
// porosity, specimen shape and size and measurement, and the seed; at low
// fidelity, spec.low_fidelity_particles particles.
engine::TriaxialSpec spec_for(const Design& design, const CalibrationSpec& spec, const Target& target,
                              const std::vector<double>& values, std::uint64_t seed,
                              Fidelity fidelity = Fidelity::high);

// Coded coordinates in [-1, 1] (log space for log_scale parameters).
std::vector<double> to_coded(const std::vector<FreeParameter>& free, const std::vector<double>& values);
std::vector<double> from_coded(const std::vector<FreeParameter>& free, const std::vector<double>& coded);

// The keys of the free parameters whose value is on a bound
// (analysis::on_bound of its coded value), in spec order.
std::vector<std::string> keys_on_bound(const std::vector<FreeParameter>& free, const std::vector<double>& values);

// A fitted value outside what the material itself can have (the parameter
// table's physical range, engine/params/parameter_table.hpp): a finding
// about the answer, not an answer.
struct BeyondPhysicalRange {
  std::string key;
  double value = 0.0;            // key units
  double physical_min = 0.0;     // key units
  double physical_max = 0.0;
  std::string source;            // where the range comes from
  // The calibration's valley for the key (key units), when it measured one:
  // the values whose predicted misfit is within the replicate scatter of
  // the best. The answer is held beyond the range only when the WHOLE
  // valley is: a best value just past a limit whose valley reaches back
  // into the range is a value the recordings cannot tell from a physical
  // one (a LIGGGHTS control with mu 0.5 calibrates to 0.54).
  std::optional<std::array<double, 2>> valley;
  bool whole_valley_beyond = false;
};

// The free parameters whose value lies outside its declared physical range
// (keys without one are never listed, nor a value below a range whose lower
// side is a numerical choice: a softened E), in spec order.
std::vector<BeyondPhysicalRange> beyond_physical_range(const std::vector<FreeParameter>& free,
                                                       const std::vector<double>& values);

// ---- Misfit (pure functions) -------------------------------------------

// The misfit of one simulated test against its target. Curves: both curves
// are interpolated onto a common grid of `grid_points` axial strains over
// (0, min(recorded, simulated final strain)]; the q residual is in q/sigma3,
// normalised by the recorded peak q/sigma3; the eps_v residual is normalised
// by the recorded eps_v range (max - min, at least 1e-3). Each curve's
// misfit is its normalised RMSE. Responses: RMS of the relative errors
// (sim - target)/|target| of the named responses the target has.
// total = sqrt of the weighted mean of the squares of the parts the
// objective uses.
struct TestMisfit {
  double q = 0.0;           // NRMSE of q/sigma3 (NaN when no curve)
  double volumetric = 0.0;  // NRMSE of eps_v
  double responses = 0.0;   // RMS relative error
  double total = 0.0;
};
TestMisfit test_misfit(const engine::TestCurve& simulated, const std::map<std::string, double>& simulated_responses,
                       const Target& target, const CalibrationSpec& spec);

// Overall misfit: sqrt(mean over tests of total^2).
double overall_misfit(const std::vector<TestMisfit>& tests);

// The features a surrogate models for one test: q/sigma3 and eps_v on the
// common grid, then the responses in spec.responses order (NaN when absent).
std::vector<double> strain_grid(const Target& target, double simulated_final_strain, int points);
double interpolate(const std::vector<double>& x, const std::vector<double>& y, double at);

// ---- The calibration ------------------------------------------------------

// One DEM-evaluated parameter point: every fitted test (and held-out tests
// when run), one entry per (target, seed).
struct TestRun {
  int target = 0;  // index into spec.targets
  std::uint64_t seed = 0;
  std::string key;  // run key in the database
  bool ok = false;
  std::string error;
  engine::TestCurve curve;
  std::map<std::string, double> responses;  // with porosity_at_shear, coordination_at_shear, specimen_to_d50
  std::int64_t particles = 0;               // of the run's specimen (0: unknown)
  TestMisfit misfit;
};

struct Evaluation {
  std::vector<double> values;     // key units, spec.free order
  std::vector<TestRun> runs;
  double misfit = 0.0;            // overall over fitted targets; NaN when a run failed
  std::string origin;             // "stored", "space-filling", "surrogate", "exploration", "direct", "replicate"
  int new_runs = 0;               // DEM runs this evaluation cost (0 when all were stored)
  Fidelity fidelity = Fidelity::high;  // low: explored on the small specimens, never an answer
  double particle_steps = 0.0;    // of the new runs, as the cost model estimates them (0 without one)
};

// Runs (or finds stored) DEM tests. The calibration asks for a batch of
// points at once, so an implementation can run them in parallel.
class Evaluator {
 public:
  virtual ~Evaluator() = default;
  // For each point, the runs of the given targets at the given seeds, on
  // the specimens of the given fidelity.
  virtual std::vector<Evaluation> evaluate(const std::vector<std::vector<double>>& points,
                                           const std::vector<int>& targets, const std::vector<std::uint64_t>& seeds,
                                           const std::string& origin, Fidelity fidelity) = 0;
  // Points already stored that fit the design at that fidelity (no DEM cost).
  virtual std::vector<Evaluation> stored(const std::vector<int>& targets, const std::vector<std::uint64_t>& seeds,
                                         Fidelity fidelity) = 0;
};

// The valley of near-equivalent parameter sets: surrogate points whose
// predicted misfit is within the threshold (best verified misfit combined
// with the replicate scatter) of the best.
struct Valley {
  double threshold = 0.0;
  double surrogate_error = 0.0;             // RMS predicted - verified misfit near the best
  int samples = 0;                          // surrogate points inside
  std::vector<double> lower, upper;         // per free parameter (key units)
  std::vector<std::vector<double>> correlation;  // of the coded values inside
  std::vector<bool> identified;             // range below 25 % of the bounds
  std::vector<std::string> combinations;    // plain words for the poorly determined directions
  std::vector<std::vector<double>> points;  // up to 400 points inside (key units), for the figure
};

struct CalibrationResult {
  std::vector<FreeParameter> free;
  std::vector<double> best;                 // key units
  double best_misfit = 0.0;                 // verified, overall over fitted targets
  std::vector<TestRun> best_runs;           // the verification runs at best (fitted and held out)
  std::vector<Evaluation> history;          // every evaluation, in order
  int runs_used = 0;                        // new DEM runs
  int low_fidelity_runs = 0;                // of them, on the small specimens (multi-fidelity)
  double particle_steps_used = 0.0;         // of the new runs, as the cost model estimates them (0 without one)
  int runs_reused = 0;                      // stored runs used
  int failed_runs = 0;
  bool budget_exhausted = false;
  bool converged = false;
  std::string stop_reason;
  std::string surrogate;                    // what was modelled, in words
  double replicate_scatter = -1.0;          // overall misfit between replicate seeds at best (< 0: not measured)
  std::optional<double> holdout_misfit;     // overall over held-out targets at best
  Valley valley;
  std::vector<std::string> on_bound;        // keys of the answer's parameters on a bound (of `free`, as widened)
  std::vector<BoundExtension> bound_extensions;  // in the order they were made
  std::vector<std::string> notes;           // NLopt failures, failed runs, porosity choices
};

// The same for a calibration's answer, each finding with the answer's
// valley for its key and whether the whole valley lies beyond the range
// (no valley measured: never whole_valley_beyond, the value alone cannot
// say how far the recordings pin it).
std::vector<BeyondPhysicalRange> beyond_physical_range(const CalibrationResult& result);

// The particle-timesteps one run of spec.targets[target] costs at the free
// values (key units, spec.free order) on the specimens of a fidelity: the
// cost model's estimate (run_cost.hpp builds it from a design).
using RunParticleSteps = std::function<double(const std::vector<double>& values, int target, Fidelity fidelity)>;

struct CalibrateOptions {
  std::function<bool()> cancelled;
  std::function<void(const std::string&)> log;  // one line per step
  // Starting point (key units) for the direct mode and the first local
  // search; empty: the centre of the bounds.
  std::vector<double> start;
  // Points (key units) evaluated before the space-filling design, in the
  // surrogate mode (a diagnosis puts a line through the base answer along
  // a candidate's parameter here); they count against the budget.
  std::vector<std::vector<double>> initial_points;
  // Points (key units) found by another route that compete with the
  // search's best for the answer (a diagnosis passes a candidate's
  // linearised joint fits). The search's best at the design's seeds is the
  // luckiest of its evaluations, and a point as good in the mean loses to
  // that luck; so when any of them was evaluated, each and the best are run
  // once more at the selection seed (the design's last seed + 2000, a
  // packing none was searched on and the replicate packings are not), and
  // the lowest misfit over both is the answer. The replicate packings then
  // judge that answer alone.
  std::vector<std::vector<double>> finalists;
  // A finalist whose misfit at the design's seeds is more than this above
  // the search's best there cannot win that choice, and is not run again:
  // its selection runs go back to the search. A diagnosis passes its
  // packing quantile Q: by the triangle inequality a contender's misfit
  // moves from one packing to another by at most the misfit between the
  // two packings (at most Q, at the packing quantile's level), so the
  // finalist's mean over both packings can be the lower only if it is less
  // than Q worse at the first (a gap D needs D - 2Q < -D). Infinite: every
  // finalist is run.
  double finalist_margin = std::numeric_limits<double>::infinity();
  // The runs' final axial strain (the base spec's): the surrogate's strain
  // grids end at the smaller of it and each recording's last strain.
  double final_axial_strain = 0.15;
  // The cost of a run; needed for spec.budget_particle_steps (without it,
  // particle_steps_used stays 0).
  RunParticleSteps run_particle_steps;
};

// The calibration loop (surrogate or direct mode, spec.mode). Never throws
// for failed runs, NLopt failures or an exhausted budget: the result says
// what was reached. Throws engine::InputError only for a spec it cannot use.
CalibrationResult calibrate(const CalibrationSpec& spec, const std::vector<std::uint64_t>& seeds, Evaluator& evaluator,
                            const CalibrateOptions& options = {});

// calibration.json: parameters, misfit {overall, per_test}, runs_used,
// budget_exhausted, and the rest of the result.
std::string result_json(const CalibrationSpec& spec, const CalibrationResult& result);

}  // namespace triaxcal::study::calibration
