// What the searched box reaches (reach.hpp): ranges and differences over
// the verified points only, with the answer's seeds as the error bar.
#include <catch2/catch.hpp>

#include <cmath>

#include "study/calibration/reach.hpp"

using namespace triaxcal::study::calibration;

namespace {

TestRun run_of(int target, std::uint64_t seed, double phi) {
  TestRun r;
  r.target = target;
  r.seed = seed;
  r.ok = true;
  r.responses["phi_peak_deg"] = phi;
  return r;
}

Evaluation point(std::vector<double> values, double phi50, double phi200, Fidelity fidelity, std::string origin) {
  Evaluation e;
  e.values = std::move(values);
  e.fidelity = fidelity;
  e.origin = std::move(origin);
  e.misfit = 0.2;
  e.runs = {run_of(0, 1, phi50), run_of(1, 1, phi200)};
  return e;
}

}  // namespace

TEST_CASE("the reach of a calibration: verified points only, the answer's seeds as the error bar", "[calibration][reach]") {
  CalibrationSpec spec;
  spec.free = {{"material.sliding_friction", 0.1, 0.5, false}};
  spec.responses = {"phi_peak_deg"};
  for (double p : {50.0, 200.0}) {
    Target t;
    t.confining_pressure_kPa = p;
    t.responses["phi_peak_deg"] = p == 50.0 ? 48.1 : 39.5;
    spec.targets.push_back(t);
  }
  CalibrationResult r;
  r.history.push_back(point({0.2}, 40.0, 38.0, Fidelity::high, "space-filling"));
  r.history.push_back(point({0.5}, 45.0, 41.0, Fidelity::high, "surrogate"));  // the answer
  // A small specimen's point reaches further, but is no verification.
  r.history.push_back(point({0.4}, 52.0, 38.0, Fidelity::low, "space-filling"));
  Evaluation rep = point({0.5}, 46.0, 40.0, Fidelity::high, "replicate");
  rep.misfit = std::nan("");
  for (auto& run : rep.runs) run.seed = 1001;
  r.history.push_back(rep);
  r.best = {0.5};
  r.best_runs = r.history[1].runs;

  const Reach reach = reach_of(spec, r);
  REQUIRE(reach.responses.size() == 2);
  CHECK(reach.responses[0].lowest == 40.0);
  CHECK(reach.responses[0].highest == 45.0);
  CHECK(reach.responses[0].points == 2);
  CHECK(reach.responses[0].at_answer == Approx(45.5));
  CHECK(reach.responses[0].run_scatter == Approx(std::sqrt(0.5)));  // sd of 45 and 46
  CHECK(reach.responses[0].recorded == 48.1);
  REQUIRE(reach.differences.size() == 1);
  const auto& d = reach.differences[0];
  CHECK(d.largest == Approx(4.0));
  CHECK(d.largest_at == std::vector<double>{0.5});
  CHECK(d.smallest == Approx(2.0));
  CHECK(d.at_answer == Approx(5.0));                   // 45.5 - 40.5
  CHECK(d.run_scatter == Approx(std::sqrt(0.5 + 0.5)));  // both pressures' sd in quadrature
  CHECK(d.recorded == Approx(8.6));
}
