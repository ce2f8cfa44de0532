// mpo generate: configuration(s) to C++03 fixed-point sources (issue 3).
#include <filesystem>
#include <iostream>

#include "codegen/config/generator_config.hpp"
#include "codegen/generate/generator.hpp"
#include "commands.hpp"
#include "generator_inputs.hpp"

namespace mpo::cli {

namespace {

struct GenerateArgs {
  std::string config;
  std::string out = MPO_SOURCE_DIR "/generated";
  bool all = false;
};

// Generates one configuration completely in memory, then writes it.
void generate_one(const std::string& path, const std::string& out) {
  const EstimatorConfig config = codegen::load_generator_config(path);
  const auto files = codegen::generate_configuration(config, project_generator_inputs());
  codegen::write_generated(files, out);
  std::cout << "generated " << config.name << " into " << out << "/" << config.name << "\n";
}

void execute(const GenerateArgs& args) {
  if (args.all == !args.config.empty()) throw std::runtime_error("give exactly one of --config FILE and --all");
  if (!args.all) return generate_one(args.config, args.out);
  int failures = 0;
  for (const std::string& path : codegen::generator_config_files(MPO_SOURCE_DIR "/codegen/configs")) {
    try {
      generate_one(path, args.out);
    } catch (const std::exception& e) {
      std::cerr << "mpo: error: " << path << ": " << e.what() << "\n";
      ++failures;
    }
  }
  if (failures) throw std::runtime_error(std::to_string(failures) + " configuration(s) not generated (see above)");
}

}  // namespace

void add_generate_command(CLI::App& app) {
  auto args = std::make_shared<GenerateArgs>();
  CLI::App* cmd = app.add_subcommand("generate", "generate fixed-point C++03 for a configuration, or all of codegen/configs");
  cmd->add_option("--config", args->config, "configuration TOML")->check(CLI::ExistingFile);
  cmd->add_flag("--all", args->all, "regenerate every configuration of codegen/configs/");
  cmd->add_option("--out", args->out, "output folder (default: the project's generated/)");
  cmd->callback([args] { execute(*args); });
}

}  // namespace mpo::cli
