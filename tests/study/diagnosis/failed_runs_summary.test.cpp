// failed_runs_summary: a re-calibration's failed runs, said in its evidence.
#include "study/diagnosis/failed_runs_summary.hpp"

#include <catch2/catch.hpp>

using namespace triaxcal::study;

namespace {

calibration::Evaluation point(std::vector<std::string> errors) {
  calibration::Evaluation e;
  for (auto& error : errors) {
    calibration::TestRun r;
    r.ok = error.empty();
    r.error = std::move(error);
    e.runs.push_back(std::move(r));
  }
  return e;
}

}  // namespace

TEST_CASE("failed runs are counted with the points they hit and the commonest reason", "[diagnosis]") {
  calibration::CalibrationResult res;
  CHECK(diagnosis::failed_runs_summary(res).empty());
  res.history.push_back(point({"", "", ""}));
  CHECK(diagnosis::failed_runs_summary(res).empty());
  const std::string held = "consolidation did not hold sigma3 = 100.0 kPa within 1.0 % after 400000 steps";
  res.history.push_back(point({"", held + "; last window's stresses: x_min=98.7kPa", ""}));
  res.history.push_back(point({held + "; last window's stresses: x_min=98.6kPa", "", "out of reach"}));
  CHECK(diagnosis::failed_runs_summary(res) ==
        "3 of its runs failed, at 2 of its 3 points (most often: " + held + ")");
}
