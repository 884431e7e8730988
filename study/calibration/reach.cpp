#include "study/calibration/reach.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace triaxcal::study::calibration {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The mean of `name` over an evaluation's runs of `target` (NaN: none ok with it).
double mean_of(const Evaluation& e, int target, const std::string& name) {
  double sum = 0.0;
  int n = 0;
  for (const auto& r : e.runs) {
    if (r.target != target || !r.ok) continue;
    const auto it = r.responses.find(name);
    if (it == r.responses.end() || !std::isfinite(it->second)) continue;
    sum += it->second;
    ++n;
  }
  return n > 0 ? sum / n : kNaN;
}

// The response of every run of `target` at the answer: the answer's own
// runs and the replicates' (one value per seed).
std::vector<double> answer_values(const CalibrationResult& result, int target, const std::string& name) {
  std::vector<double> v;
  const auto add = [&](const std::vector<TestRun>& runs) {
    for (const auto& r : runs) {
      if (r.target != target || !r.ok) continue;
      const auto it = r.responses.find(name);
      if (it != r.responses.end() && std::isfinite(it->second)) v.push_back(it->second);
    }
  };
  add(result.best_runs);
  for (const auto& e : result.history)
    if (e.origin == "replicate") add(e.runs);
  return v;
}

double sample_sd(const std::vector<double>& v) {
  if (v.size() < 2) return kNaN;
  double mean = 0.0;
  for (double x : v) mean += x;
  mean /= static_cast<double>(v.size());
  double s2 = 0.0;
  for (double x : v) s2 += (x - mean) * (x - mean);
  return std::sqrt(s2 / static_cast<double>(v.size() - 1));
}

double mean(const std::vector<double>& v) {
  if (v.empty()) return kNaN;
  double s = 0.0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

double recorded(const Target& t, const std::string& name) {
  const auto it = t.responses.find(name);
  return it == t.responses.end() ? kNaN : it->second;
}

}  // namespace

Reach reach_of(const CalibrationSpec& spec, const CalibrationResult& result) {
  std::vector<int> fitted;
  for (std::size_t i = 0; i < spec.targets.size(); ++i)
    if (!spec.targets[i].held_out) fitted.push_back(static_cast<int>(i));
  std::vector<const Evaluation*> verified;
  for (const auto& e : result.history)
    if (e.fidelity == Fidelity::high && std::isfinite(e.misfit)) verified.push_back(&e);

  Reach out;
  for (const auto& name : spec.responses) {
    for (int t : fitted) {
      ResponseReach r;
      r.response = name;
      r.confining_pressure_kPa = spec.targets[static_cast<std::size_t>(t)].confining_pressure_kPa;
      r.lowest = std::numeric_limits<double>::infinity();
      r.highest = -std::numeric_limits<double>::infinity();
      for (const auto* e : verified) {
        const double v = mean_of(*e, t, name);
        if (!std::isfinite(v)) continue;
        r.lowest = std::min(r.lowest, v);
        r.highest = std::max(r.highest, v);
        ++r.points;
      }
      if (r.points == 0) r.lowest = r.highest = kNaN;
      const auto at = answer_values(result, t, name);
      r.at_answer = mean(at);
      r.run_scatter = sample_sd(at);
      r.recorded = recorded(spec.targets[static_cast<std::size_t>(t)], name);
      out.responses.push_back(r);
    }
    if (fitted.size() < 2) continue;
    const int low = fitted.front(), high = fitted.back();  // targets ascend in pressure
    DifferenceReach d;
    d.response = name;
    d.low_kPa = spec.targets[static_cast<std::size_t>(low)].confining_pressure_kPa;
    d.high_kPa = spec.targets[static_cast<std::size_t>(high)].confining_pressure_kPa;
    d.largest = -std::numeric_limits<double>::infinity();
    d.smallest = std::numeric_limits<double>::infinity();
    for (const auto* e : verified) {
      const double v = mean_of(*e, low, name) - mean_of(*e, high, name);
      if (!std::isfinite(v)) continue;
      if (v > d.largest) d.largest = v, d.largest_at = e->values;
      d.smallest = std::min(d.smallest, v);
      ++d.points;
    }
    if (d.points == 0) d.largest = d.smallest = kNaN;
    const auto at_low = answer_values(result, low, name), at_high = answer_values(result, high, name);
    d.at_answer = mean(at_low) - mean(at_high);
    const double s_low = sample_sd(at_low), s_high = sample_sd(at_high);
    d.run_scatter = std::sqrt(s_low * s_low + s_high * s_high);
    d.recorded = recorded(spec.targets[static_cast<std::size_t>(low)], name) -
                 recorded(spec.targets[static_cast<std::size_t>(high)], name);
    out.differences.push_back(d);
  }
  return out;
}

}  // namespace triaxcal::study::calibration
