#include "engine/measure/responses.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "engine/core/errors.hpp"
#include "engine/measure/least_squares.hpp"

using namespace triaxcal::engine;

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

// Kondner's hyperbola q = eps / (a + b eps): initial tangent 1/a,
// asymptote 1/b; it rises to the end, so its peak is its last row.
struct Hyperbola {
  double E0_kPa = 60.0e3, q_ult_kPa = 500.0;
  [[nodiscard]] double q(double ea) const { return ea / (1.0 / E0_kPa + ea / q_ult_kPa); }
  [[nodiscard]] double strain_at(double q) const { return q / (E0_kPa * (1.0 - q / q_ult_kPa)); }
};

TestCurve sampled(double sigma3, int rows, double final_strain, auto q_of, auto ev_of) {
  TestCurve c;
  c.confining_pressure_kPa = sigma3;
  for (int i = 0; i < rows; ++i) {
    const double ea = final_strain * i / (rows - 1);
    c.axial_strain.push_back(ea);
    c.deviator_stress_kPa.push_back(q_of(ea));
    c.volumetric_strain.push_back(ev_of(ea));
  }
  return c;
}

}  // namespace

TEST_CASE("hyperbolic q: peak, phi_peak and E50 as the equations give", "[measure]") {
  const Hyperbola h;
  const double s3 = 100.0, final_strain = 0.15;
  const auto c = sampled(s3, 3001, final_strain, [&](double e) { return h.q(e); }, [](double e) { return 0.3 * e; });
  const auto r = compute_responses(c);

  const double q_peak = h.q(final_strain);
  CHECK(r.q_peak_kPa == Approx(q_peak).epsilon(1e-12));
  CHECK(r.axial_strain_at_peak == Approx(final_strain));
  // sin phi = q / (q + 2 s3)
  CHECK(r.phi_peak_deg == Approx(std::asin(q_peak / (q_peak + 2.0 * s3)) * kDeg).epsilon(1e-12));
  // E50 = (q_peak / 2) / eps_50 with eps_50 from the inverse hyperbola;
  // linear interpolation between rows 5e-5 apart costs < 1e-4.
  const double q50 = 0.5 * q_peak;
  CHECK(r.E50_MPa == Approx(q50 / h.strain_at(q50) / 1000.0).epsilon(1e-4));
  // E0: the least-squares slope up to q = q_peak / 5 reads close to the
  // secant there (response_windows), below the true initial tangent 1/a.
  const double q_w = response_windows::kInitialQFraction * q_peak;
  const double secant = q_w / h.strain_at(q_w) / 1000.0;
  CHECK(r.E0_MPa < h.E0_kPa / 1000.0);
  CHECK(r.E0_MPa == Approx(secant).epsilon(0.02));
  // eps_v = 0.3 eps_a: nu0 = (1 - 0.3) / 2, contraction throughout.
  CHECK(r.nu0 == Approx(0.35).epsilon(1e-12));
  CHECK(r.max_contraction == Approx(0.3 * final_strain));
  CHECK(r.volumetric_strain_at_end == Approx(0.3 * final_strain));
}

TEST_CASE("an initially linear q gives E0 exactly", "[measure]") {
  // Linear at E to 40 % of the peak, then a softer rise to the peak at 5 %
  // and a plateau: the initial window (to q_peak / 4) is all linear.
  const double E = 80.0e3, q_peak = 400.0, e1 = 0.4 * q_peak / E;
  auto q = [&](double e) {
    if (e <= e1) return E * e;
    return std::min(q_peak, 0.4 * q_peak + 0.6 * q_peak * (e - e1) / (0.05 - e1));
  };
  const auto r = compute_responses(sampled(200.0, 301, 0.15, q, [](double) { return 0.0; }));
  CHECK(r.E0_MPa == Approx(80.0).epsilon(1e-9));
  CHECK(r.nu0 == Approx(0.5));  // no volume change: isochoric
  CHECK(r.q_peak_kPa == Approx(q_peak));
}

TEST_CASE("linear dilation gives its dilation angle; nu0 from the initial contraction", "[measure]") {
  // Contraction eps_v = c eps_a to eps_a = 0.02, then dilation at a constant
  // rate d = -d eps_v / d eps_a = 0.6: sin psi = d / (2 + d).
  const double c = 0.4, e1 = 0.02, d = 0.6;
  auto ev = [&](double e) { return e < e1 ? c * e : c * e1 - d * (e - e1); };
  const Hyperbola h{50.0e3, 400.0};
  auto q = [&](double e) { return h.q(e); };
  const double psi = std::asin(d / (2.0 + d)) * kDeg;

  SECTION("smooth") {
    const auto r = compute_responses(sampled(100.0, 1501, 0.15, q, ev));
    CHECK(r.psi_max_deg == Approx(psi).epsilon(1e-9));
    CHECK(r.nu0 == Approx((1.0 - c) / 2.0).epsilon(1e-9));
    CHECK(r.max_contraction == Approx(c * e1).epsilon(1e-3));
    CHECK(r.volumetric_strain_at_end == Approx(ev(0.15)));
  }
  SECTION("volume gauge steps of 1.2e-5 and repeated axial strain rows") {
    // As in designs/data/dobrany_sand_cid: eps_v quantised, and the last axial strain
    // repeated over 8 rows while q and eps_v still move.
    const double step = 1.2e-5;
    auto c_q = sampled(100.0, 151, 0.15, q, [&](double e) { return step * std::round(ev(e) / step); });
    for (int k = 1; k <= 8; ++k) {
      c_q.axial_strain.push_back(0.15);
      c_q.deviator_stress_kPa.push_back(q(0.15) + 0.3 * k);
      c_q.volumetric_strain.push_back(c_q.volumetric_strain.back() - 1.5e-4);
    }
    const auto r = compute_responses(c_q);
    REQUIRE(std::isfinite(r.psi_max_deg));
    CHECK(r.psi_max_deg == Approx(psi).margin(0.3));
    CHECK(r.nu0 == Approx((1.0 - c) / 2.0).margin(0.01));
  }
}

TEST_CASE("a dense sand that dilates from the start has nu0 above 0.5", "[measure]") {
  // eps_v = -0.2 eps_a (contraction positive): nu0 = (eps_a - eps_v) / (2 eps_a) = 0.6.
  const Hyperbola h;
  const auto r = compute_responses(sampled(50.0, 501, 0.1, [&](double e) { return h.q(e); }, [](double e) { return -0.2 * e; }));
  CHECK(r.nu0 == Approx(0.6).epsilon(1e-9));
  CHECK(r.max_contraction == 0.0);  // the first row
  CHECK(r.psi_max_deg == Approx(std::asin(0.2 / 2.2) * kDeg).epsilon(1e-9));
}

TEST_CASE("phi_cs is the mobilised friction angle over the last fifth of the test", "[measure]") {
  // A peak at 5 %, then a steady q_cs from 10 % to the end at 20 %.
  const double s3 = 100.0, q_cs = 250.0;
  auto q = [&](double e) {
    if (e < 0.05) return 400.0 * e / 0.05;
    if (e < 0.10) return 400.0 - (400.0 - q_cs) * (e - 0.05) / 0.05;
    return q_cs;
  };
  const auto r = compute_responses(sampled(s3, 401, 0.20, q, [](double e) { return -0.1 * e; }));
  CHECK(r.phi_cs_deg == Approx(std::asin(q_cs / (q_cs + 2.0 * s3)) * kDeg).epsilon(1e-12));
  CHECK(r.phi_cs_deg < r.phi_peak_deg);
  CHECK(r.axial_strain_at_peak == Approx(0.05));
  CHECK(r.E50_MPa == Approx(200.0 / 0.025 / 1000.0).epsilon(1e-9));
}

TEST_CASE("formulas of docs/design.md section 5", "[measure]") {
  CHECK(mobilised_friction_deg(200.0, 100.0) == Approx(30.0));  // s1 = 3 s3: sin phi = 1/2
  CHECK(mobilised_friction_deg(0.0, 100.0) == 0.0);
  CHECK(dilation_angle_deg(0.0) == 0.0);
  CHECK(dilation_angle_deg(2.0) == Approx(30.0));  // d / (2 + d) = 1/2
  CHECK(dilation_angle_deg(-0.5) == Approx(std::asin(-0.5 / 1.5) * kDeg));
  CHECK(dilation_angle_deg(-1.5) == -90.0);
  const std::vector<double> x{1.0, 1.0, 1.0}, y{0.0, 1.0, 2.0};
  CHECK(std::isnan(least_squares_slope(x, y, 0, 3)));  // repeated x: no slope, no division by zero
  CHECK(std::isnan(least_squares_slope(x, y, 0, 1)));
}

TEST_CASE("curves that cannot carry responses are refused", "[measure]") {
  TestCurve c;
  c.confining_pressure_kPa = 100.0;
  c.axial_strain = {0.0, 0.01};
  c.deviator_stress_kPa = {0.0, 10.0};
  c.volumetric_strain = {0.0, 0.0};
  CHECK_THROWS_AS(compute_responses(c), InputError);  // two rows
  c.axial_strain.push_back(0.02);
  c.deviator_stress_kPa.push_back(20.0);
  CHECK_THROWS_AS(compute_responses(c), InputError);  // lengths differ
  c.volumetric_strain.push_back(0.0);
  CHECK_NOTHROW(compute_responses(c));
  c.confining_pressure_kPa = 0.0;
  CHECK_THROWS_AS(compute_responses(c), InputError);
  c.confining_pressure_kPa = 100.0;
  c.deviator_stress_kPa = {0.0, -1.0, -2.0};
  CHECK_THROWS_AS(compute_responses(c), InputError);
}
