#include "engine/measure/responses.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "engine/core/errors.hpp"
#include "engine/measure/least_squares.hpp"

namespace triaxcal::engine {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kDegPerRad = 180.0 / std::numbers::pi;

void check_curve(const TestCurve& c) {
  const std::size_t n = c.size();
  if (c.deviator_stress_kPa.size() != n || c.volumetric_strain.size() != n)
    throw InputError("responses: curve columns differ in length");
  if (n < 3) throw InputError("responses: the curve needs at least 3 rows, it has " + std::to_string(n));
  if (!(c.confining_pressure_kPa > 0.0))
    throw InputError("responses: confining pressure must be positive");
}

// Index of the first row of the maximum q.
std::size_t peak_index(const TestCurve& c) {
  const auto& q = c.deviator_stress_kPa;
  return static_cast<std::size_t>(std::max_element(q.begin(), q.end()) - q.begin());
}

// One past the last row of the initial window: rows 0..k where k is the
// first row with q >= kInitialQFraction q_peak, widened to kMinInitialRows
// rows when the output is sparse, and never past the peak.
std::size_t initial_window_end(const TestCurve& c, std::size_t peak) {
  using namespace response_windows;
  const auto& q = c.deviator_stress_kPa;
  const double q_limit = kInitialQFraction * q[peak];
  std::size_t k = 0;
  while (k < peak && q[k] < q_limit) ++k;
  return std::min(std::max(k + 1, kMinInitialRows), peak + 1);
}

// E50: the secant from the start of shear (eps_a[0], q = 0) to the point
// where q first reaches q_peak / 2, interpolated linearly between the two
// rows that bracket it.
double secant_modulus_50_MPa(const TestCurve& c, std::size_t peak) {
  const auto& q = c.deviator_stress_kPa;
  const auto& ea = c.axial_strain;
  const double q50 = 0.5 * q[peak];
  if (q[0] >= q50) return kNaN;
  std::size_t i = 1;
  while (q[i] < q50) ++i;  // stops at the peak at the latest
  const double t = (q50 - q[i - 1]) / (q[i] - q[i - 1]);
  const double e50 = ea[i - 1] + t * (ea[i] - ea[i - 1]) - ea[0];
  return e50 > 0.0 ? q50 / e50 / 1000.0 : kNaN;  // kPa -> MPa
}

// psi_max: the largest d = -d eps_v / d eps_a over the moving windows of
// response_windows, then sin psi = d / (2 + d), which rises with d.
double max_dilation_angle_deg(const TestCurve& c) {
  using namespace response_windows;
  // The first row of each run of equal axial strain (see response_windows).
  std::vector<double> ea, ev;
  for (std::size_t i = 0; i < c.size(); ++i)
    if (i == 0 || c.axial_strain[i] != c.axial_strain[i - 1]) {
      ea.push_back(c.axial_strain[i]);
      ev.push_back(c.volumetric_strain[i]);
    }
  const std::size_t n = ea.size();
  // A hair of tolerance so that rows exactly half a width apart (uniform
  // output) fall inside whatever the rounding of their strains.
  const double half = 0.5 * kDilationWindowStrain * (1.0 + 1e-9);
  const double min_side = kMinDilationSideFraction * 0.5 * kDilationWindowStrain * (1.0 - 1e-9);
  double d_max = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t lo = i, hi = i + 1;
    while (lo > 0 && std::abs(ea[lo - 1] - ea[i]) <= half) --lo;
    while (hi < n && std::abs(ea[hi] - ea[i]) <= half) ++hi;
    if (hi - lo < kMinDilationRows) continue;
    const auto [mn, mx] = std::minmax_element(ea.begin() + static_cast<std::ptrdiff_t>(lo),
                                              ea.begin() + static_cast<std::ptrdiff_t>(hi));
    if (ea[i] - *mn < min_side || *mx - ea[i] < min_side) continue;
    const double slope = least_squares_slope(ea, ev, lo, hi);
    if (std::isfinite(slope)) d_max = std::max(d_max, -slope);
  }
  return std::isfinite(d_max) ? dilation_angle_deg(d_max) : kNaN;
}

// phi_cs: mean mobilised friction angle over the rows whose axial strain
// lies in the last kCriticalStateFraction of the range from the start.
double critical_state_friction_deg(const TestCurve& c) {
  using namespace response_windows;
  const auto& ea = c.axial_strain;
  const double e_end = *std::max_element(ea.begin(), ea.end());
  const double e_from = ea[0] + (1.0 - kCriticalStateFraction) * (e_end - ea[0]);
  double sum = 0.0;
  int count = 0;
  for (std::size_t i = 0; i < c.size(); ++i)
    if (ea[i] >= e_from) {
      sum += mobilised_friction_deg(c.deviator_stress_kPa[i], c.confining_pressure_kPa);
      ++count;
    }
  return count > 0 ? sum / count : kNaN;
}

}  // namespace

double mobilised_friction_deg(double q_kPa, double sigma3_kPa) {
  const double denominator = q_kPa + 2.0 * sigma3_kPa;  // s1 + s3
  if (!(denominator > 0.0)) return kNaN;
  return std::asin(std::clamp(q_kPa / denominator, -1.0, 1.0)) * kDegPerRad;
}

double dilation_angle_deg(double d) {
  if (d <= -1.0) return -90.0;
  return std::asin(d / (2.0 + d)) * kDegPerRad;
}

Responses compute_responses(const TestCurve& c) {
  check_curve(c);
  const auto& q = c.deviator_stress_kPa;
  const auto& ea = c.axial_strain;
  const auto& ev = c.volumetric_strain;
  const std::size_t peak = peak_index(c);
  if (!(q[peak] > 0.0)) throw InputError("responses: the deviator stress never becomes positive");

  Responses r;
  r.q_peak_kPa = q[peak];
  r.axial_strain_at_peak = ea[peak];
  // sin phi = q / (q + 2 s3) rises with q, so its maximum is at the peak of q.
  r.phi_peak_deg = mobilised_friction_deg(q[peak], c.confining_pressure_kPa);
  r.E50_MPa = secant_modulus_50_MPa(c, peak);

  // Initial window: E0 = d q / d eps_a and, from eps_v = eps_a + 2 eps_r
  // (small strains, compression positive) and nu = -eps_r / eps_a,
  // nu0 = (eps_a - eps_v) / (2 eps_a) = (1 - d eps_v / d eps_a) / 2, both
  // slopes by least squares. A specimen that dilates from the start has
  // d eps_v / d eps_a < 0 and so nu0 > 0.5, as its radius grows faster than
  // at constant volume.
  const std::size_t w = initial_window_end(c, peak);
  r.E0_MPa = least_squares_slope(ea, q, 0, w) / 1000.0;
  r.nu0 = 0.5 * (1.0 - least_squares_slope(ea, ev, 0, w));

  r.psi_max_deg = max_dilation_angle_deg(c);
  r.phi_cs_deg = critical_state_friction_deg(c);
  r.max_contraction = *std::max_element(ev.begin(), ev.end());
  r.volumetric_strain_at_end = ev.back();
  return r;
}

std::vector<std::pair<std::string, double>> named_values(const Responses& r) {
  return {{"phi_peak_deg", r.phi_peak_deg},
          {"psi_max_deg", r.psi_max_deg},
          {"E50_MPa", r.E50_MPa},
          {"E0_MPa", r.E0_MPa},
          {"nu0", r.nu0},
          {"phi_cs_deg", r.phi_cs_deg},
          {"q_peak_kPa", r.q_peak_kPa},
          {"axial_strain_at_peak", r.axial_strain_at_peak},
          {"max_contraction", r.max_contraction},
          {"volumetric_strain_at_end", r.volumetric_strain_at_end}};
}

}  // namespace triaxcal::engine
