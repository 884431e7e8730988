// Identity (issue 6): recordings made by the engine itself at known
// parameters, with another seed and measurement noise, are calibrated back
// through the real chain (design file, DEM runs, database). What can come
// back is limited by the scatter between packings (seeds): the test
// measures that scatter at the truth and judges the answer by it.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fmt/core.h>
#include <random>

#include "engine/measure/recording.hpp"
#include "engine/measure/responses.hpp"
#include "engine/protocol/triaxial_test.hpp"
#include "results_db/results_db.hpp"
#include "study/calibration/calibration.hpp"
#include "study/calibration/db_evaluator.hpp"
#include "study/design.hpp"

using namespace triaxcal;
using namespace triaxcal::study;
namespace fs = std::filesystem;

namespace {

// 800 spheres, 15 x 30 mm, to 5 % strain: ~1 s a run on one core.
std::string design_text(const std::string& recordings, int budget) {
  return fmt::format(R"(
[study]
name = "identity"
kind = "calibrate"
seeds = [1]
[base.material]
sliding_friction = 0.5
rolling_friction = 0.2
rolling_model = "epsd2"
young_modulus_MPa = 100.0
[base.specimen]
shape = "cylinder"
diameter_mm = 15.0
height_mm = 30.0
particle_count = 800
porosity = 0.38
psd = [[0.3, 0.0], [0.35, 0.5], [0.4, 1.0]]
[base.boundary]
lateral_rings = 2
[base.test]
axial_strain_rate_per_s = 2.0
final_axial_strain = 0.05
[base.run]
growth_steps = 1000
output_rows = 60
[calibration]
recordings = "{}"
free = {{ "material.sliding_friction" = [0.2, 0.9], "material.young_modulus_MPa" = [40.0, 400.0] }}
objective = "curves"
budget_runs = {}
replicate_seeds = 1
)",
                     recordings, budget);
}

}  // namespace

TEST_CASE("identity: engine-made recordings at known parameters are calibrated back", "[calibration][dem]") {
  const fs::path dir = fs::temp_directory_path() / fmt::format("triaxcal-identity-{}", ::getpid());
  fs::remove_all(dir);
  fs::create_directories(dir / "rec");
  const double mu_true = 0.5, e_true = 150.0;
  const std::uint64_t truth_seed = 7;

  // The recordings: the truth at another seed, 1 % (of peak q) noise on q
  // and 1e-4 on eps_v, the recording format's three columns.
  Design probe = design_from_text(design_text((dir / "rec").string(), 30), "identity.toml");
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n01(0.0, 1.0);
  for (double p : {100.0, 300.0}) {
    engine::TriaxialSpec s = probe.base;
    s.material.sliding_friction = mu_true;
    s.material.young_modulus = e_true * 1e6;
    s.confining_pressure = p * 1e3;
    s.seed = truth_seed;
    const auto result = engine::run_triaxial_test(s);
    engine::Recording rec;
    rec.header["recording"] = "drained triaxial compression";
    rec.header["source"] = "triaxcal identity test";
    rec.curve = result.curve;
    rec.curve.radial_strain.clear();
    double qmax = 0.0;
    for (double q : rec.curve.deviator_stress_kPa) qmax = std::max(qmax, q);
    for (std::size_t i = 1; i < rec.curve.size(); ++i) {
      rec.curve.deviator_stress_kPa[i] += 0.01 * qmax * n01(rng);
      rec.curve.volumetric_strain[i] += 1e-4 * n01(rng);
    }
    engine::write_recording((dir / "rec" / fmt::format("cid_{:g}kPa.csv", p)).string(), rec);
  }

  const Design design = design_from_text(design_text((dir / "rec").string(), 30), (dir / "identity.toml").string());
  const auto spec = calibration::read_calibration_spec(design);
  REQUIRE(spec.targets.size() == 2);
  auto db = results_db::ResultsDb::open((dir / "identity.db").string());
  ThreadExecutor executor(2);
  calibration::DbEvaluator evaluator(design, spec, db, executor, {}, design.name);
  calibration::CalibrateOptions options;
  options.final_axial_strain = design.base.final_axial_strain;
  const auto r = calibration::calibrate(spec, design.seeds, evaluator, options);

  REQUIRE(r.best.size() == 2);
  CHECK(r.runs_used <= spec.budget_runs);
  REQUIRE(r.replicate_scatter > 0.0);
  REQUIRE(r.valley.lower.size() == 2);

  // The truth's own misfit at the calibration's seed: what a perfect answer
  // scores, given that packings differ between seeds.
  const auto truth_runs = evaluator.evaluate({{mu_true, e_true}}, {0, 1}, design.seeds, "truth", calibration::Fidelity::high).front();
  std::vector<calibration::TestMisfit> tm;
  for (const auto& run : truth_runs.runs) {
    REQUIRE(run.ok);
    tm.push_back(run.misfit);
  }
  const double truth_misfit = calibration::overall_misfit(tm);
  INFO("best misfit " << r.best_misfit << ", truth misfit " << truth_misfit << ", replicate scatter "
                      << r.replicate_scatter << "; mu " << r.best[0] << " in [" << r.valley.lower[0] << ", "
                      << r.valley.upper[0] << "], E " << r.best[1] << " in [" << r.valley.lower[1] << ", "
                      << r.valley.upper[1] << "]");
  // The answer fits at least as well as the truth, up to the replicate scatter.
  CHECK(r.best_misfit <= truth_misfit + r.replicate_scatter);

  // Each parameter: the truth lies in the valley the replicate scatter
  // allows; an identified parameter comes back within that valley's width.
  const std::vector<double> truth{mu_true, e_true};
  for (std::size_t i = 0; i < 2; ++i) {
    INFO(spec.free[i].key);
    CHECK(truth[i] >= r.valley.lower[i]);
    CHECK(truth[i] <= r.valley.upper[i]);
    if (r.valley.identified[i]) CHECK(std::abs(r.best[i] - truth[i]) <= r.valley.upper[i] - r.valley.lower[i]);
  }
  // The valley is the surrogate's claim; DEM runs check it independently.
  // An identified parameter: at the bound farthest from its valley (the
  // others at the answer) the DEM misfits clearly worse than the valley's
  // threshold. A poorly determined one: the valley's points at either end of
  // its range fit, in the DEM, within the threshold up to the replicate scatter.
  const auto dem_misfit = [&](const std::vector<double>& point, const std::string& label) {
    const auto e = evaluator.evaluate({point}, {0, 1}, design.seeds, label, calibration::Fidelity::high).front();
    std::vector<calibration::TestMisfit> m;
    for (const auto& run : e.runs) {
      REQUIRE(run.ok);
      m.push_back(run.misfit);
    }
    return calibration::overall_misfit(m);
  };
  for (std::size_t i = 0; i < 2; ++i) {
    INFO(spec.free[i].key << (r.valley.identified[i] ? " identified" : " poorly determined") << ", valley ["
                          << r.valley.lower[i] << ", " << r.valley.upper[i] << "], threshold " << r.valley.threshold);
    if (r.valley.identified[i]) {
      std::vector<double> far = r.best;
      const double to_lower = r.valley.lower[i] - spec.free[i].lower, to_upper = spec.free[i].upper - r.valley.upper[i];
      far[i] = to_lower > to_upper ? spec.free[i].lower : spec.free[i].upper;
      const double m = dem_misfit(far, "outside the valley");
      INFO("DEM misfit at " << far[i] << ": " << m);
      CHECK(m > r.valley.threshold);
    } else {
      REQUIRE_FALSE(r.valley.points.empty());
      const auto by_i = [i](const auto& a, const auto& b) { return a[i] < b[i]; };
      for (const auto& end : {*std::min_element(r.valley.points.begin(), r.valley.points.end(), by_i),
                              *std::max_element(r.valley.points.begin(), r.valley.points.end(), by_i)}) {
        const double m = dem_misfit(end, "valley end");
        INFO("DEM misfit at the valley's end " << end[i] << ": " << m);
        CHECK(m <= r.valley.threshold + r.replicate_scatter);
      }
    }
  }
  // A second calibration on the same database starts from the stored runs:
  // with a budget of one more point it finds the first one's answer again.
  auto again = spec;
  again.budget_runs = 2;
  again.replicate_seeds = 0;
  calibration::DbEvaluator evaluator2(design, again, db, executor, {}, design.name);
  const auto r2 = calibration::calibrate(again, design.seeds, evaluator2, options);
  CHECK(r2.runs_reused >= 2 * 10);
  CHECK(r2.runs_used <= 2);
  CHECK(r2.best_misfit <= r.best_misfit);
  fs::remove_all(dir);
}
