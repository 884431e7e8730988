#include "engine/protocol/triaxial_spec.hpp"

#include "engine/params/parameter_table.hpp"

namespace triaxcal::engine {

TriaxialSpec TriaxialSpec::from_table_defaults() {
  TriaxialSpec s;
  s.material = ParticleMaterial::from_table_defaults();
  s.shape = parameter("specimen.shape").default_choice() == "box" ? SpecimenShape::box
                                                                  : SpecimenShape::cylinder;
  s.diameter = default_of("specimen.diameter_mm") * 1e-3;
  s.height = default_of("specimen.height_mm") * 1e-3;
  s.particle_count = static_cast<int>(default_of("specimen.particle_count"));
  s.porosity = default_of("specimen.porosity");
  s.preparation_friction = default_of("specimen.preparation_friction");
  s.platen_friction = default_of("boundary.platen_friction");
  s.lateral_friction = default_of("boundary.lateral_friction");
  s.lateral_rings = static_cast<int>(default_of("boundary.lateral_rings"));
  s.wall_stiffness_ratio = default_of("boundary.wall_stiffness_ratio");
  s.wall_poisson_ratio = default_of("boundary.wall_poisson_ratio");
  s.servo = {default_of("boundary.servo_relaxation"), default_of("boundary.servo_max_speed_m_s"),
             default_of("boundary.servo_integral_gain")};
  s.confining_pressure = default_of("test.confining_pressure_kPa") * 1e3;
  s.axial_strain_rate = default_of("test.axial_strain_rate_per_s");
  s.final_axial_strain = default_of("test.final_axial_strain");
  s.measurement = parameter("test.measurement").default_choice() == "global"
                      ? StrainMeasurement::global
                      : StrainMeasurement::middle_layers;
  s.middle_layers = static_cast<int>(default_of("test.middle_layers"));
  s.middle_span_fraction = default_of("test.middle_span_fraction");
  s.seed = static_cast<std::uint64_t>(default_of("run.seed"));
  s.threads = static_cast<int>(default_of("run.threads"));
  s.timestep_fraction = default_of("run.timestep_fraction");
  s.skin_fraction = default_of("run.neighbor_skin_fraction");
  s.local_damping = default_of("run.local_damping");
  s.gravity = default_of("run.gravity_m_s2");
  s.preparation_damping = default_of("run.preparation_damping");
  s.growth_steps = static_cast<int>(default_of("run.growth_steps"));
  s.consolidation_tolerance = default_of("run.consolidation_tolerance");
  s.max_preparation_steps = static_cast<long>(default_of("run.max_preparation_steps"));
  s.output_rows = static_cast<int>(default_of("run.output_rows"));
  return s;
}

}  // namespace triaxcal::engine
