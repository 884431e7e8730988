// `triaxcal responses RECORDING.csv`: the macroscopic responses of a
// recording (docs/design.md sections 5 and 6), computed by the same function as
// a simulation's responses.json.
#include <cmath>
#include <fmt/core.h>
#include <nlohmann/json.hpp>
#include <string>

#include "cli/verbs.hpp"
#include "engine/measure/recording.hpp"
#include "engine/measure/responses.hpp"
#include "study/json_number.hpp"

namespace triaxcal::cli {
namespace {

struct ResponsesOptions {
  std::string recording;
  std::string format = "table";
};

void print_responses(const ResponsesOptions& opt) {
  const auto recording = engine::read_recording(opt.recording);
  const auto values = engine::named_values(engine::compute_responses(recording.curve));
  if (opt.format == "json") {
    nlohmann::ordered_json out = nlohmann::ordered_json::object();
    // JSON has no NaN: a response the curve cannot give is null.
    for (const auto& [name, value] : values)
      out[name] = study::number_or_null<nlohmann::ordered_json>(value);
    fmt::print("{}\n", out.dump(2));
  } else {
    for (const auto& [name, value] : values) fmt::print("{:<26} {:.6g}\n", name, value);
  }
}

}  // namespace

void add_responses_verb(CLI::App& app) {
  auto opt = std::make_shared<ResponsesOptions>();
  auto* verb = app.add_subcommand("responses", "print the macroscopic responses of a recording (CSV)");
  verb->add_option("recording", opt->recording, "recording file (docs/design.md section 6)")
      ->required()
      ->check(CLI::ExistingFile);
  verb->add_option("--format", opt->format, "table (one `name value` row each) or json")
      ->check(CLI::IsMember({"table", "json"}));
  verb->callback([opt] { print_responses(*opt); });
}

}  // namespace triaxcal::cli
