#include "study/calibration/calibration_plan.hpp"

#include <algorithm>
#include <fmt/core.h>
#include <set>

#include "study/design.hpp"
#include "study/plan_text.hpp"

namespace triaxcal::study::calibration {
namespace {

// Corners of the coded cube [-1, 1]^k; beyond 8 free parameters (256
// corners) the ends of each axis through the centre stand in for them.
std::vector<std::vector<double>> extreme_points(std::size_t k) {
  std::vector<std::vector<double>> out;
  if (k <= 8) {
    for (std::size_t mask = 0; mask < (std::size_t{1} << k); ++mask) {
      std::vector<double> c(k);
      for (std::size_t i = 0; i < k; ++i) c[i] = (mask >> i) & 1 ? 1.0 : -1.0;
      out.push_back(c);
    }
    return out;
  }
  for (std::size_t i = 0; i < k; ++i)
    for (double end : {-1.0, 1.0}) {
      std::vector<double> c(k, 0.0);
      c[i] = end;
      out.push_back(c);
    }
  return out;
}

std::vector<int> fitted_targets(const CalibrationSpec& spec) {
  std::vector<int> out;
  for (std::size_t t = 0; t < spec.targets.size(); ++t)
    if (!spec.targets[t].held_out) out.push_back(static_cast<int>(t));
  return out;
}

// True when moving any one free parameter across its bounds changes the
// packing key: then every point prepares its own specimens.
bool packing_follows_free(const Design& design, const CalibrationSpec& spec, const Target& target,
                          const std::vector<double>& centre, std::uint64_t seed) {
  const std::string at_centre = packing_key(spec_for(design, spec, target, centre, seed));
  for (std::size_t i = 0; i < spec.free.size(); ++i)
    for (double bound : {spec.free[i].lower, spec.free[i].upper}) {
      std::vector<double> v = centre;
      v[i] = bound;
      if (packing_key(spec_for(design, spec, target, v, seed)) != at_centre) return true;
    }
  return false;
}

}  // namespace

CalibrationPlan plan_calibration(const Design& design, const CalibrationSpec& spec, const results_db::ResultsDb& db) {
  CalibrationPlan plan;
  const std::vector<int> fitted = fitted_targets(spec);
  const std::vector<std::uint64_t> seeds = design.seeds.empty() ? std::vector<std::uint64_t>{1} : design.seeds;
  plan.budget_runs = spec.budget_runs;
  plan.runs_per_point = static_cast<int>(fitted.size() * seeds.size());
  plan.centre = from_coded(spec.free, std::vector<double>(spec.free.size(), 0.0));
  if (fitted.empty()) return plan;

  const Target& first = spec.targets[static_cast<std::size_t>(fitted.front())];
  plan.packing_follows_free = packing_follows_free(design, spec, first, plan.centre, seeds.front());
  // The replicate runs at the answer (the budget's last runs) use new
  // seeds, so new packings: one per replicate seed and distinct packing of
  // the fitted tests.
  std::set<std::string> fitted_packings;
  for (int t : fitted)
    fitted_packings.insert(packing_key(spec_for(design, spec, spec.targets[static_cast<std::size_t>(t)], plan.centre, seeds.front())));
  const int replicate_runs = spec.replicate_seeds * static_cast<int>(fitted.size());
  int replicate_packings = plan.packing_follows_free ? 0 : spec.replicate_seeds * static_cast<int>(fitted_packings.size());
  std::set<std::string> prepared;
  for (int r = 0; r < plan.budget_runs; ++r) {
    // Point by point: every fitted test, each at every seed.
    const auto in_point = static_cast<std::size_t>(r % plan.runs_per_point);
    const Target& target = spec.targets[static_cast<std::size_t>(fitted[in_point / seeds.size()])];
    const auto s = spec_for(design, spec, target, plan.centre, seeds[in_point % seeds.size()]);
    bool grows = plan.packing_follows_free;
    if (!grows && r >= plan.budget_runs - replicate_runs) {
      grows = replicate_packings > 0;
      replicate_packings -= grows;
    } else if (!grows) {
      const std::string pk = packing_key(s);
      grows = !db.find_packing(pk) && prepared.insert(pk).second;
    }
    plan.runs.push_back(estimate_run_cost(s, grows));
    plan.packings_prepared += grows;
    plan.particle_steps += plan.runs.back().particle_steps();
  }

  plan.run_particle_steps_min = plan.run_particle_steps_max = plan.runs.front().particle_steps();
  for (const auto& coded : extreme_points(spec.free.size())) {
    const auto values = from_coded(spec.free, coded);
    for (int t : fitted) {
      const double steps =
          estimate_run_cost(spec_for(design, spec, spec.targets[static_cast<std::size_t>(t)], values, seeds.front()), true)
              .particle_steps();
      plan.run_particle_steps_min = std::min(plan.run_particle_steps_min, steps);
      plan.run_particle_steps_max = std::max(plan.run_particle_steps_max, steps);
    }
  }
  return plan;
}

double calibration_wall_seconds(const CalibrationPlan& plan, const EngineThroughput& throughput, int workers) {
  double total = 0.0;
  std::vector<double> point;
  for (std::size_t r = 0; r < plan.runs.size(); ++r) {
    point.push_back(run_seconds(plan.runs[r], throughput));
    if (static_cast<int>(point.size()) == plan.runs_per_point || r + 1 == plan.runs.size()) {
      total += makespan_seconds(point, workers);
      point.clear();
    }
  }
  return total;
}

std::string calibration_plan_text(const Design& design, const CalibrationSpec& spec, const CalibrationPlan& plan,
                                  const std::optional<ThroughputSource>& throughput, int workers) {
  std::string out;
  const int fitted = static_cast<int>(fitted_targets(spec).size());
  const int seeds = plan.runs_per_point / std::max(1, fitted);
  out += fmt::format("calibration {} ({} mode): at most {} DEM runs (calibration.budget_runs), {} at a time "
                     "(a point: {} fitted test{} x {} seed{})\n",
                     design.name, to_string(spec.mode), plan.budget_runs, plan.runs_per_point, fitted,
                     fitted == 1 ? "" : "s", seeds, seeds == 1 ? "" : "s");
  std::string centre;
  for (std::size_t i = 0; i < spec.free.size(); ++i)
    centre += fmt::format("{}{} = {:.4g}", i ? ", " : "", spec.free[i].key, plan.centre[i]);
  out += fmt::format("  runs costed at the centre of the free bounds: {}\n", centre);
  std::optional<EngineThroughput> figures;
  if (throughput) figures = throughput->throughput.figures;
  out += "  per run:\n" + run_cost_lines(plan.runs, figures, "    ");
  out += fmt::format("  one run over the corners of the free bounds: {:.3g} to {:.3g} particle-timesteps\n",
                     plan.run_particle_steps_min, plan.run_particle_steps_max);
  out += fmt::format("  packings: {} prepared{}\n", plan.packings_prepared,
                     plan.packing_follows_free ? " (a free parameter changes the specimen: every run prepares its own)"
                                               : " (shared by the runs of each test and seed)");
  std::optional<double> wall;
  std::string time_text = "wall time unknown (no engine throughput)";
  if (figures) {
    double one_core = 0.0;
    for (const auto& r : plan.runs) one_core += run_seconds(r, *figures);
    wall = calibration_wall_seconds(plan, *figures, workers);
    time_text = fmt::format("{} of one core, {} on {} worker{}", duration_text(one_core), duration_text(*wall),
                            workers, workers == 1 ? "" : "s");
  }
  out += fmt::format("  total: at most {:.3g} particle-timesteps; {}\n", plan.particle_steps, time_text);
  out += cost_rule_text("  ");
  if (throughput) out += throughput_text(*throughput, "  ");
  out += estimate_line(plan.budget_runs, plan.particle_steps, wall, workers);
  return out;
}

}  // namespace triaxcal::study::calibration
