// The mpo executable: one CLI with subcommands in the style of git (README.md "Command line").
#include <exception>
#include <iostream>

#include "commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"mpo: Laguerre model predictive observer and EKF for AHRS: reference, generator, verification"};
  app.require_subcommand(0, 1);  // an unknown word is then reported as such by CLI11
  mpo::cli::add_simulate_command(app);
  mpo::cli::add_run_command(app);
  mpo::cli::add_tables_command(app);
  mpo::cli::add_presets_command(app);
  mpo::cli::add_broad_command(app);
  mpo::cli::add_generate_command(app);
  mpo::cli::add_design_math_command(app);
  mpo::cli::add_cost_command(app);
  mpo::cli::add_profile_command(app);
  mpo::cli::add_nmea_command(app);
  mpo::cli::add_tune_command(app);
  mpo::cli::add_calibrate_command(app);
#ifdef MPO_HAVE_GENERATED
  mpo::cli::add_verify_command(app);
  mpo::cli::add_firmware_run_command(app);
  mpo::cli::add_telemetry_command(app);
#endif
  try {
    app.parse(argc, argv);
    if (app.get_subcommands().empty()) {
      std::cerr << app.help() << "mpo: error: a subcommand is required\n";
      return 1;
    }
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::cerr << "mpo: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
