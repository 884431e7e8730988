// triaxcal: one executable, one verb per job (DESIGN.md section 8).
// Every error reaches the user as one line on stderr and a non-zero exit.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <fmt/core.h>

#include "cli/exit_status.hpp"
#include "cli/verbs.hpp"
#include "engine/core/errors.hpp"
#include "engine/version.hpp"

int main(int argc, char** argv) {
  CLI::App app{"triaxcal: calibrate DEM models of sand on drained triaxial tests"};
  app.require_subcommand(1);
  app.set_version_flag("--version", triaxcal::engine::kEngineVersion);

  triaxcal::cli::add_params_verb(app);
  triaxcal::cli::add_responses_verb(app);
  triaxcal::cli::add_simulate_verb(app);
  triaxcal::cli::add_run_verb(app);
  triaxcal::cli::add_query_verb(app);
  triaxcal::cli::add_analyze_verb(app);
  triaxcal::cli::add_report_verb(app);
  triaxcal::cli::add_conceal_verb(app);
  triaxcal::cli::add_calibrate_verb(app);
  triaxcal::cli::add_diagnose_verb(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const triaxcal::cli::ExitWith& e) {
    std::fprintf(stderr, "triaxcal: %s\n", e.what());
    return e.code();
  } catch (const triaxcal::engine::InputError& e) {
    std::fprintf(stderr, "triaxcal: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "triaxcal: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
