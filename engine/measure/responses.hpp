#pragma once
// The macroscopic responses of a drained triaxial test (docs/design.md
// section 5), computed by one function from a TestCurve, so a simulation
// and a laboratory recording are measured the same way.
//
// Inputs follow the output convention: compression and contraction
// positive, strains as fractions, q and sigma3 in kPa.
#include <string>
#include <utility>
#include <vector>

#include "engine/measure/test_curve.hpp"

namespace triaxcal::engine {

// Windows of the responses that are fits rather than single values. Each is
// a choice a user may want to know when comparing with published numbers.
namespace response_windows {
// Initial window (E0, nu0): the rows from the start of shear to the first
// row where q reaches this fraction of q_peak; E0 and d eps_v / d eps_a are
// least-squares slopes over it. On the recordings of designs/data the
// first fifth of the rise is nearly straight (seating makes it slightly
// concave up) and holds 14-16 rows, enough to average out the 1.2e-5 steps
// of the volume gauge (a quadratic fit for the tangent at zero was tried:
// on these data it moves by tens of percent with the window's size). The
// price is on strongly curved curves: the slope is close to the secant at
// the window's end, so for a hyperbola q = E0 e / (1 + E0 e / q_ult) it
// reads about (1 - 0.2 q_peak / q_ult) E0. Compare E0 between curves
// measured the same way, and give simulations dense output at small strain.
inline constexpr double kInitialQFraction = 0.20;
// ...but never fewer rows than this, when the output is sparse.
inline constexpr std::size_t kMinInitialRows = 4;

// Dilation (psi_max): d = -d eps_v / d eps_a is the least-squares slope over
// a moving window of this width in axial strain, centred on each row
// (contiguous rows within half the width). One percent of axial strain holds
// 6-200 rows of the recordings, so a 1.2e-5 volume step moves d by about
// 1e-3, and a single glitch row (a jump of the axial gauge) cannot set the
// maximum on its own. The choice matters at the level of a few degrees:
// a width of 0.5 % or 2 % moves psi_max of the recordings by 1.5-3 deg
// (narrower: steeper), so compare psi_max only between curves measured
// with the same width. At 50 kPa the 1 % value (d = 0.86) agrees with
// Rowe's stress-dilatancy at the peak for phi_cv of 33-35 deg.
inline constexpr double kDilationWindowStrain = 0.01;
// A window counts only if it reaches at least this fraction of its half
// width on both sides of its centre and holds at least kMinDilationRows
// rows: this drops the one-sided windows at the ends of the test and
// windows of clustered rows. Output must therefore be finer than about
// 0.5 % axial strain for psi_max to exist (NaN otherwise).
inline constexpr double kMinDilationSideFraction = 0.5;
inline constexpr std::size_t kMinDilationRows = 3;
// Rows that repeat the axial strain of the row before (the 50 kPa recording
// repeats its last axial strain over 4 rows twice while eps_v still moves:
// the press has stopped) have no axial strain increment of their own; only
// the first row of such a run enters the dilation slopes.

// Critical state (phi_cs): the mean of the mobilised friction angle over the
// rows in the last 20 % of the axial strain range. Sand tests end at 15-25 %
// axial strain, where q has levelled off; the last fifth is past the
// softening after the peak in dense specimens and still has many rows.
inline constexpr double kCriticalStateFraction = 0.20;
}  // namespace response_windows

struct Responses {
  double phi_peak_deg = 0.0;          // max asin((s1 - s3)/(s1 + s3)) over the test
  double q_peak_kPa = 0.0;            // max q
  double axial_strain_at_peak = 0.0;  // eps_a at the (first) max of q
  double E50_MPa = 0.0;               // secant modulus at q = q_peak / 2
  double E0_MPa = 0.0;                // initial tangent modulus (initial window)
  double nu0 = 0.0;                   // initial Poisson's ratio (initial window)
  double psi_max_deg = 0.0;           // max dilation angle (negative: only contracts)
  double phi_cs_deg = 0.0;            // mean mobilised friction angle, end of test
  double max_contraction = 0.0;       // max eps_v (0 for a specimen that only dilates)
  double volumetric_strain_at_end = 0.0;
};

// The responses of one test. Throws InputError for a curve that cannot
// carry them: columns of different lengths, fewer than 3 rows, a
// non-positive confining pressure or no positive q. A response whose window
// holds too few distinct rows is NaN rather than a made-up number.
Responses compute_responses(const TestCurve& curve);

// (name, value) pairs in a fixed order, names with units as in
// responses.json; NaN stands for "not measurable from this curve".
std::vector<std::pair<std::string, double>> named_values(const Responses& responses);

// Mobilised friction angle [deg]: sin phi = (s1 - s3)/(s1 + s3) with
// s1 = q + s3, i.e. sin phi = q / (q + 2 s3) (docs/design.md section 5).
double mobilised_friction_deg(double q_kPa, double sigma3_kPa);

// Dilation angle [deg] from d = -d eps_v / d eps_a (contraction positive):
// sin psi = d / (2 + d). Clamped to -90 deg for d <= -1, where a real
// triaxial compression cannot go (the radius would shrink).
double dilation_angle_deg(double d);

}  // namespace triaxcal::engine
