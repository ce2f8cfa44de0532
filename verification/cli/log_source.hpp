// Where `mpo` gets a log: a CSV file, a BROAD .hdf5 trial, or a simulator scenario name.
#pragma once

#include <string>
#include <vector>

#include "model/log/csv_log.hpp"
#include "model/log/log.hpp"

namespace mpo::cli {

struct LogRequest {
  std::string spec;              // path, or a scenario name (see `mpo simulate --help`)
  double sample_rate_hz = 50.0;  // for scenarios
  uint64_t seed = 1;             // for scenarios
  CsvReadOptions csv;
};

// Throws std::runtime_error (or LogError) with a message naming the file.
Log load_log(const LogRequest& request);
bool is_broad_path(const std::string& path);
// The .hdf5 trials of a folder, sorted by name; std::runtime_error naming the folder when
// it is not one or holds none.
std::vector<std::string> broad_trial_paths(const std::string& dir);

}  // namespace mpo::cli
