// mpo broad: BROAD's total, heading and inclination RMSE (DESIGN.md 8) of the four
// reference estimators on every trial of a folder, one tuning for all trials.
#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <iostream>

#include "commands.hpp"
#include "log_source.hpp"
#include "experiments/reference_experiment.hpp"
#include "model/broad/broad_trial.hpp"
#include "model/io/atomic_file.hpp"
#include "result_format.hpp"

namespace mpo::cli {

namespace {

struct BroadArgs {
  std::string dir;
  std::string preset = "broad_tuned";
  std::string config_path;  // one configuration as written, instead of the preset's four
  std::string json_path;
};

// The configurations of the table: the preset's four estimators, or one file as written.
std::vector<EstimatorConfig> table_configs(const BroadArgs& args) {
  if (!args.config_path.empty()) return {load_config(args.config_path)};
  std::vector<EstimatorConfig> configs;
  for (const EstimatorKind kind : {EstimatorKind::mpo, EstimatorKind::ekf})
    for (const Form form : {Form::quat, Form::euler}) {
      EstimatorConfig config = load_preset(args.preset);
      config.kind = kind;
      config.form = form;
      configs.push_back(config);
    }
  return configs;
}

void execute(const BroadArgs& args) {
  const std::vector<EstimatorConfig> configs = table_configs(args);
  std::cout << "BROAD RMSE in deg (total / heading / inclination), "
            << (args.config_path.empty() ? "preset " + args.preset : args.config_path) << "\n";
  std::cout << std::left << std::setw(48) << "trial";
  for (const EstimatorConfig& config : configs) std::cout << std::setw(22) << estimator_label(config);
  std::cout << "\n";
  nlohmann::json all;
  for (const std::string& path : broad_trial_paths(args.dir)) {
    const Log log = read_broad_trial(path);
    std::cout << std::left << std::setw(48) << log.name << std::right << std::fixed << std::setprecision(2);
    for (const EstimatorConfig& config : configs) {
      const ReferenceResult r = run_reference(config, log);
      std::ostringstream cell;
      cell << std::fixed << std::setprecision(2) << r.broad->total_rmse_deg << " / " << r.broad->heading_rmse_deg << " / "
           << r.broad->inclination_rmse_deg;
      std::cout << std::left << std::setw(22) << cell.str();
      all[log.name][estimator_label(config)] = to_json(*r.broad);
    }
    std::cout << "\n";
  }
  if (!args.json_path.empty())
    write_file_atomically(args.json_path, [&](std::ostream& o) { o << all.dump(2) << "\n"; });
}

}  // namespace

void add_broad_command(CLI::App& app) {
  auto args = std::make_shared<BroadArgs>();
  CLI::App* cmd = app.add_subcommand("broad", "BROAD RMSE of the four reference estimators on every trial of a folder");
  cmd->add_option("--dir", args->dir, "folder of BROAD .hdf5 trials")->required();
  cmd->add_option("--preset", args->preset, "preset (one tuning for all trials)")->capture_default_str();
  cmd->add_option("--config", args->config_path, "one configuration file, run as written (instead of --preset)");
  cmd->add_option("--json", args->json_path, "also write the numbers as JSON");
  cmd->callback([args] { execute(*args); });
}

}  // namespace mpo::cli
