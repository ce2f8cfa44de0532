// The logs `mpo verify` runs on: the simulator's two field tests ("uav", test 1, and
// "ground", test 2), its edge scenarios, BROAD .hdf5 trials and user CSV files
// (model/log/FORMAT.md). Scenarios are simulated at the rate of the configuration that
// runs them; a file runs with the configurations at its own rate.
#pragma once

#include <string>
#include <vector>

#include "backtoback/verify_result.hpp"
#include "model/log/log.hpp"

namespace mpo::verify {

enum class LogKind { scenario, edge, broad, csv };
const char* to_string(LogKind kind);

// What a --log argument names; throws std::runtime_error naming the argument when it is
// neither an existing .csv / .hdf5 file nor a scenario name (and lists the names).
LogKind classify_log(const std::string& spec);

// The default logs for a configuration: BROAD configurations (*_broad, and issue 6's tuned
// *_broad_best) run on every trial
// in broad_dir (sorted; none when the folder is missing); calibrated ones (*_calibrated) on
// the logs of the sensor they were calibrated for (ground, ground_tumble); the others on
// both field tests and every edge scenario.
std::vector<std::string> default_logs_for(const std::string& configuration, const std::string& broad_dir);

// The BROAD trials in `dir`, sorted; empty when the folder does not exist.
std::vector<std::string> broad_trials_in(const std::string& dir);

struct LoadedLog {
  std::string spec;  // as requested: a path or a scenario name
  LogInfo info;
  Log log;
};

// Loads or simulates `spec` (scenarios at sample_rate_hz, seed 1); with max_seconds > 0
// keeps only the first max_seconds of it (the sanitizer build's shortened logs). The
// LogInfo's SHA-256 is the file's, or for a scenario that of its samples' bytes.
LoadedLog load_log(const std::string& spec, double sample_rate_hz, double max_seconds);

// True when a configuration at `rate_hz` can run `log` (the same sample period, 0.1 %).
bool rate_matches(const Log& log, double rate_hz);

}  // namespace mpo::verify
