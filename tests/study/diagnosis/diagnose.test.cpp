// The diagnosis proven on concealed data at a small size (issue 7): the
// recordings come from the engine with one catalog effect switched on, or
// none, with another seed, 1.25 x the particles and measurement noise; the
// diagnosis runs without being told. Required: each hidden effect named,
// the control not flagged, the RMSE down by at least 30 % where an effect
// was hidden. Only the leading candidate is re-calibrated here, to keep the
// test to about two minutes (bench/diagnosis_confusion.sh runs the whole
// catalog, two leading candidates, at a larger size.)
#include <catch2/catch.hpp>

#include <algorithm>

#include <filesystem>
#include <fmt/core.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "engine/core/errors.hpp"
#include "engine/measure/recording.hpp"
#include "results_db/results_db.hpp"
#include "study/calibration/calibration.hpp"
#include "study/calibration/db_evaluator.hpp"
#include "study/design.hpp"
#include "study/diagnosis/conceal.hpp"
#include "study/diagnosis/diagnose.hpp"
#include "study/executor.hpp"

using namespace triaxcal;
using namespace triaxcal::study;
namespace fs = std::filesystem;

namespace {

// 600 spheres (750 in the concealed recordings), 39 x 80 mm, global strains,
// smooth platens, 8 rings, to 8 % strain at 50, 200 and 400 kPa: about a
// second a run.
constexpr const char* kBase = R"(
[base.material]
young_modulus_MPa = 100.0
poisson_ratio = 0.25
sliding_friction = 0.5
rolling_model = "none"
rolling_friction = 0.0
[base.specimen]
diameter_mm = 39.0
height_mm = 80.0
particle_count = 600
porosity = 0.38
psd = [[0.25, 0.00], [0.28, 0.12], [0.30, 0.22], [0.33, 0.40], [0.35, 0.50], [0.38, 0.65], [0.42, 0.82], [0.46, 0.94], [0.50, 1.00]]
[base.boundary]
platen_friction = 0.0
lateral_rings = 8
[base.test]
axial_strain_rate_per_s = 1.0
final_axial_strain = 0.08
measurement = "global"
)";

struct ConcealedDiagnosis {
  diagnosis::DiagnosisResult result;
  // The base model at the concealed recordings' own parameters (the truth
  // of the free ones, no effect), scored by the same misfit at the
  // calibration's seed: what a model lacking nothing achieves.
  double truth_base_misfit = 0.0;
};

// `candidates`: a TOML array for [diagnosis] candidates, or "" for the
// whole catalog.
ConcealedDiagnosis diagnose_concealed(const std::string& effect, const fs::path& dir,
                                      const std::string& candidates = "") {
  fs::create_directories(dir / "rec");
  const std::string design_text = fmt::format(R"([study]
name = "concealed-{}"
kind = "diagnose"
seeds = [1]
{}
[calibration]
recordings = "rec"
free = {{ "material.sliding_friction" = [0.2, 0.9], "material.young_modulus_MPa" = [40.0, 400.0] }}
objective = "curves"
budget_runs = 33
[diagnosis]
budget_runs = 160
leading = 1
{}
)",
                                              effect, kBase, candidates.empty() ? "" : "candidates = " + candidates);
  const fs::path design_path = dir / "design.toml";
  const Design design = design_from_text(design_text, design_path.string());
  diagnosis::ConcealOptions conceal;
  conceal.effect = effect;
  for (const auto& r : diagnosis::make_concealed_recordings(design.base, conceal))
    engine::write_recording((dir / "rec" / r.file_name).string(), r.recording);
  const auto cal = calibration::read_calibration_spec(design);
  const auto spec = diagnosis::read_diagnosis_spec(design);
  auto db = results_db::ResultsDb::open((dir / "runs.db").string());
  ThreadExecutor executor(2);
  ConcealedDiagnosis out{diagnosis::diagnose(design, cal, spec, db, executor), 0.0};
  calibration::DbEvaluator evaluator(design, cal, db, executor, {}, design.name);
  const std::vector<double> truth{design.base.material.sliding_friction, design.base.material.young_modulus / 1e6};
  std::vector<int> tests(cal.targets.size());
  for (std::size_t i = 0; i < tests.size(); ++i) tests[i] = static_cast<int>(i);
  std::vector<calibration::TestMisfit> misfits;
  for (const auto& run : evaluator.evaluate({truth}, tests, design.seeds, "truth", calibration::Fidelity::high).front().runs) {
    REQUIRE(run.ok);
    misfits.push_back(run.misfit);
  }
  out.truth_base_misfit = calibration::overall_misfit(misfits);
  return out;
}

}  // namespace

TEST_CASE("diagnosis names hidden effects on concealed data and leaves the control alone", "[diagnosis][dem]") {
  const fs::path root = fs::temp_directory_path() / fmt::format("triaxcal-diagnose-{}", ::getpid());
  fs::remove_all(root);
  for (const std::string effect : {"none", "cohesion", "rolling_resistance"}) {
    DYNAMIC_SECTION("hidden effect: " << effect) {
      const auto concealed = diagnose_concealed(effect, root / effect);
      const auto& r = concealed.result;
      INFO(r.conclusion);
      INFO(diagnosis::diagnosis_json(r).substr(0, 3000));
      CHECK(r.missing_physics == effect);
      CHECK(r.runs_used <= 160);
      REQUIRE(r.rmse_before > 0.0);
      INFO("base model at the truth: misfit " << concealed.truth_base_misfit << "; replicate scatter "
                                              << r.replicate_scatter);
      if (effect == "none") {
        // Nothing is missing: the calibrated base model fits as well as the
        // truth itself, up to the scatter between packings.
        REQUIRE(r.replicate_scatter > 0.0);
        CHECK(r.rmse_before <= concealed.truth_base_misfit + r.replicate_scatter);
      } else {
        CHECK(r.rmse_after <= 0.7 * r.rmse_before);  // at least 30 % lower
        REQUIRE_FALSE(r.ranking.empty());
        CHECK(r.ranking.front().name == effect);
        CHECK(r.ranking.front().score > 0.0);
        CHECK_FALSE(r.ranking.front().evidence.empty());
      }
      const std::string json = diagnosis::diagnosis_json(r);
      for (const char* key : {"\"missing_physics\"", "\"ranking\"", "\"rmse_before\"", "\"rmse_after\"", "\"runs_used\""})
        CHECK(json.find(key) != std::string::npos);
    }
  }
  fs::remove_all(root);
}

TEST_CASE("a [diagnosis] section with an unknown candidate is refused with the catalog's names", "[diagnosis]") {
  const std::string text = fmt::format(R"([study]
name = "bad"
kind = "diagnose"
seeds = [1]
{}
[diagnosis]
candidates = ["rolling_resistance", "magnetism"]
)",
                                       kBase);
  const Design d = design_from_text(text, "bad.toml");
  try {
    diagnosis::read_diagnosis_spec(d);
    FAIL("no error");
  } catch (const engine::InputError& e) {
    const std::string m = e.what();
    CHECK(m.find("bad.toml:") != std::string::npos);
    CHECK(m.find("magnetism") != std::string::npos);
    CHECK(m.find("grain_crushing") != std::string::npos);
  }
  const std::string unknown_key = fmt::format("[study]\nname = \"b\"\nkind = \"diagnose\"\nseeds = [1]\n{}\n[diagnosis]\nbudgetruns = 3\n", kBase);
  CHECK_THROWS_WITH(diagnosis::read_diagnosis_spec(design_from_text(unknown_key, "b.toml")),
                    Catch::Contains("diagnosis.budgetruns") && Catch::Contains("budget_runs"));
}

TEST_CASE("diagnosis.json lists the base answer's and each re-calibration's parameters on a bound", "[diagnosis][bounds]") {
  diagnosis::DiagnosisResult r;
  r.base.free = {{"material.sliding_friction", 0.2, 0.5, false}, {"material.rolling_friction", 0.0, 0.5, false}};
  r.base.best = {0.35, 0.5};
  r.base_on_bound = calibration::keys_on_bound(r.base.free, r.base.best);
  REQUIRE(r.base_on_bound == std::vector<std::string>{"material.rolling_friction"});
  diagnosis::RankedCandidate c;
  c.name = "cohesion";
  c.recalibrated = true;
  c.on_bound = {"material.cohesion_kPa"};
  r.ranking.push_back(c);
  const auto j = nlohmann::json::parse(diagnosis::diagnosis_json(r));
  CHECK(j["base_on_bound"] == nlohmann::json::array({"material.rolling_friction"}));
  CHECK(j["ranking"][0]["on_bound"] == nlohmann::json::array({"material.cohesion_kPa"}));
  CHECK(j["base_beyond_physical_range"].empty());
  CHECK(j["chosen_beyond_physical_range"].empty());
}

TEST_CASE("diagnosis.json lists a base answer beyond the physical range with its range and source",
          "[diagnosis][bounds]") {
  diagnosis::DiagnosisResult r;
  r.base.free = {{"material.sliding_friction", 0.2, 0.9, false}, {"material.young_modulus_MPa", 40.0, 400.0, true}};
  r.base.best = {0.73, 88.0};
  r.base_beyond_physical_range = calibration::beyond_physical_range(r.base.free, r.base.best);
  const auto j = nlohmann::json::parse(diagnosis::diagnosis_json(r));
  REQUIRE(j["base_beyond_physical_range"].size() == 1);  // the softened E is not a finding
  CHECK(j["base_beyond_physical_range"][0]["key"] == "material.sliding_friction");
  CHECK(j["base_beyond_physical_range"][0]["value"] == 0.73);
  CHECK(j["base_beyond_physical_range"][0]["physical_max"] == 0.5);
  CHECK_FALSE(j["base_beyond_physical_range"][0]["source"].get<std::string>().empty());
}

TEST_CASE("leave-one-out: the hidden effect taken out of the catalog is unexplained and not a wrong name",
          "[diagnosis][dem]") {
  // Rolling resistance hidden, its entry taken out of the candidates: no
  // entry left is the physics, so the answer must not name one.
  const fs::path root = fs::temp_directory_path() / fmt::format("triaxcal-diagnose-loo-{}", ::getpid());
  fs::remove_all(root);
  const auto concealed =
      diagnose_concealed("rolling_resistance", root,
                                              R"(["end_restraint", "cohesion", "grain_crushing", "asperity_wear", "corner_breakage"])");
  const auto& r = concealed.result;
  INFO(r.conclusion);
  INFO(diagnosis::diagnosis_json(r).substr(0, 3000));
  CHECK(r.missing_physics == diagnosis::kAnswerUnexplained);
  for (const auto& entry : r.ranking) CHECK(entry.name != "rolling_resistance");
  // The answer keeps what is left: the base's significant cells or the best
  // candidate's remaining ones.
  CHECK_FALSE(r.remaining_mismatch.empty());
  // A modelled best candidate comes with its own calibration and its curve
  // at every fitted pressure, for the report (none modelled: neither).
  CHECK(r.best_partial_calibration.has_value() == !r.best_partial.empty());
  for (const auto& tc : r.curves) {
    CHECK(tc.has_partial == !r.best_partial.empty());
    CHECK_FALSE(tc.has_after);
  }
  if (r.best_partial_calibration) {
    const auto& ranked = *std::find_if(r.ranking.begin(), r.ranking.end(),
                                       [&](const auto& c) { return c.name == r.best_partial; });
    // Its evidence says what its search lost to failed runs, and only then.
    CHECK((ranked.evidence.find("of its runs failed") != std::string::npos) ==
          (r.best_partial_calibration->failed_runs > 0));
    REQUIRE(ranked.parameters.size() == r.best_partial_calibration->best.size());
    for (std::size_t i = 0; i < ranked.parameters.size(); ++i)
      CHECK(ranked.parameters[i].second == r.best_partial_calibration->best[i]);
  }
  fs::remove_all(root);
}

TEST_CASE("a diagnosis run again on its own database replays the first attempt: same answer, no new run",
          "[diagnosis][dem][resume]") {
  // The first attempt leaves its runs (and the truth point the helper
  // evaluates afterwards) in the database. Taken as stored points from the
  // start, they would send the second attempt's calibrations elsewhere;
  // counted only as the second attempt asks for them again, they replay
  // the first attempt, runs_used included (study/calibration/resumed_runs.hpp).
  const fs::path root = fs::temp_directory_path() / fmt::format("triaxcal-diagnose-again-{}", ::getpid());
  fs::remove_all(root);
  const auto first = diagnose_concealed("none", root);
  const auto runs_in_db = [&] {
    auto db = results_db::ResultsDb::open((root / "runs.db").string());
    return db.query("SELECT key FROM runs").rows.size();
  };
  const std::size_t runs_after_first = runs_in_db();
  const auto again = diagnose_concealed("none", root);
  CHECK(runs_in_db() == runs_after_first);
  CHECK(again.result.missing_physics == first.result.missing_physics);
  CHECK(again.result.rmse_before == first.result.rmse_before);
  CHECK(again.result.runs_used == first.result.runs_used);
  CHECK(diagnosis::diagnosis_json(again.result) == diagnosis::diagnosis_json(first.result));
  fs::remove_all(root);
}
