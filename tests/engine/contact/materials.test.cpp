// Bad material input is an InputError that names the field at fault
// (engine/core/errors.hpp), never a silent NaN further down.
#include "engine/contact/materials.hpp"

#include <cmath>
#include <limits>

#include <catch2/catch.hpp>

#include "engine/contact/hertz_mindlin.hpp"
#include "engine/core/errors.hpp"
#include "engine/protocol/triaxial_spec.hpp"

using namespace triaxcal::engine;
using Catch::Matchers::Contains;

namespace {
constexpr double not_a_number = std::numeric_limits<double>::quiet_NaN();
constexpr double infinite = std::numeric_limits<double>::infinity();
}  // namespace

TEST_CASE("a valid particle material passes and combines as in docs/design.md section 3",
          "[contact][materials][input]") {
  ParticleMaterial m;
  CHECK_NOTHROW(validate(m));
  const ContactCoefficients c = particle_pair_coefficients(m);
  CHECK(c.e_star == Approx(hertz::effective_young(m.young_modulus, m.poisson_ratio, m.young_modulus, m.poisson_ratio)));
  CHECK(c.beta == Approx(hertz::damping_beta(m.restitution)));
  CHECK(c.friction == m.sliding_friction);
  CHECK_NOTHROW(validate(TriaxialSpec::from_table_defaults().material));
}

TEST_CASE("bad particle material values throw InputError naming the field", "[contact][materials][input]") {
  auto rejects = [](auto change, const char* field) {
    ParticleMaterial m;
    change(m);
    CHECK_THROWS_AS(validate(m), InputError);
    CHECK_THROWS_WITH(validate(m), Contains(field));
    // The coefficient builders validate too.
    CHECK_THROWS_AS(particle_pair_coefficients(m), InputError);
    CHECK_THROWS_AS(particle_wall_coefficients(m, WallMaterial{}), InputError);
  };
  // Negative, zero and non-finite stiffness.
  rejects([](ParticleMaterial& m) { m.young_modulus = -1.0e8; }, "young_modulus");
  rejects([](ParticleMaterial& m) { m.young_modulus = 0.0; }, "young_modulus");
  rejects([](ParticleMaterial& m) { m.young_modulus = not_a_number; }, "young_modulus");
  rejects([](ParticleMaterial& m) { m.young_modulus = infinite; }, "young_modulus");
  rejects([](ParticleMaterial& m) { m.poisson_ratio = -0.1; }, "poisson_ratio");
  rejects([](ParticleMaterial& m) { m.poisson_ratio = 0.5; }, "poisson_ratio");
  rejects([](ParticleMaterial& m) { m.poisson_ratio = not_a_number; }, "poisson_ratio");
  rejects([](ParticleMaterial& m) { m.sliding_friction = -0.1; }, "sliding_friction");
  rejects([](ParticleMaterial& m) { m.sliding_friction = not_a_number; }, "sliding_friction");
  rejects([](ParticleMaterial& m) { m.rolling_friction = -0.1; }, "rolling_friction");
  rejects([](ParticleMaterial& m) { m.restitution = 0.0; }, "restitution");
  rejects([](ParticleMaterial& m) { m.restitution = 1.5; }, "restitution");
  rejects([](ParticleMaterial& m) { m.restitution = not_a_number; }, "restitution");
  rejects([](ParticleMaterial& m) { m.density = -2650.0; }, "density");
  rejects([](ParticleMaterial& m) { m.density = 0.0; }, "density");
}

TEST_CASE("bad wall material values throw InputError", "[contact][materials][input]") {
  auto rejects = [](auto change, const char* field) {
    WallMaterial w;
    change(w);
    CHECK_THROWS_AS(validate(w), InputError);
    CHECK_THROWS_WITH(validate(w), Contains(field));
    CHECK_THROWS_AS(particle_wall_coefficients(ParticleMaterial{}, w), InputError);
  };
  CHECK_NOTHROW(validate(WallMaterial{}));
  rejects([](WallMaterial& w) { w.young_modulus = -1.0; }, "young_modulus");
  rejects([](WallMaterial& w) { w.young_modulus = 0.0; }, "young_modulus");
  rejects([](WallMaterial& w) { w.poisson_ratio = 0.5; }, "poisson_ratio");
  rejects([](WallMaterial& w) { w.friction = -0.2; }, "friction");
  rejects([](WallMaterial& w) { w.rolling_friction = -0.2; }, "rolling friction");
}

TEST_CASE("rolling model names", "[contact][materials][input]") {
  for (const RollingModel m : {RollingModel::none, RollingModel::epsd2, RollingModel::cdt})
    CHECK(rolling_model_from_name(rolling_model_name(m)) == m);
  CHECK_THROWS_AS(rolling_model_from_name("epsd3"), InputError);
  CHECK_THROWS_WITH(rolling_model_from_name("epsd3"), Contains("epsd3"));
}
