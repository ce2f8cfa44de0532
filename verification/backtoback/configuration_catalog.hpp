// The configurations `mpo verify` can run: those compiled into this build (generated/,
// linked as mpo_generated), each with its TOML from codegen/configs/, its step graph and Q
// formats (the bit-true model's input) and what the report says about it.
#pragma once

#include <memory>
#include <string>
#include <vector>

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

// Resolves --config arguments (a compiled-in name, or a TOML path whose configuration is
// compiled in) to names; empty `requested` means all. Throws std::runtime_error naming the
// argument when it is not compiled in (saying how to add it) or when the TOML differs from
// what generated/ was generated from (saying how to regenerate).
std::vector<std::string> resolve_configurations(const std::vector<std::string>& requested, const CatalogPaths& paths);

// Loads, builds the step graph and formats, and fills the ConfigurationInfo. Not thread
// safe (GiNaC): prepare every configuration before running in parallel.
std::unique_ptr<PreparedConfiguration> prepare_configuration(const std::string& name, const CatalogPaths& paths);

// Tuned, BROAD and calibrated configurations (*_tuned, *_broad, *_broad_best, *_calibrated) carry issue 4's floors;
// the paper's presets do not.
bool floors_apply(const std::string& name);

}  // namespace mpo::verify
