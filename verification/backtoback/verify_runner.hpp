// `mpo verify`'s work (issue 4): every requested configuration on every log it can run,
// three implementations side by side, in parallel over (configuration, log) pairs.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "backtoback/configuration_catalog.hpp"
#include "backtoback/verify_result.hpp"

namespace mpo::verify {

struct VerifyOptions {
  std::vector<std::string> configurations;  // names or any generator TOML files; empty: every compiled-in one
  std::vector<std::string> logs;            // specs; empty: each configuration's default logs
  std::string source_dir;                   // the source tree (codegen/configs, generated/)
  std::string broad_dir;                    // BROAD trials for the default logs
  double max_seconds = 0;                   // > 0: shortened logs (the sanitizer build)
  int jobs = 0;                             // worker threads; 0: the machine's cores
  ExternalBuildOptions external;            // for TOMLs not compiled in (source_dir "": the one above)
};

// What the progress display is told as pairs finish and samples go by.
struct Progress {
  std::size_t pairs_done = 0, pairs_total = 0;
  std::size_t samples_done = 0, samples_total = 0;
  std::string current;                      // "mpo_quat_uav on uav"
  double elapsed_s = 0;
};

// Throws std::runtime_error (naming the configuration or log) for a bad request. The
// runs come back in configuration order, then log order, whatever the thread timing.
VerifyRun run_verify(const VerifyOptions& options, const std::function<void(const Progress&)>& progress = {});

}  // namespace mpo::verify
