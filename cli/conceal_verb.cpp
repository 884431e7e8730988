// `triaxcal conceal SPEC.toml --effect NAME --out DIR`: synthetic
// laboratory recordings with one piece of missing physics switched on and
// not said (study/diagnosis/conceal.hpp), to benchmark `triaxcal diagnose`
// on a case whose answer is known. Writes DIR/cid_<p>kPa.csv atomically,
// only once every run has finished, and with --truth a JSON file naming
// the effect and its values.
#include <filesystem>
#include <fmt/core.h>
#include <fstream>
#include <sstream>

#include "cli/exit_status.hpp"
#include "cli/interrupt.hpp"
#include "cli/verbs.hpp"
#include "reports/report.hpp"
#include "engine/core/errors.hpp"
#include "engine/measure/recording.hpp"
#include "engine/protocol/triaxial_test.hpp"
#include "study/design.hpp"
#include "study/diagnosis/catalog.hpp"
#include "study/diagnosis/conceal.hpp"
#include "study/spec_file.hpp"

namespace triaxcal::cli {
namespace {

struct ConcealArgs {
  std::string spec;
  std::string out;
  std::string truth;
  study::diagnosis::ConcealOptions options;
};

// A spec file, or a design file's base spec (a design has a [study] table).
engine::TriaxialSpec read_base(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw engine::InputError(path + ": cannot open");
  std::stringstream text;
  text << in.rdbuf();
  const toml::table root = study::parse_toml_text(text.str(), path);
  if (root.contains("study")) return study::read_design_file(path).base;
  return study::read_spec_file(path);
}


void conceal(const ConcealArgs& a) {
  const engine::TriaxialSpec base = read_base(a.spec);
  // Check the effect before any run, so a typo costs nothing.
  if (a.options.effect != "none" && !study::diagnosis::find_candidate(a.options.effect))
    throw engine::InputError(fmt::format("--effect {}: unknown effect; choose none or one of: {}", a.options.effect,
                                         study::diagnosis::candidate_names()));
  const std::string truth = a.truth.empty() ? "" : study::diagnosis::truth_json(base, a.options);
  install_interrupt_handler();
  std::vector<study::diagnosis::ConcealedRecording> recordings;
  try {
    recordings = study::diagnosis::make_concealed_recordings(
        base, a.options, [] { return interrupted(); },
        [](const std::string& line) { fmt::print(stderr, "triaxcal: conceal: {}\n", line); });
  } catch (const engine::RunCancelled&) {
    throw ExitWith(interrupted_exit_status(), "interrupted: nothing written to " + a.out);
  } catch (const engine::SimulationError& e) {
    throw ExitWith(kExitRunFailed, std::string("simulation failed: ") + e.what());
  }
  stop_if_interrupted("interrupted: nothing written to " + a.out);
  const std::filesystem::path dir(a.out);
  std::filesystem::create_directories(dir);
  for (const auto& r : recordings) {
    engine::write_recording((dir / r.file_name).string(), r.recording);
    fmt::print("wrote {}\n", (dir / r.file_name).string());
  }
  if (!a.truth.empty()) {
    const std::filesystem::path truth_path(a.truth);
    if (truth_path.has_parent_path()) std::filesystem::create_directories(truth_path.parent_path());
    reports::write_file_atomic(std::filesystem::path(truth_path).string(), truth);
    fmt::print("wrote {}\n", a.truth);
  }
}

}  // namespace

void add_conceal_verb(CLI::App& app) {
  auto args = std::make_shared<ConcealArgs>();
  auto* verb = app.add_subcommand(
      "conceal", "synthetic recordings with one effect of the diagnosis catalog switched on and not said");
  verb->add_option("spec", args->spec, "spec file, or a design file (its base spec)")
      ->required()
      ->check(CLI::ExistingFile);
  verb->add_option("--effect", args->options.effect,
                   "the effect to switch on: none or " + study::diagnosis::candidate_names())
      ->required();
  verb->add_option("--out", args->out, "output folder for cid_<p>kPa.csv")->required();
  verb->add_option("--pressures", args->options.pressures_kPa, "confining pressures [kPa], comma separated")
      ->delimiter(',')
      ->capture_default_str();
  verb->add_option("--seed", args->options.seed, "packing seed (another than the diagnosis')")->capture_default_str();
  verb->add_option("--particles", args->options.particle_count,
                   "particle count (default: the spec's x 1.25)")
      ->check(CLI::NonNegativeNumber);
  verb->add_option("--noise-seed", args->options.noise_seed, "seed of the measurement noise")->capture_default_str();
  verb->add_option("--rows", args->options.rows, "rows per recording")->check(CLI::Range(3, 1000000))->capture_default_str();
  verb->add_option("--value-scale", args->options.value_scale, "multiplies the effect's hidden values")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  verb->add_option("--truth", args->truth, "also write this JSON file naming the effect and its values");
  verb->callback([args] { conceal(*args); });
}

}  // namespace triaxcal::cli
