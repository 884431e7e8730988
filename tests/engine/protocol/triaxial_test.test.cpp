// The triaxial test end to end at a small size (issue 3's checks): a
// 20 x 40 mm cylinder of 1,200 spheres, sheared at 2 /s to 12 %.
#include "engine/protocol/triaxial_test.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>

#include "engine/measure/responses.hpp"

using namespace triaxcal::engine;

namespace {

TriaxialSpec small_dense_spec() {
  TriaxialSpec s = TriaxialSpec::from_table_defaults();
  s.material.young_modulus = 1.0e8;
  s.material.sliding_friction = 0.5;
  s.material.rolling_friction = 0.3;
  s.material.rolling_model = RollingModel::epsd2;
  s.shape = SpecimenShape::cylinder;
  s.diameter = 0.020;
  s.height = 0.040;
  s.particle_count = 1200;
  s.porosity = 0.37;
  s.psd = {{0.25e-3, 0.0}, {0.35e-3, 0.5}, {0.5e-3, 1.0}};
  s.preparation_friction = 0.05;  // a dense packing
  s.platen_friction = 0.5;
  s.lateral_rings = 8;
  s.confining_pressure = 1.0e5;
  s.axial_strain_rate = 2.0;
  s.final_axial_strain = 0.12;
  s.measurement = StrainMeasurement::middle_layers;
  s.output_rows = 120;
  s.seed = 3;
  return s;
}

// Two runs that come to shear in the same state, bit for bit, and are
// sheared for a few rows.
void check_same_state_at_shear(const TriaxialResult& a, const TriaxialResult& b) {
  CHECK(b.porosity_consolidated == a.porosity_consolidated);
  CHECK(b.coordination_consolidated == a.coordination_consolidated);
  CHECK(b.preparation_steps == a.preparation_steps);
  CHECK(b.consolidated_wall_stress == a.consolidated_wall_stress);
  REQUIRE(a.rows.size() == b.rows.size());
  REQUIRE(a.rows.size() > 2);
  CHECK(b.rows[0].deviator_kPa == a.rows[0].deviator_kPa);  // the first row is the state at shear
}

// A squat box (H/D = 1: the platens act on the whole specimen) of 400
// spheres, global strains, one lateral wall per side.
TriaxialSpec small_squat_box_spec(double final_axial_strain, int output_rows) {
  TriaxialSpec s = small_dense_spec();
  s.shape = SpecimenShape::box;
  s.diameter = 0.012;
  s.height = 0.012;
  s.particle_count = 400;
  s.final_axial_strain = final_axial_strain;
  s.output_rows = output_rows;
  s.measurement = StrainMeasurement::global;
  s.lateral_rings = 1;
  return s;
}

const TriaxialResult& dense_rough_result() {
  static const TriaxialResult r = run_triaxial_test(small_dense_spec());
  return r;
}

}  // namespace

TEST_CASE("consolidation brings the specimen itself to sigma3, as its contact forces measure", "[protocol][triaxial]") {
  // consolidate() ends on the walls' own window means, so those cannot check
  // it. The Love-Weber stress of the middle part (sum of contact force x
  // branch vector over the volume) is a second, independent measure: at the
  // start of shear it must be isotropic at sigma3.
  const TriaxialResult& r = dense_rough_result();
  REQUIRE(r.consolidated_wall_stress.size() == 2 + 8);
  const ShearRow& start = r.rows.front();
  INFO("middle part: p = " << start.middle_mean_stress_kPa << " kPa, q = " << start.middle_deviator_kPa
                            << " kPa; walls: sigma3 " << start.sigma3_kPa << " kPa, q " << start.deviator_kPa << " kPa");
  REQUIRE(start.axial_strain == 0.0);
  // 5 % of sigma3: a sub-volume average whose boundary cuts branch vectors
  // (measured: p 98.1 kPa, q -1.1 kPa; without the ring contacts in the sum
  // the lateral stress read 14 % low and q +9.9 kPa).
  CHECK(start.middle_mean_stress_kPa == Approx(100.0).epsilon(0.05));
  CHECK(std::abs(start.middle_deviator_kPa) <= 5.0);
}

TEST_CASE("a dense specimen peaks, then dilates; rolling resistance raises the peak", "[protocol][triaxial]") {
  const TriaxialResult& r = dense_rough_result();
  const Responses with_rolling = compute_responses(r.curve);
  INFO("phi_peak " << with_rolling.phi_peak_deg << " psi_max " << with_rolling.psi_max_deg << " phi_cs "
                   << with_rolling.phi_cs_deg);
  CHECK(with_rolling.phi_peak_deg > 30.0);
  CHECK(with_rolling.phi_peak_deg < 50.0);
  CHECK(with_rolling.psi_max_deg > 0.0);
  CHECK(with_rolling.phi_cs_deg < with_rolling.phi_peak_deg);
  CHECK(r.inertial_number_max < kQuasiStaticInertialNumber);

  TriaxialSpec no_rolling = small_dense_spec();
  no_rolling.material.rolling_friction = 0.0;
  const Responses without = compute_responses(run_triaxial_test(no_rolling).curve);
  INFO("phi_peak without rolling resistance " << without.phi_peak_deg);
  CHECK(without.phi_peak_deg < with_rolling.phi_peak_deg - 1.0);
}

TEST_CASE("rough platens make the specimen barrel; smooth platens keep it uniform", "[protocol][triaxial]") {
  // End restraint: friction on the platens holds the ends, so the middle
  // rings move out further (barrelling) and the middle part, free of the
  // restrained end zones, dilates more than the specimen as a whole.
  const TriaxialResult& rough = dense_rough_result();
  const auto& radii = rough.final_ring_radii;
  REQUIRE(radii.size() == 8);
  const double middle = 0.5 * (radii[3] + radii[4]);
  const double ends = 0.5 * (radii[0] + radii[7]);
  INFO("middle ring radius " << middle << " end ring radius " << ends);
  CHECK(middle > ends);
  const ShearRow& end_rough = rough.rows.back();
  INFO("rough: global eps_v " << end_rough.volumetric_strain << " middle eps_v " << end_rough.middle_volumetric_strain);
  CHECK(end_rough.middle_volumetric_strain < end_rough.volumetric_strain - 0.005);

  TriaxialSpec smooth_spec = small_dense_spec();
  smooth_spec.platen_friction = 0.0;
  const TriaxialResult smooth = run_triaxial_test(smooth_spec);
  // The middle part is a few particles high: under smooth platens it
  // scatters about the global measure by up to about 1e-2 either way (a
  // shear band through it or past it; the order the particles are numbered
  // in, which changes the sums' order, moves that scatter). End restraint is
  // one-sided: rough platens make the middle dilate more than the whole. So
  // with smooth platens the middle's lead in dilation, at every sampled row,
  // stays below half of what the rough platens cause at the end.
  const double rough_lead = end_rough.volumetric_strain - end_rough.middle_volumetric_strain;
  double largest_lead = -1.0;
  for (const auto& row : smooth.rows)
    largest_lead = std::max(largest_lead, row.volumetric_strain - row.middle_volumetric_strain);
  INFO("smooth platens: largest lead of the middle's dilation over the whole " << largest_lead
       << "; rough platens at the end " << rough_lead);
  CHECK(largest_lead < 0.5 * rough_lead);
  const double smooth_bulge = 0.5 * (smooth.final_ring_radii[3] + smooth.final_ring_radii[4]) -
                              0.5 * (smooth.final_ring_radii[0] + smooth.final_ring_radii[7]);
  CHECK(smooth_bulge < middle - ends);
}

TEST_CASE("a run from a stored packing gives the fresh run's numbers exactly", "[protocol][triaxial]") {
  TriaxialSpec s = small_dense_spec();
  s.particle_count = 500;
  s.final_axial_strain = 0.02;
  s.output_rows = 20;
  const TriaxialResult fresh = run_triaxial_test(s);

  // Through the text format, as the specimen cache stores it.
  const Packing grown = prepare_packing(s);
  const auto path = std::filesystem::temp_directory_path() / "triaxcal_cached_packing_test.txt";
  write_packing(path.string(), grown);
  const Packing stored = read_packing(path.string());
  std::filesystem::remove(path);
  TriaxialOptions o;
  o.initial_packing = &stored;
  o.from_cache = true;
  const TriaxialResult cached = run_triaxial_test(s, o);

  REQUIRE(cached.rows.size() == fresh.rows.size());
  for (std::size_t k = 0; k < fresh.rows.size(); ++k) {
    CHECK(cached.rows[k].deviator_kPa == fresh.rows[k].deviator_kPa);
    CHECK(cached.rows[k].volumetric_strain == fresh.rows[k].volumetric_strain);
  }
  CHECK(cached.preparation_steps == fresh.preparation_steps);
  CHECK(cached.porosity_consolidated == fresh.porosity_consolidated);
}

TEST_CASE("wall friction acts in shear only: a box consolidates as with smooth walls", "[protocol][triaxial]") {
  // Rough platens and walls of a box hold a fixed wall off sigma3 by what
  // their friction carries; consolidation runs without it (both passes) and
  // shear starts with it. From one grown packing, the rough and the smooth
  // box come to shear in the same state bit for bit; only the shear differs.
  TriaxialSpec smooth = small_squat_box_spec(0.03, 10);
  smooth.platen_friction = 0.0;
  TriaxialSpec rough = smooth;
  rough.platen_friction = 0.8;
  rough.lateral_friction = 0.3;
  const Packing grown = prepare_packing(smooth);
  TriaxialOptions o;
  o.initial_packing = &grown;
  o.from_cache = true;
  const TriaxialResult a = run_triaxial_test(smooth, o);
  const TriaxialResult b = run_triaxial_test(rough, o);
  check_same_state_at_shear(a, b);
  // Rough platens strengthen a squat specimen (end restraint).
  CHECK(b.rows.back().deviator_kPa > a.rows.back().deviator_kPa);
}

TEST_CASE("sigma3 of a rough-platen box is the stress its servo walls hold and not its fixed walls", "[protocol][triaxial]") {
  // The specimen spreads toward the servo walls x_max and y_max; rough
  // platens hold it back, and the fixed walls x_min and y_min take that
  // traction on top of sigma3. sigma3 is the stress the test applies (the
  // servo walls'), as in a laboratory and in LIGGGHTS' recordings; the four
  // walls' mean climbed 43 % above it on 8,000 spheres (bench/README.md),
  // and here, measured so, it read 110-113 kPa past 3 % axial strain.
  TriaxialSpec s = small_squat_box_spec(0.06, 12);
  s.platen_friction = 0.8;
  const TriaxialResult r = run_triaxial_test(s);
  REQUIRE(r.rows.size() > 6);
  for (std::size_t k = r.rows.size() / 2; k < r.rows.size(); ++k) {
    INFO("row " << k << " at eps_a " << r.rows[k].axial_strain);
    CHECK(r.rows[k].sigma3_kPa == Approx(100.0).epsilon(0.03));
  }
}

TEST_CASE("asperity wear acts in shear only: the state at shear is the one without wear", "[protocol][triaxial][wear]") {
  // The packing and its consolidation are the same bit for bit with wear on
  // (study/run_key.cpp shares their keys on that ground); only the shear
  // differs, and there wear can only lower the strength.
  TriaxialSpec plain = small_dense_spec();
  plain.particle_count = 500;
  plain.final_axial_strain = 0.04;
  plain.output_rows = 20;
  plain.material.rolling_friction = 0.0;
  plain.material.rolling_model = RollingModel::none;
  TriaxialSpec worn = plain;
  worn.material.friction_damage = 0.9;
  worn.material.asperity_wear_strength = 1.0e3;  // wears within a few micrometres of slide
  const TriaxialResult a = run_triaxial_test(plain);
  const TriaxialResult b = run_triaxial_test(worn);
  CHECK(b.porosity_prepared == a.porosity_prepared);
  check_same_state_at_shear(a, b);
  double peak_plain = 0.0, peak_worn = 0.0;
  for (std::size_t k = 0; k < a.rows.size(); ++k) {
    peak_plain = std::max(peak_plain, a.rows[k].deviator_kPa);
    peak_worn = std::max(peak_worn, b.rows[k].deviator_kPa);
  }
  CHECK(peak_worn < 0.9 * peak_plain);
}

TEST_CASE("a corner strength without rolling resistance is warned of, not silently ignored", "[protocol][corners]") {
  TriaxialSpec s = small_dense_spec();
  s.particle_count = 300;
  s.final_axial_strain = 0.002;
  s.output_rows = 5;
  s.material.corner_strength = 1.0e6;
  const auto has_warning = [](const TriaxialResult& r) {
    for (const auto& w : r.warnings)
      if (w.find("material.corner_strength_MPa has no effect") != std::string::npos) return true;
    return false;
  };
  CHECK_FALSE(has_warning(run_triaxial_test(s)));  // epsd2, mu_r 0.3: it acts
  s.material.rolling_model = RollingModel::none;
  CHECK(has_warning(run_triaxial_test(s)));
}
