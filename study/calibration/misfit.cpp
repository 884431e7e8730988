// The misfit between a simulated and a recorded test (calibration.hpp has
// the definitions): curves on a common strain grid, normalised so that q and
// eps_v weigh alike whatever the pressure; responses as relative errors.
#include <algorithm>
#include <cmath>
#include <limits>

#include "study/calibration/calibration.hpp"

namespace triaxcal::study::calibration {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double max_of(const std::vector<double>& v) { return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end()); }
}  // namespace

double interpolate(const std::vector<double>& x, const std::vector<double>& y, double at) {
  if (x.empty()) return kNaN;
  if (at <= x.front()) return y.front();
  if (at >= x.back()) return y.back();
  // Recorded strains may repeat or step back by noise: the first segment
  // that brackets `at` in a forward scan is used.
  const auto it = std::upper_bound(x.begin(), x.end(), at);
  const std::size_t j = static_cast<std::size_t>(it - x.begin());
  const std::size_t i = j - 1;
  const double dx = x[j] - x[i];
  if (!(dx > 0.0)) return y[j];
  return y[i] + (y[j] - y[i]) * (at - x[i]) / dx;
}

std::vector<double> strain_grid(const Target& target, double simulated_final_strain, int points) {
  const double rec_end = target.curve ? max_of(target.curve->axial_strain) : simulated_final_strain;
  const double end = std::min(rec_end, simulated_final_strain);
  std::vector<double> g(static_cast<std::size_t>(std::max(points, 2)));
  for (std::size_t i = 0; i < g.size(); ++i) g[i] = end * static_cast<double>(i + 1) / static_cast<double>(g.size());
  return g;
}

TestMisfit test_misfit(const engine::TestCurve& sim, const std::map<std::string, double>& sim_responses,
                       const Target& target, const CalibrationSpec& spec) {
  TestMisfit m;
  m.q = m.volumetric = m.responses = kNaN;
  const bool curves = spec.objective != Objective::responses;
  const bool responses = spec.objective != Objective::curves;
  double sum = 0.0, weights = 0.0;

  if (target.curve && sim.size() >= 2) {
    const auto& rec = *target.curve;
    const double s3 = target.confining_pressure_kPa;
    const auto grid = strain_grid(target, max_of(sim.axial_strain), spec.grid_points);
    const double q_scale = std::max(max_of(rec.deviator_stress_kPa) / s3, 1e-6);
    const auto [vmin, vmax] = std::minmax_element(rec.volumetric_strain.begin(), rec.volumetric_strain.end());
    const double v_scale = std::max(*vmax - *vmin, 1e-3);
    double sq = 0.0, sv = 0.0;
    for (double e : grid) {
      const double dq = (interpolate(sim.axial_strain, sim.deviator_stress_kPa, e) -
                         interpolate(rec.axial_strain, rec.deviator_stress_kPa, e)) / s3 / q_scale;
      const double dv = (interpolate(sim.axial_strain, sim.volumetric_strain, e) -
                         interpolate(rec.axial_strain, rec.volumetric_strain, e)) / v_scale;
      sq += dq * dq;
      sv += dv * dv;
    }
    m.q = std::sqrt(sq / static_cast<double>(grid.size()));
    m.volumetric = std::sqrt(sv / static_cast<double>(grid.size()));
    if (curves) {
      sum += spec.weights.q * m.q * m.q + spec.weights.volumetric * m.volumetric * m.volumetric;
      weights += spec.weights.q + spec.weights.volumetric;
    }
  } else if (curves) {
    m.total = kNaN;
    return m;
  }

  double sr = 0.0;
  int nr = 0;
  for (const auto& name : spec.responses) {
    const auto t = target.responses.find(name);
    const auto s = sim_responses.find(name);
    if (t == target.responses.end() || !std::isfinite(t->second)) continue;
    const double sv = s == sim_responses.end() ? kNaN : s->second;
    // A response the simulation cannot measure where the target has one
    // counts as a 100 % error rather than being dropped.
    const double rel = std::isfinite(sv) ? (sv - t->second) / std::max(std::abs(t->second), 1e-12) : 1.0;
    sr += rel * rel;
    ++nr;
  }
  if (nr > 0) m.responses = std::sqrt(sr / nr);
  if (responses) {
    if (nr == 0) {
      m.total = kNaN;
      return m;
    }
    sum += spec.weights.responses * m.responses * m.responses;
    weights += spec.weights.responses;
  }
  m.total = weights > 0.0 ? std::sqrt(sum / weights) : kNaN;
  return m;
}

double overall_misfit(const std::vector<TestMisfit>& tests) {
  if (tests.empty()) return kNaN;
  double s = 0.0;
  for (const auto& t : tests) s += t.total * t.total;
  return std::sqrt(s / static_cast<double>(tests.size()));
}

}  // namespace triaxcal::study::calibration
