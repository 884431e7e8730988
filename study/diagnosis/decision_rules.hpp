#pragma once
// The decision of `triaxcal diagnose` (issue 15, items 1 and 4): every
// threshold the answer depends on, in one place, and the pure rules that
// turn the measured numbers into one of three answers (docs/diagnosis.md,
// "The decision"):
//
//   "none"         the base model fits within the packing scatter;
//   a catalog name a candidate that, modelled, (a) fits within the packing
//                  scatter, (b) leaves no significant mismatch where its
//                  signature is largest and makes none new, (c) is plausible
//                  for the material class, and beats noise (paired t test,
//                  relative gain, strength, AIC);
//   "unexplained"  neither: with the best candidate's partial gain, the
//                  cells that remain, and the candidates left untested.
//
// No DEM here: the driver (diagnose.cpp) measures, these rules judge, so
// each rule can be tested on numbers alone.
#include <optional>
#include <string>
#include <vector>

namespace triaxcal::study::diagnosis {

inline constexpr const char* kAnswerNone = "none";
inline constexpr const char* kAnswerUnexplained = "unexplained";

// Read from [diagnosis] (diagnosis_spec.hpp); defaults and where each comes from.
struct DecisionRules {
  // One-sided significance level of the paired t test on the gain (and the
  // tail of the plausibility margin): the conventional 5 %, a first
  // principle of the test, not tuned.
  double significance = 0.05;
  // The quantile of the misfit between two packings of one model that a
  // fitting model may reach (rule a, and "none"): 95 %, so a model that
  // lacks nothing is called unexplained one time in twenty at most; the
  // complement of `significance`, not tuned.
  double packing_quantile = 0.95;
  // The least gain, relative to the base misfit, worth a name: a tenth.
  // Set on triaxcal's own concealed benchmark (bench/diagnosis_confusion.sh,
  // issue 7), which the foreign-engine test set of issue 15 does not share.
  double min_relative_gain = 0.1;
  // The least calibrated strength of an effect relative to its probe
  // (coded distance from its off value) that counts as the effect on: a
  // tenth. Set on triaxcal's own concealed benchmark (issue 7: a control's
  // 0.04 of the probe's cohesion stayed below it, end restraint's 0.15
  // above it).
  double min_strength = 0.1;
  // The share of the unabsorbed residual a candidate's signature must
  // explain to be re-calibrated: 0.15, set on triaxcal's own concealed
  // benchmark (issue 7); a screen for the budget, not a ground for a name.
  double min_score = 0.15;
  // "Where its signature is largest" (rule b): the fewest curve/pressure
  // pieces that hold more than this share of its projected energy; a
  // majority, from first principles.
  double signature_share = 0.5;
  // The confining pressure of the plausibility test (material_class.hpp):
  // 10 kPa, low enough that an intercept dominates the strength of a sand
  // tested at 50-400 kPa, still a pressure a triaxial cell holds.
  double plausibility_pressure_kPa = 10.0;
};

// The one-sided critical value t_{1 - significance} of Student's t with
// pairs - 1 degrees of freedom (Boost.Math students_t quantile): 2.92 for
// 3 pairs at 5 %. NaN with fewer than 2 pairs.
double t_critical(int pairs, double significance);

// Rule b asks that NO cell of a candidate's mismatch map be significant
// where its signature is largest, and none newly: a question about the
// whole map, not about one cell. At the map's own two standard deviations
// per cell (mismatch_map.hpp, about 5 % two-sided each), a model that
// lacks nothing fails it with 30 cells 1 - 0.95^30 = 79 % of the time; and
// a scatter estimated from a handful of seeds is itself uncertain. So a
// cell counts for rule b when its statistic (mismatch_map.hpp cell_test,
// Student's t with the replicates' degrees of freedom) exceeds the
// Bonferroni level over the map's cells:
//   z = t^-1_df(1 - significance / (2 cells))   (Boost.Math students_t;
//       the normal quantile for df = 0, a scatter not estimated)
// 3.14 for 30 cells at 5 % with a known scatter, 5.40 with 6 degrees of
// freedom: the chance that any cell of a fitting model's map counts is
// then at most `significance`. NaN for cells < 1.
double family_wise_multiplier(int cells, double significance, int degrees_of_freedom = 0);

// The `quantile` of the misfit between two packings of the same model,
// from s, the RMS of such misfits (the replicate scatter), and the number
// of independent pieces of evidence the misfit averages over (the mismatch
// map's cells: 5 ranges x 2 curves x fitted tests). A squared misfit is a
// mean of squared normalised differences; with nu independent cells it is
// s^2 chi^2_nu / nu (a Gaussian difference per cell), so
//   Q = s sqrt(chi^2_{nu, quantile} / nu)       (Boost.Math chi_squared)
// 1.21 s for 3 tests at 95 %. NaN when s is not positive or nu < 1.
double packing_misfit_quantile(double replicate_scatter, int independent_cells, double quantile);

// A curve at one confining pressure, as the mismatch map names them.
struct CurvePiece {
  std::string curve;  // "q/sigma3" or "eps_v"
  double confining_pressure_kPa = 0.0;
  bool operator==(const CurvePiece&) const = default;
};

// The pieces holding the largest shares of a signature's energy, largest
// first, until together they hold more than `share` of the total.
std::vector<CurvePiece> where_largest(const std::vector<std::pair<CurvePiece, double>>& energy, double share);

// What the driver measured for one modelled candidate.
struct CandidateMeasurements {
  std::string name;
  std::vector<double> paired_gains;  // base - candidate misfit, replicate seed by seed
  double misfit = 0.0;               // its mean misfit at the replicate seeds (m1)
  double aic_change = 0.0;           // AIC(candidate) - AIC(base)
  double strength = 0.0;             // calibrated strength over the probe's
  std::vector<std::string> remaining_cells;  // significant in its map where its signature is largest
  std::vector<std::string> new_cells;        // significant in its map, not in the base's
  // Its signature's energy per curve and pressure (the driver's
  // projection): what tells it from another candidate (telling_apart).
  std::vector<std::pair<CurvePiece, double>> signature_energy;
  // Plausibility (material_class.hpp), when measured: the low-pressure q_f
  // (mean over seeds) and its seed-to-seed standard deviation, and the
  // largest the class allows (infinite: no limit).
  struct Plausibility {
    double deviator_kPa = 0.0;
    double scatter_kPa = 0.0;
    int seeds = 0;
    double allowed_kPa = 0.0;
  };
  std::optional<Plausibility> plausibility;
  // Rule c as well: each fitted value whose whole calibration valley lies
  // beyond the physical range of grains of the declared class
  // (material_class.hpp grain_ranges_apply), in words with its numbers;
  // empty where none is or the class declares no such range.
  std::vector<std::string> held_beyond_physical_range;
};

struct CandidateVerdict {
  double gain = 0.0;        // mean paired gain
  double gain_error = 0.0;  // its standard error
  double t = 0.0;           // gain / gain_error
  double t_needed = 0.0;
  bool beyond_noise = false;         // t test, relative gain and strength passed
  bool fits_within_scatter = false;  // rule a: misfit <= packing quantile
  bool mismatch_resolved = false;    // rule b
  bool plausible = false;            // rule c (false when not measured)
  bool aic_better = false;
  bool qualifies = false;            // all of the above
  std::vector<std::string> failed;   // each failed rule, in words with its numbers
  std::string implausible;           // rule c's reason when it failed (empty otherwise)
};

// Judges one candidate against the base misfit m0 and the packing quantile.
CandidateVerdict judge(const CandidateMeasurements& c, double base_misfit, double packing_quantile,
                       const DecisionRules& rules);

// A modelled candidate, a candidate that could not be tested (its probe,
// re-calibration or replicate runs failed, or the budget ended), and what
// the base calibration left.
struct DecisionInput {
  bool base_available = true;   // the base calibration has an answer
  double base_misfit = 0.0;     // m0
  double packing_quantile = 0.0;  // Q (NaN: not measured)
  std::string bounds_unresolved;  // why a base bound that could be widened was not (empty: none)
  // The base answer's values held beyond the grains' physical range, as
  // CandidateMeasurements says: a base that fits only with them is not
  // `none` (the fit is a finding: the parameter took up what is missing).
  std::vector<std::string> base_held_beyond_physical_range;
  std::vector<std::pair<CandidateMeasurements, CandidateVerdict>> modelled;
  std::vector<std::pair<std::string, std::string>> untested;  // name, why
  std::vector<std::string> base_significant_cells;
};

// Two explanations that both qualify fit the same tests within their
// packing scatter: the tests cannot tell them apart. What could is a test
// where their effects on the curves differ most. Each signature's share of
// its energy at each fitted pressure (over both curves) says where its
// effect sits; the pressure where the two shares differ most is where they
// part, and an effect growing toward the end of the tested range grows
// beyond it, so the test is one beyond that end (below the lowest or above
// the highest pressure; at a middle pressure, one there with an
// unload-reload loop, the small-strain stiffness being the curves' part
// three pressures do not sample apart). With two pressures the shares are
// complements and both ends part alike: a test beyond either end, each
// effect growing toward its own. Empty without signatures.
std::string telling_apart(const CandidateMeasurements& a, const CandidateMeasurements& b);

struct Decision {
  std::string missing_physics;  // a catalog name, "none" or "unexplained"
  // When more than one candidate qualifies: all of them, the named one
  // first (the lowest AIC change), and the test that would tell the named
  // one from the next.
  std::vector<std::string> equivalent_explanations;
  std::string telling_apart;
  int chosen = -1;              // index into modelled when a name
  int best_partial = -1;        // the largest mean gain among the modelled, when unexplained
  std::vector<std::string> remaining_mismatch;  // cells that remain (the best partial's, else the base's)
  std::string reason;           // plain words
};

Decision decide(const DecisionInput& in);

}  // namespace triaxcal::study::diagnosis
