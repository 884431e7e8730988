#include "study/calibration/calibration_plan.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/core.h>
#include <limits>
#include <set>

#include "engine/params/parameter_table.hpp"
#include "study/analysis/bounds.hpp"
#include "study/calibration/bound_extension.hpp"
#include "study/calibration/porosity_limits.hpp"
#include "study/calibration/run_cost.hpp"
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

// The most particle-timesteps one run of the fitted tests costs at `values`.
double dearest_run(const Design& design, const CalibrationSpec& spec, const std::vector<int>& fitted,
                   const std::vector<double>& values, std::uint64_t seed) {
  double most = 0.0;
  for (int t : fitted)
    most = std::max(most, estimate_run_cost(spec_for(design, spec, spec.targets[static_cast<std::size_t>(t)], values, seed),
                                            true)
                              .particle_steps());
  return most;
}

// What a run costs at each free parameter's bounds (only those that change it).
std::vector<BoundCost> bound_costs(const Design& design, const CalibrationSpec& spec, const std::vector<int>& fitted,
                                   const std::vector<double>& centre, std::uint64_t seed) {
  std::vector<BoundCost> out;
  const double at_centre = dearest_run(design, spec, fitted, centre, seed);
  for (std::size_t i = 0; i < spec.free.size(); ++i) {
    const auto at = [&](double value) {
      std::vector<double> v = centre;
      v[i] = value;
      return dearest_run(design, spec, fitted, v, seed);
    };
    BoundCost c;
    c.key = spec.free[i].key;
    c.lower = spec.free[i].lower;
    c.upper = spec.free[i].upper;
    c.at_lower = at(c.lower);
    c.at_centre = at_centre;
    c.at_upper = at(c.upper);
    if (std::abs(c.at_upper - c.at_lower) <= 1e-9 * c.at_centre) continue;
    const BoundLimit limit = bound_limit(spec.free[i], analysis::BoundSide::upper);
    if (spec.extend_bounds && limit.value > spec.free[i].upper) {
      c.upper_limit = limit.value;
      c.at_upper_limit = at(limit.value);
    }
    out.push_back(c);
  }
  return out;
}

// The plan of `runs` runs (budget_runs fields aside).
CalibrationPlan plan_runs(const Design& design, const CalibrationSpec& spec, const results_db::ResultsDb& db, int runs) {
  CalibrationPlan plan;
  const std::vector<int> fitted = fitted_targets(spec);
  const std::vector<std::uint64_t> seeds = design.seeds.empty() ? std::vector<std::uint64_t>{1} : design.seeds;
  plan.budget_runs = runs;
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
  // Multi-fidelity: the space-filling points (calibrate.cpp: initial_samples,
  // else 4 (k + 1)) run first, on the small specimens.
  if (spec.low_fidelity_particles > 0 && spec.mode == Mode::surrogate) {
    const int points = spec.initial_samples > 0 ? spec.initial_samples : 4 * (static_cast<int>(spec.free.size()) + 1);
    int held_out = 0;
    for (const auto& t : spec.targets) held_out += t.held_out ? static_cast<int>(seeds.size()) : 0;
    const int left = std::max(0, plan.budget_runs - replicate_runs - held_out) / plan.runs_per_point;
    plan.low_fidelity_runs = std::min(points, left / 2) * plan.runs_per_point;  // half the points left at most
  }
  for (int r = 0; r < plan.budget_runs; ++r) {
    // Point by point: every fitted test, each at every seed.
    const auto in_point = static_cast<std::size_t>(r % plan.runs_per_point);
    const Target& target = spec.targets[static_cast<std::size_t>(fitted[in_point / seeds.size()])];
    const Fidelity fidelity = r < plan.low_fidelity_runs ? Fidelity::low : Fidelity::high;
    const auto s = spec_for(design, spec, target, plan.centre, seeds[in_point % seeds.size()], fidelity);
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

  // On the design's specimens (the small ones of a multi-fidelity plan aside).
  plan.run_particle_steps_min = std::numeric_limits<double>::infinity();
  plan.run_particle_steps_max = 0.0;
  if (plan.runs.size() > static_cast<std::size_t>(plan.low_fidelity_runs))
    plan.run_particle_steps_min = plan.run_particle_steps_max =
        plan.runs[static_cast<std::size_t>(plan.low_fidelity_runs)].particle_steps();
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
  plan.bound_costs = bound_costs(design, spec, fitted, plan.centre, seeds.front());
  return plan;
}

// The preparations measuring the porosity limits needs that the database
// does not hold (one per distinct state).
void add_porosity_limit_states(const Design& design, const CalibrationSpec& spec, const results_db::ResultsDb& db,
                               CalibrationPlan& plan) {
  std::set<std::string> seen;
  for (const auto& state : porosity_limit_states(design, spec)) {
    if (!seen.insert(state.key).second) continue;
    ++plan.porosity_limit_states;
    if (db.find_consolidated_state(state.key)) {
      ++plan.porosity_limit_states_cached;
      continue;
    }
    plan.porosity_limit_runs.push_back(porosity_limit_cost(state));
    plan.porosity_limit_particle_steps += plan.porosity_limit_runs.back().particle_steps();
  }
}

}  // namespace

CalibrationPlan plan_calibration(const Design& design, const CalibrationSpec& spec, const results_db::ResultsDb& db) {
  CalibrationPlan plan = plan_runs(design, spec, db, spec.budget_runs);
  if (spec.budget_particle_steps && plan.particle_steps > *spec.budget_particle_steps) {
    // The runs, in the plan's order, that the particle-step budget pays
    // for at the centre of the bounds.
    int affordable = 0;
    double sum = 0.0;
    for (const auto& r : plan.runs) {
      if (sum + r.particle_steps() > *spec.budget_particle_steps) break;
      sum += r.particle_steps();
      ++affordable;
    }
    plan = plan_runs(design, spec, db, affordable);
    // The shorter plan moves the replicates' runs (other seeds) forward:
    // it may cost a little more than the runs it keeps did.
    while (plan.particle_steps > *spec.budget_particle_steps && affordable > 0)
      plan = plan_runs(design, spec, db, --affordable);
    plan.particle_steps_bind = true;
  }
  plan.budget_runs_given = spec.budget_runs;
  plan.budget_particle_steps = spec.budget_particle_steps;
  add_porosity_limit_states(design, spec, db, plan);
  return plan;
}

double calibration_wall_seconds(const CalibrationPlan& plan, const EngineThroughput& throughput, int workers) {
  // The porosity limits are measured first, all at once.
  std::vector<double> limits;
  for (const auto& r : plan.porosity_limit_runs) limits.push_back(run_seconds(r, throughput));
  double total = makespan_seconds(limits, workers);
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

namespace {

// Which budget binds: the runs, or the particle-timesteps they cost.
std::string budget_text(const CalibrationPlan& plan) {
  if (!plan.budget_particle_steps)
    return fmt::format("  budget: {} runs (calibration.budget_runs); no budget in particle-timesteps "
                       "(calibration.budget_particle_steps)\n",
                       plan.budget_runs_given);
  if (plan.particle_steps_bind)
    return fmt::format("  budget: {:.4g} particle-timesteps (calibration.budget_particle_steps) binds: at the centre of "
                       "the bounds it pays for {} of the {} runs of calibration.budget_runs (fewer where the search "
                       "goes to dearer runs)\n",
                       *plan.budget_particle_steps, plan.budget_runs, plan.budget_runs_given);
  return fmt::format("  budget: {} runs (calibration.budget_runs) bind: at the centre of the bounds they cost {:.4g} of "
                     "the {:.4g} particle-timesteps of calibration.budget_particle_steps (the particle-timesteps bind "
                     "first if the search goes to runs {:.2g} times dearer)\n",
                     plan.budget_runs_given, plan.particle_steps, *plan.budget_particle_steps,
                     *plan.budget_particle_steps / std::max(plan.particle_steps, 1.0));
}

// "material.young_modulus_MPa [50, 1000]: a run costs 1.2e8 / 3.4e8 / 5.4e8
// particle-timesteps at the lower bound / centre / upper bound (the upper
// bound 1.6 x the centre, 4.5 x the lower) ..."
std::string bound_cost_text(const BoundCost& c, const std::string& indent) {
  const auto& info = engine::parameter(c.key);
  const std::string unit = info.unit.empty() ? std::string() : fmt::format(" {}", info.unit);
  std::string out = fmt::format(
      "{}{} [{:g}, {:g}]{}: a run costs {:.3g} / {:.3g} / {:.3g} particle-timesteps at the lower bound / centre / upper "
      "bound (the upper bound {:.2f} x the centre, {:.2f} x the lower)",
      indent, c.key, c.lower, c.upper, unit, c.at_lower, c.at_centre, c.at_upper, c.at_upper / c.at_centre,
      c.at_upper / c.at_lower);
  if (c.upper_limit)
    out += fmt::format("; extend_bounds may widen the upper bound to {:g}{}, where a run costs {:.3g} ({:.2f} x the "
                       "centre)",
                       *c.upper_limit, unit, c.at_upper_limit, c.at_upper_limit / c.at_centre);
  return out + "\n";
}

// Where each test's porosity comes from, and what measuring the spheres'
// porosity limits costs.
std::string porosity_limits_text(const CalibrationSpec& spec, const CalibrationPlan& plan) {
  std::string out;
  for (const auto& t : spec.targets)
    out += fmt::format("  porosity at {:g} kPa: {}{}\n", t.confining_pressure_kPa, t.porosity_note,
                       t.porosity_tolerance ? fmt::format(", reached at shear within {:g}", *t.porosity_tolerance) : "");
  if (plan.porosity_limit_states == 0) {
    if (spec.sphere_porosity_limits)
      out += fmt::format("  porosity limits: given by the design ({})\n", spec.sphere_porosity_limits->note);
    return out;
  }
  double steps_each = plan.porosity_limit_runs.empty() ? 0.0 : plan.porosity_limit_runs.front().particle_steps();
  out += fmt::format(
      "  porosity limits: measured before the search ({} preparation{}: growth and consolidation at preparation "
      "friction 0 and at the sliding friction per test; {} cached, {} to run{}){}\n",
      plan.porosity_limit_states, plan.porosity_limit_states == 1 ? "" : "s", plan.porosity_limit_states_cached,
      plan.porosity_limit_runs.size(),
      plan.porosity_limit_runs.empty()
          ? std::string()
          : fmt::format(", about {:.3g} particle-timesteps each, {:.3g} in all", steps_each,
                        plan.porosity_limit_particle_steps),
      plan.porosity_limit_runs.empty() ? "" : "; until they are measured the porosities above use the assumed limits");
  return out;
}

}  // namespace

std::string calibration_plan_text(const Design& design, const CalibrationSpec& spec, const CalibrationPlan& plan,
                                  const std::optional<ThroughputSource>& throughput, int workers) {
  std::string out;
  const int fitted = static_cast<int>(fitted_targets(spec).size());
  const int seeds = plan.runs_per_point / std::max(1, fitted);
  out += fmt::format("calibration {} ({} mode): at most {} DEM runs ({}), {} at a time "
                     "(a point: {} fitted test{} x {} seed{})\n",
                     design.name, to_string(spec.mode), plan.budget_runs,
                     plan.particle_steps_bind ? "what calibration.budget_particle_steps pays for at the centre"
                                              : "calibration.budget_runs",
                     plan.runs_per_point, fitted, fitted == 1 ? "" : "s", seeds, seeds == 1 ? "" : "s");
  out += budget_text(plan);
  std::string centre;
  for (std::size_t i = 0; i < spec.free.size(); ++i)
    centre += fmt::format("{}{} = {:.4g}", i ? ", " : "", spec.free[i].key, plan.centre[i]);
  out += fmt::format("  runs costed at the centre of the free bounds: {}\n", centre);
  std::optional<EngineThroughput> figures;
  if (throughput) figures = throughput->throughput.figures;
  out += "  per run:\n" + run_cost_lines(plan.runs, figures, "    ");
  if (plan.low_fidelity_runs > 0)
    out += fmt::format("  multi-fidelity: the first {} runs ({} space-filling points) on specimens of {} particles "
                       "(calibration.low_fidelity_particles), the rest on the design's {}\n",
                       plan.low_fidelity_runs, plan.low_fidelity_runs / std::max(1, plan.runs_per_point),
                       spec.low_fidelity_particles, design.base.particle_count);
  out += fmt::format("  one run over the corners of the free bounds: {:.3g} to {:.3g} particle-timesteps\n",
                     plan.run_particle_steps_min, plan.run_particle_steps_max);
  for (const auto& c : plan.bound_costs) out += bound_cost_text(c, "  ");
  out += porosity_limits_text(spec, plan);
  out += fmt::format("  packings: {} prepared{}\n", plan.packings_prepared,
                     plan.packing_follows_free ? " (a free parameter changes the specimen: every run prepares its own)"
                                               : " (shared by the runs of each test and seed)");
  std::optional<double> wall;
  std::string time_text = "wall time unknown (no engine throughput)";
  if (figures) {
    double one_core = 0.0;
    for (const auto& r : plan.runs) one_core += run_seconds(r, *figures);
    for (const auto& r : plan.porosity_limit_runs) one_core += run_seconds(r, *figures);
    wall = calibration_wall_seconds(plan, *figures, workers);
    time_text = fmt::format("{} of one core, {} on {} worker{}", duration_text(one_core), duration_text(*wall),
                            workers, workers == 1 ? "" : "s");
  }
  const double total = plan.particle_steps + plan.porosity_limit_particle_steps;
  out += fmt::format("  total: at most {:.3g} particle-timesteps{}; {}\n", total,
                     plan.porosity_limit_runs.empty()
                         ? std::string()
                         : fmt::format(" ({:.3g} of them measuring the porosity limits)", plan.porosity_limit_particle_steps),
                     time_text);
  out += cost_rule_text("  ");
  if (throughput) out += throughput_text(*throughput, "  ");
  out += estimate_line(plan.budget_runs, total, wall, workers);
  return out;
}

}  // namespace triaxcal::study::calibration
