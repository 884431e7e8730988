#include "study/throughput_probe.hpp"

#include <algorithm>
#include <ctime>

#include "engine/protocol/triaxial_test.hpp"

namespace triaxcal::study {
namespace {


constexpr int kProbeParticles = 1000;
constexpr int kProbeGrowthSteps = 1000;
constexpr double kProbeShearSteps = 1500.0;
constexpr int kProbeRepeats = 2;

// CPU seconds of the calling thread: what the probe's work cost, whatever
// else the machine runs meanwhile (wall time would fold in other jobs'
// share of the cores, and the figure is kept for every later plan).
double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

struct PhaseRates {
  double growth = 0.0;  // particle-timesteps per second
  double dense = 0.0;
};

PhaseRates probe_once(const engine::TriaxialSpec& spec, const std::function<bool()>& cancelled) {
  engine::TriaxialOptions options;
  options.cancelled = cancelled;
  const double t_growth = thread_cpu_seconds();
  const engine::Packing packing = engine::prepare_packing(spec, options);
  const double growth_seconds = thread_cpu_seconds() - t_growth;

  options.initial_packing = &packing;
  options.from_cache = true;
  const double t_dense = thread_cpu_seconds();
  const engine::TriaxialResult r = engine::run_triaxial_test(spec, options);
  const double dense_seconds = thread_cpu_seconds() - t_dense;
  // A run from a stored packing counts the growth it skipped among its
  // preparation steps (the steps of the run it stands for).
  const double dense_steps = static_cast<double>(r.preparation_steps - static_cast<std::uint64_t>(spec.growth_steps) +
                                                 r.shear_steps);
  const double n = static_cast<double>(r.particles);
  return {n * spec.growth_steps / growth_seconds, n * dense_steps / dense_seconds};
}

PhaseRates best_of_repeats(const engine::TriaxialSpec& spec, const std::function<bool()>& cancelled) {
  PhaseRates best;
  for (int k = 0; k < kProbeRepeats; ++k) {
    const PhaseRates p = probe_once(spec, cancelled);
    best.growth = std::max(best.growth, p.growth);
    best.dense = std::max(best.dense, p.dense);
  }
  return best;
}

}  // namespace

engine::TriaxialSpec throughput_probe_spec(bool rolling_resistance) {
  engine::TriaxialSpec s = engine::TriaxialSpec::from_table_defaults();
  s.shape = engine::SpecimenShape::cylinder;
  s.diameter = 0.020;
  s.height = 0.040;
  s.particle_count = kProbeParticles;
  s.porosity = 0.38;
  s.psd = {{0.30e-3, 0.0}, {0.35e-3, 0.5}, {0.40e-3, 1.0}};
  s.lateral_rings = 2;
  s.material.sliding_friction = 0.5;
  s.material.rolling_model = rolling_resistance ? engine::RollingModel::epsd2 : engine::RollingModel::none;
  s.material.rolling_friction = rolling_resistance ? 0.2 : 0.0;
  s.confining_pressure = 1.0e5;
  s.growth_steps = kProbeGrowthSteps;
  s.output_rows = 30;
  s.threads = 1;
  s.seed = 1;
  s.final_axial_strain = kProbeShearSteps * s.axial_strain_rate * engine_time_step(s);
  return s;
}

EngineThroughput measure_engine_throughput(const std::function<bool()>& cancelled) {
  const PhaseRates plain = best_of_repeats(throughput_probe_spec(false), cancelled);
  const PhaseRates rolling = best_of_repeats(throughput_probe_spec(true), cancelled);
  return {plain.growth, plain.dense, rolling.growth, rolling.dense};
}

}  // namespace triaxcal::study
