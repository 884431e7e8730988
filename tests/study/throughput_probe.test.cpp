// The throughput probe (study/throughput_probe.hpp): a reference specimen
// whose shear is about 1,500 steps whatever the build's time step, one
// thread, with and without rolling resistance; its figures are checked in
// tests/study/throughput_cache.test.cpp ([slow]: it measures).
#include "study/throughput_probe.hpp"

#include <catch2/catch.hpp>

using namespace triaxcal;

TEST_CASE("the throughput probe is a short one-thread test with and without rolling resistance", "[study][cost]") {
  for (const bool rolling : {false, true}) {
    INFO("rolling " << rolling);
    const engine::TriaxialSpec s = study::throughput_probe_spec(rolling);
    const study::RunCost c = study::estimate_run_cost(s, true);
    CHECK(c.rolling_resistance == rolling);
    CHECK(s.threads == 1);
    CHECK(c.particles == 1000);
    // Its strain is chosen for 1,500 steps at its own time step.
    CHECK(c.shear_steps >= 1500);
    CHECK(c.shear_steps <= 1501);
    CHECK(c.growth_steps == 1000);
    // Quasi-static, as the runs it stands for.
    CHECK(c.inertial_number < 1e-3);
  }
}
