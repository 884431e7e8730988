#include "study/plan_text.hpp"

#include <algorithm>
#include <cstdlib>
#include <fmt/core.h>
#include <thread>
#include <tuple>

namespace triaxcal::study {
namespace {

// Runs of one kind: equal particles, steps of each phase and rolling law.
struct RunKind {
  RunCost first;
  int count = 0;
  double inertial_min = 0.0, inertial_max = 0.0;
  [[nodiscard]] auto identity() const {
    return std::tuple(first.particles, first.growth_steps, first.consolidation_steps, first.shear_steps,
                      first.rolling_resistance);
  }
};

std::vector<RunKind> kinds_of(const std::vector<RunCost>& runs) {
  std::vector<RunKind> kinds;
  for (const auto& r : runs) {
    RunKind candidate{r, 1, r.inertial_number, r.inertial_number};
    const auto it = std::find_if(kinds.begin(), kinds.end(),
                                 [&](const RunKind& k) { return k.identity() == candidate.identity(); });
    if (it == kinds.end()) {
      kinds.push_back(candidate);
      continue;
    }
    ++it->count;
    it->inertial_min = std::min(it->inertial_min, r.inertial_number);
    it->inertial_max = std::max(it->inertial_max, r.inertial_number);
  }
  return kinds;
}

std::string steps_text(std::uint64_t n) { return fmt::format("{}", n); }

}  // namespace

std::string duration_text(double s) {
  if (s < 0) return "unknown";
  if (s < 10) return fmt::format("{:.2g} s", s);
  if (s < 90) return fmt::format("{:.0f} s", s);
  if (s < 5400) return fmt::format("{:.1f} min", s / 60);
  return fmt::format("{:.1f} h", s / 3600);
}

std::string run_cost_lines(const std::vector<RunCost>& runs, const std::optional<EngineThroughput>& throughput,
                           const std::string& indent, std::size_t max_lines) {
  const auto kinds = kinds_of(runs);
  std::string out;
  for (std::size_t i = 0; i < kinds.size() && i < max_lines; ++i) {
    const RunKind& k = kinds[i];
    const RunCost& c = k.first;
    const std::string each =
        throughput ? fmt::format(", {} each", duration_text(run_seconds(c, *throughput))) : std::string();
    const std::string inertial = k.inertial_min == k.inertial_max
                                     ? fmt::format("{:.2g}", k.inertial_min)
                                     : fmt::format("{:.2g} to {:.2g}", k.inertial_min, k.inertial_max);
    out += fmt::format("{}{} run{} of {} particles x ({} growth + {} consolidation + {} shear) steps = {:.3g} "
                       "particle-timesteps{}; dt {:.3g} s, I {}\n",
                       indent, k.count, k.count == 1 ? "" : "s", c.particles, steps_text(c.growth_steps),
                       steps_text(c.consolidation_steps), steps_text(c.shear_steps), c.particle_steps(), each,
                       c.time_step_s, inertial);
  }
  if (kinds.size() > max_lines) {
    int more = 0;
    for (std::size_t i = max_lines; i < kinds.size(); ++i) more += kinds[i].count;
    out += fmt::format("{}... {} more runs of {} other kinds\n", indent, more, kinds.size() - max_lines);
  }
  return out;
}

std::string cost_rule_text(const std::string& indent) {
  return fmt::format(
      "{0}steps: shear = final strain / (rate x dt), dt from the Rayleigh step of the smallest particle; growth = "
      "run.growth_steps;\n"
      "{0}consolidation = a typical {1:g} windows (measured; it varies from run to run). At a fixed inertial number\n"
      "{0}I = rate d50 sqrt(rho / p) a test's steps grow as sqrt(E / p), whatever the particle size and density "
      "(docs/design.md section 7)\n",
      indent, kTypicalConsolidationWindows);
}

std::string throughput_text(const ThroughputSource& s, const std::string& indent) {
  const EngineThroughput& f = s.throughput.figures;
  const std::string where = s.note.empty() ? "cached in " + s.file.string() : s.note;
  return fmt::format(
      "{0}engine throughput (one thread, particle-timesteps/s): growth {1:.3g}, consolidation and shear {2:.3g};"
      " with rolling resistance {3:.3g} and {4:.3g}\n"
      "{0}  {5} {6} on {7} ({8}); {9}\n",
      indent, f.growth, f.dense, f.growth_rolling, f.dense_rolling, s.measured_now ? "measured now," : "measured",
      s.throughput.measured_at, s.throughput.host, s.throughput.build, where);
}

std::string machine_load_text(double load_average, unsigned cores, int workers) {
  if (cores == 0 || load_average + workers <= static_cast<double>(cores)) return "";
  return fmt::format("note: this machine's load average is {:.1f} on {} cores: the wall times assume a free core "
                     "per worker ({} here) and will run longer\n",
                     load_average, cores, workers);
}

std::string machine_load_note(int workers) {
  double load[1] = {0.0};
  if (getloadavg(load, 1) != 1) return "";
  return machine_load_text(load[0], std::thread::hardware_concurrency(), workers);
}

std::string estimate_line(int runs, double particle_steps, std::optional<double> wall_seconds, int workers) {
  return fmt::format("estimate runs={} particle_steps={:.6g} wall_s={} workers={}\n", runs, particle_steps,
                     wall_seconds ? fmt::format("{:.4g}", *wall_seconds) : std::string("unknown"), workers);
}

std::string study_plan_text(const Design& d, const StudyPlan& p, const std::optional<ThroughputSource>& throughput,
                            int workers) {
  std::string out;
  out += fmt::format("study {} ({}): {} runs = {} points x {} pressures x {} seeds\n", d.name, to_string(d.kind),
                     p.total, p.total / std::max<std::size_t>(1, d.confining_pressures_kPa.size() * d.seeds.size()),
                     d.confining_pressures_kPa.size(), d.seeds.size());
  out += fmt::format("  stored: {} done, {} failed; to run: {}\n", p.stored_done, p.stored_failed, p.to_run);
  out += fmt::format("  packing cache: {} runs reuse a stored specimen, {} share one prepared in this plan\n",
                     p.packings_cached, p.packings_shared);
  std::optional<EngineThroughput> figures;
  if (throughput) figures = throughput->throughput.figures;
  out += "  per run:\n" + run_cost_lines(p.runs, figures, "    ");
  std::optional<double> wall;
  std::string time_text = "wall time unknown (no engine throughput)";
  if (figures) {
    std::vector<double> seconds;
    double one_core = 0.0;
    for (const auto& r : p.runs) {
      seconds.push_back(run_seconds(r, *figures));
      one_core += seconds.back();
    }
    wall = makespan_seconds(seconds, workers);
    time_text = fmt::format("{} of one core, {} on {} worker{}", duration_text(one_core), duration_text(*wall),
                            workers, workers == 1 ? "" : "s");
  }
  out += fmt::format("  total: {} runs, {:.3g} particle-timesteps (the packing cache saves {:.3g}); {}\n", p.to_run,
                     p.particle_steps, p.particle_steps_saved, time_text);
  out += cost_rule_text("  ");
  if (throughput) out += throughput_text(*throughput, "  ");
  out += estimate_line(p.to_run, p.particle_steps, wall, workers);
  return out;
}

}  // namespace triaxcal::study
