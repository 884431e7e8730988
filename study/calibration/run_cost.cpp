#include "study/calibration/run_cost.hpp"

#include <memory>

#include "study/cost_model.hpp"

namespace triaxcal::study::calibration {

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

RunParticleSteps run_particle_steps_model(const Design& design, const CalibrationSpec& spec) {
  const auto own = std::make_shared<const CalibrationSpec>(spec);
  const std::uint64_t seed = design.seeds.empty() ? 1 : design.seeds.front();
  const auto centre = from_coded(own->free, std::vector<double>(own->free.size(), 0.0));
  std::vector<bool> grows;
  for (const auto& target : own->targets) grows.push_back(packing_follows_free(design, *own, target, centre, seed));
  return [&design, own, seed, grows](const std::vector<double>& values, int target, Fidelity fidelity) {
    const auto t = static_cast<std::size_t>(target);
    return estimate_run_cost(spec_for(design, *own, own->targets.at(t), values, seed, fidelity), grows.at(t))
        .particle_steps();
  };
}

}  // namespace triaxcal::study::calibration
