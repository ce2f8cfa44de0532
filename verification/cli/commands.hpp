// Each subcommand of `mpo` registers itself on the app; its callback throws on failure and
// main() turns that into a message on stderr and a non-zero exit code.
#pragma once

#include <CLI/CLI.hpp>

namespace mpo::cli {

void add_simulate_command(CLI::App& app);
void add_run_command(CLI::App& app);
void add_tables_command(CLI::App& app);
void add_presets_command(CLI::App& app);
void add_broad_command(CLI::App& app);
void add_generate_command(CLI::App& app);
void add_design_math_command(CLI::App& app);
void add_cost_command(CLI::App& app);
void add_profile_command(CLI::App& app);
void add_nmea_command(CLI::App& app);
void add_tune_command(CLI::App& app);
void add_calibrate_command(CLI::App& app);
#ifdef MPO_HAVE_GENERATED
void add_verify_command(CLI::App& app);  // needs the generated code compiled in
void add_firmware_run_command(CLI::App& app);
void add_telemetry_command(CLI::App& app);  // the telemetry library comes with the generated code
#endif

}  // namespace mpo::cli
