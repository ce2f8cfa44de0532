#include "backtoback/log_catalog.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "fingerprint/sha256.hpp"
#include "model/broad/broad_trial.hpp"
#include "model/log/csv_log.hpp"
#include "model/simulator/edge_scenarios.hpp"
#include "model/simulator/scenario.hpp"

namespace mpo::verify {

namespace {

namespace fs = std::filesystem;

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

bool is_field_scenario(const std::string& spec) {
  const std::vector<std::string> names = scenario_names();
  return std::find(names.begin(), names.end(), spec) != names.end();
}

std::string all_scenario_names() {
  std::string all;
  for (const std::string& n : scenario_names()) all += (all.empty() ? "" : ", ") + n;
  for (const std::string& n : edge_scenario_names()) all += ", " + n;
  return all;
}

// The samples' bytes: what a scenario's fingerprint is taken over (the simulator is
// deterministic and the build has no FMA contraction, so equal bytes mean an equal log).
std::string sample_bytes(const Log& log) {
  std::string bytes;
  const auto put = [&](const double* v, std::size_t n) { bytes.append(reinterpret_cast<const char*>(v), n * sizeof(double)); };
  for (const LogSample& s : log.samples) {
    put(&s.time, 1);
    for (const auto* triad : {&s.gyro, &s.accel, &s.mag})
      if (*triad) put((*triad)->data(), 3);
    if (s.gps) put(&s.gps->speed_mps, 1), put(&s.gps->course_rad, 1);
    if (s.truth) put(s.truth->data(), 4);
  }
  return bytes;
}

std::string description_of(LogKind kind, const std::string& spec) {
  switch (kind) {
    case LogKind::scenario:
      return spec == "uav" ? "paper test 1: fixed-wing UAV flight with wind, GPS at 1 Hz"
                           : (spec == "ground" ? "paper test 2: ground vehicle town drive, GPS at 1 Hz" : "simulator scenario " + spec);
    case LogKind::edge: return edge_scenario_description(spec);
    case LogKind::broad: return "BROAD trial (Laidig et al. 2021, CC BY 4.0), optical ground truth";
    case LogKind::csv: return "user CSV log (model/log/FORMAT.md)";
  }
  return "";
}

Log read_or_simulate(LogKind kind, const std::string& spec, double sample_rate_hz) {
  if (kind == LogKind::edge) return simulate_edge(spec, sample_rate_hz);
  if (kind == LogKind::scenario) {
    ScenarioOptions options;
    options.name = spec;
    options.sample_rate_hz = sample_rate_hz;
    return simulate(options);
  }
  if (kind == LogKind::broad) return read_broad_trial(spec);
  return read_csv_log(spec, CsvReadOptions{});
}

void shorten(Log& log, double max_seconds) {
  if (max_seconds <= 0 || log.samples.empty()) return;
  const double end = log.samples.front().time + max_seconds;
  log.samples.erase(std::find_if(log.samples.begin(), log.samples.end(), [&](const LogSample& s) { return s.time > end; }),
                    log.samples.end());
}

}  // namespace

const char* to_string(LogKind kind) {
  switch (kind) {
    case LogKind::scenario: return "scenario";
    case LogKind::edge: return "edge";
    case LogKind::broad: return "broad";
    case LogKind::csv: return "csv";
  }
  return "?";
}

LogKind classify_log(const std::string& spec) {
  if (is_edge_scenario(spec)) return LogKind::edge;
  if (is_field_scenario(spec) && !fs::exists(spec)) return LogKind::scenario;
  if (ends_with(spec, ".hdf5") || ends_with(spec, ".h5") || ends_with(spec, ".csv")) {
    if (!fs::is_regular_file(spec)) throw std::runtime_error("--log " + spec + ": no such file");
    return ends_with(spec, ".csv") ? LogKind::csv : LogKind::broad;
  }
  throw std::runtime_error("--log " + spec + ": expected a .csv file, a BROAD .hdf5 file or a scenario name (" +
                           all_scenario_names() + ")");
}

std::vector<std::string> broad_trials_in(const std::string& dir) {
  std::vector<std::string> trials;
  if (dir.empty() || !fs::is_directory(dir)) return trials;
  for (const fs::directory_entry& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".hdf5") trials.push_back(e.path().string());
  std::sort(trials.begin(), trials.end());
  return trials;
}

std::vector<std::string> default_logs_for(const std::string& configuration, const std::string& broad_dir) {
  if (ends_with(configuration, "_broad") || ends_with(configuration, "_broad_best")) return broad_trials_in(broad_dir);
  // A calibration belongs to one sensor: the car's (README.md, "Magnetometer calibration").
  // The edge scenarios simulate a sensor without iron, which its constants would distort;
  // its uncalibrated twin runs them.
  if (ends_with(configuration, "_calibrated")) return {"ground", "ground_tumble"};
  std::vector<std::string> logs = {"uav", "ground"};
  for (const std::string& e : edge_scenario_names()) logs.push_back(e);
  return logs;
}

bool rate_matches(const Log& log, double rate_hz) {
  const double period = 1.0 / rate_hz;
  return std::abs(log.sample_period - period) <= 1e-3 * period;
}

LoadedLog load_log(const std::string& spec, double sample_rate_hz, double max_seconds) {
  const LogKind kind = classify_log(spec);
  LoadedLog l;
  l.log = read_or_simulate(kind, spec, sample_rate_hz);
  shorten(l.log, max_seconds);
  LogInfo& i = l.info;
  i.name = l.log.name;
  i.kind = to_string(kind);
  const bool is_file = kind == LogKind::broad || kind == LogKind::csv;
  i.path = is_file ? spec : "";
  i.size_bytes = is_file ? fs::file_size(spec) : 0;
  i.sha256 = is_file ? sha256_file(spec) : sha256_bytes(sample_bytes(l.log));
  i.samples = l.log.samples.size();
  i.sample_rate_hz = l.log.sample_period > 0 ? 1.0 / l.log.sample_period : 0.0;
  i.duration_s = static_cast<double>(i.samples) * l.log.sample_period;
  i.has_truth = l.log.has_truth();
  i.has_movement = l.log.has_movement();
  i.description = description_of(kind, spec);
  return l;
}

}  // namespace mpo::verify
