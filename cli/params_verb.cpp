// `triaxcal params`: the parameter table, for users and docs.
#include <fmt/core.h>

#include "cli/verbs.hpp"
#include "engine/params/parameter_table.hpp"

namespace triaxcal::cli {

void add_params_verb(CLI::App& app) {
  auto* verb = app.add_subcommand(
      "params", "print every declared parameter with unit, default, range and meaning");
  verb->callback([] { fmt::print("{}", engine::parameter_table_markdown()); });
}

}  // namespace triaxcal::cli
