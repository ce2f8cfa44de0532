// A configuration that is not compiled into mpo (issue 17): its code generated exactly as
// `mpo generate` writes it, compiled with the project's flags into a shared object beside
// plugin/step_plugin_entry.cpp, cached by content, and loaded as a GeneratedStep so that
// `mpo verify` runs it back to back like any compiled-in one.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "backtoback/generated_steps.hpp"
#include "backtoback/plugin_toolchain.hpp"
#include "codegen/generate/generator.hpp"
#include "model/config/config.hpp"

namespace mpo::verify {

struct ExternalBuildOptions {
  codegen::GeneratorInputs generator;  // exactly as `mpo generate` builds them
  std::string source_dir;              // the source tree: the entry source and its headers
  std::string cache_dir;               // "": default_plugin_cache_dir()
  std::function<void(const std::string&)> note;  // one line per configuration: compiled or reused
};

// $MPO_CACHE_DIR, else $XDG_CACHE_HOME/mpo, else $HOME/.cache/mpo, else a folder of the build tree.
std::string default_plugin_cache_dir();

struct CompiledObject {
  std::string path;     // <cache>/<name>-<key>.so
  bool reused = false;  // found in the cache
  double seconds = 0;   // compiling and linking
};

// The files of generate_configuration compiled into a shared object in cache_dir, unless
// one of the same key (every file's path and bytes, the entry's sources, the compiler, its
// version and the flags) is there already. The object is linked to a temporary name and
// renamed, so a failed or concurrent build never leaves a partial one. Throws naming the
// configuration and the file with the compiler's first lines when a compile fails.
CompiledObject compile_generated(const std::string& name, const std::vector<codegen::GeneratedFile>& files,
                                 const PluginToolchain& toolchain, const std::string& source_dir, const std::string& cache_dir);

// Generates (throwing naming `toml` when the generator refuses), compiles or reuses, loads;
// each call of the factory gives a GeneratedStep with its own State.
std::function<GeneratedStep()> external_step_factory(const EstimatorConfig& config, const std::string& toml,
                                                     const ExternalBuildOptions& options);

}  // namespace mpo::verify
