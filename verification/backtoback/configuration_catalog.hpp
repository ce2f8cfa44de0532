// The configurations `mpo verify` can run: those compiled into this build (generated/,
// linked as mpo_generated), each with its TOML from codegen/configs/, and any other
// generator TOML, whose code is generated, compiled and loaded at run time
// (external_configuration.hpp); each with its step graph and Q formats (the bit-true
// model's input), its generated code and what the report says about it.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "backtoback/external_configuration.hpp"
#include "backtoback/generated_steps.hpp"
#include "backtoback/verify_result.hpp"
#include "codegen/qformat/step_formats.hpp"
#include "codegen/step/step_graph.hpp"
#include "model/config/config.hpp"

namespace mpo::verify {

struct PreparedConfiguration {
  EstimatorConfig config;
  ir::StepGraph step;
  ir::StepFormats formats;
  ConfigurationInfo info;
  // The generated code: every call gives a GeneratedStep with a State of its own (one per
  // worker thread), from generated/ compiled in or from an external configuration's object.
  std::function<GeneratedStep()> make_generated;
};

// One --config argument, resolved.
struct ConfigurationRequest {
  std::string name;
  std::string toml;         // the file to load: codegen/configs/<name>.toml for a name, else the argument
  std::string config_hash;  // codegen::config_content_hash of it
  bool compiled_in = true;  // false: generated, compiled and loaded at run time
};

struct CatalogPaths {
  std::string configs_dir;    // codegen/configs
  std::string generated_dir;  // generated/ (its headers carry the configuration hash)
  std::string cycle_table;    // codegen/cost/c28x_cycles.toml
  std::string profiles_dir;   // codegen/profiles: <name>.csv when a node needs a profiled bound
  std::string mathfn_dir;     // codegen/mathfn/data: the sin/cos/atan tables
};

// The paths of a source tree.
CatalogPaths catalog_paths(const std::string& source_dir);

// codegen/configs/<name>.toml of that tree.
std::string config_path(const CatalogPaths& paths, const std::string& name);

// The names compiled into this build, in generated/ order.
std::vector<std::string> compiled_configuration_names();

// Resolves --config arguments (a compiled-in name, or any generator TOML); empty
// `requested` means every compiled-in configuration. A TOML is compiled in when its name is
// and it hashes to what generated/<name> was generated from; otherwise it is external.
// Throws std::runtime_error naming the argument when it is neither a compiled-in name nor
// an existing TOML, when the TOML cannot be loaded, and when two arguments name the same
// configuration with different contents (one run reports each name once).
std::vector<ConfigurationRequest> resolve_configurations(const std::vector<std::string>& requested, const CatalogPaths& paths);

// Loads request.toml, builds the step graph and formats exactly as the generator chooses
// them, makes the generated code (compiling an external configuration with `external`) and
// fills the ConfigurationInfo. Not thread safe (GiNaC): prepare every configuration before
// running in parallel.
std::unique_ptr<PreparedConfiguration> prepare_configuration(const ConfigurationRequest& request, const CatalogPaths& paths,
                                                             const ExternalBuildOptions& external);

// The compiled-in configuration of that name, from codegen/configs/<name>.toml.
std::unique_ptr<PreparedConfiguration> prepare_configuration(const std::string& name, const CatalogPaths& paths);

// Tuned, BROAD and calibrated configurations (*_tuned, *_broad, *_broad_best, *_calibrated) carry issue 4's floors;
// the paper's presets do not.
bool floors_apply(const std::string& name);

}  // namespace mpo::verify
