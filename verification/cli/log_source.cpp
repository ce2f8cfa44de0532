#include "log_source.hpp"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "model/broad/broad_trial.hpp"
#include "model/simulator/scenario.hpp"

namespace mpo::cli {

namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

bool is_broad_path(const std::string& path) { return ends_with(path, ".hdf5") || ends_with(path, ".h5"); }

std::vector<std::string> broad_trial_paths(const std::string& dir) {
  if (!std::filesystem::is_directory(dir)) throw std::runtime_error(dir + ": not a folder of BROAD .hdf5 trials");
  std::vector<std::string> paths;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    if (entry.path().extension() == ".hdf5") paths.push_back(entry.path().string());
  std::sort(paths.begin(), paths.end());
  if (paths.empty()) throw std::runtime_error(dir + ": no .hdf5 files");
  return paths;
}

Log load_log(const LogRequest& request) {
  const std::vector<std::string> scenarios = scenario_names();
  const bool is_scenario = std::find(scenarios.begin(), scenarios.end(), request.spec) != scenarios.end();
  if (is_scenario && !std::filesystem::exists(request.spec)) {
    ScenarioOptions options;
    options.name = request.spec;
    options.sample_rate_hz = request.sample_rate_hz;
    options.seed = request.seed;
    return simulate(options);
  }
  if (is_broad_path(request.spec)) return read_broad_trial(request.spec);
  if (ends_with(request.spec, ".csv")) return read_csv_log(request.spec, request.csv);
  std::string names;
  for (const auto& n : scenarios) names += (names.empty() ? "" : ", ") + n;
  throw std::runtime_error("log '" + request.spec + "': expected a .csv file, a BROAD .hdf5 file or a scenario name (" +
                           names + ")");
}

}  // namespace mpo::cli
