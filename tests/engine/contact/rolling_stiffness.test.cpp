// The epsd2 rolling stiffness, both ways material.rolling_stiffness offers
// (docs/design.md section 3 and bench/peers): two spheres of R = 1 mm overlapping
// by 10 um roll on each other without slip (omega_i = -omega_j), so there is
// no tangential force and the torque is the rolling moment alone, growing by
// kr * 2 w dt a step. bench/peers/epsd2_probe.sh runs the same contact
// (bench/peers/epsd2_probe.liggghts) in the installed LIGGGHTS 3.8 and
// bench/peers/results/epsd2_probe.txt keeps what it printed: after 100 steps
// of 1 us at w = 1 rad/s a torque of -3.23248814257e-07 N m on sphere i,
// i.e. kr = kt R*² (1.616e-3 N m/rad), not 2.25 kn mu_r² R*² (2.83e-5 N m/rad),
// and a normal force of 0.0502831488844 N. The test reads that file.
#include <catch2/catch.hpp>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "engine/contact/contact_law.hpp"
#include "engine/contact/materials.hpp"
#include "engine/protocol/triaxial_spec.hpp"

using namespace triaxcal::engine;

namespace {

// The last thermo row of the LIGGGHTS probe's stored output: "step N
// torque_z T force_x F" -> {"torque_z": T, "force_x": F}.
std::map<std::string, double> liggghts_probe_last_row() {
  std::ifstream in(std::string(TRIAXCAL_SOURCE_DIR) + "/bench/peers/results/epsd2_probe.txt");
  REQUIRE(in);
  std::map<std::string, double> row;
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::string first;
    if (!(words >> first) || first != "step") continue;
    row.clear();
    std::string name;
    double value = 0.0;
    words >> value;
    row["step"] = value;
    while (words >> name >> value) row[name] = value;
  }
  return row;
}

double torque_after(RollingStiffness stiffness, int steps) {
  ParticleMaterial m;  // E 1e8, nu 0.25, e 0.5, mu 0.5
  m.rolling_friction = 0.1;
  m.rolling_model = RollingModel::epsd2;
  m.rolling_stiffness = stiffness;
  const ContactCoefficients c = particle_pair_coefficients(m);
  const double r = 1.0e-3, overlap = 1.0e-5, dt = 1.0e-6;
  const double mass = 2650.0 * 4.18879 * r * r * r;
  ContactInput in{{-1.0, 0.0, 0.0}, overlap, 0.5 * r, 0.5 * mass, r, r, {0, 0, 0}, {0, 0, 1.0}, {0, 0, -1.0}};
  ContactHistory h;
  ContactResult out{};
  for (int s = 0; s < steps; ++s) out = compute_contact(c, in, h, dt);
  CHECK(norm(out.force - out.normal_force * in.normal) < 1e-12 * out.normal_force);  // no tangential force
  return out.torque_i.z;
}

}  // namespace

TEST_CASE("epsd2 rolling stiffness: ai2011 and the LIGGGHTS 3.8 variant", "[contact][rolling]") {
  const double root = hertz::contact_root(0.5e-3, 1.0e-5);
  const ParticleMaterial m;
  const ContactCoefficients c = particle_pair_coefficients(m);
  const double kn = hertz::normal_stiffness(c.e_star, root), kt = hertz::tangential_stiffness(c.g_star, root);
  const double rotation = 100 * 2.0 * 1.0e-6;  // relative rolling angle after 100 steps [rad]

  SECTION("ai2011 (default): kr = 2.25 kn mu_r^2 R*^2") {
    CHECK(torque_after(RollingStiffness::ai2011, 100) ==
          Approx(-2.25 * kn * 0.01 * 0.25e-6 * rotation).epsilon(1e-9));
  }
  SECTION("liggghts: kr = kt R*^2, as the installed LIGGGHTS measures") {
    const double t = torque_after(RollingStiffness::liggghts, 100);
    CHECK(t == Approx(-kt * 0.25e-6 * rotation).epsilon(1e-9));
    const auto liggghts = liggghts_probe_last_row();
    REQUIRE(liggghts.at("step") == 100.0);
    CHECK(t == Approx(liggghts.at("torque_z")).epsilon(1e-6));
    // The same Hertz normal force kn dn in both engines: the probe's contact is ours.
    CHECK(kn * 1.0e-5 == Approx(-liggghts.at("force_x")).epsilon(1e-6));
  }
  SECTION("both are capped at mu_r R* |Fn|") {
    const double cap = 0.1 * 0.5e-3 * kn * 1.0e-5;
    CHECK(torque_after(RollingStiffness::liggghts, 2000) == Approx(-cap).epsilon(1e-9));
  }
  SECTION("the default is that of docs/design.md section 3") {
    CHECK(TriaxialSpec::from_table_defaults().material.rolling_stiffness == RollingStiffness::ai2011);
    CHECK(rolling_stiffness_from_name(rolling_stiffness_name(RollingStiffness::liggghts)) ==
          RollingStiffness::liggghts);
    CHECK_THROWS(rolling_stiffness_from_name("linear"));
  }
}
