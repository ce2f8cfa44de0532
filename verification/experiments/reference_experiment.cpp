#include "experiments/reference_experiment.hpp"

#include <chrono>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "model/log/quantize.hpp"

namespace mpo {

namespace {

std::string format_hz(double hz) {
  std::ostringstream s;
  s << std::setprecision(6) << hz << " Hz";
  return s.str();
}

}  // namespace

std::string estimator_label(const EstimatorConfig& config) {
  const std::string label = std::string(to_string(config.kind)) + "_" + to_string(config.form);
  return config.model == ObservationModel::vector ? label + "_vector" : label;
}

ReferenceResult run_reference(const EstimatorConfig& config, const Log& log, const RunOptions& options) {
  const double period = config.sample_period();
  if (std::abs(log.sample_period - period) > 1e-3 * period)
    throw std::runtime_error(log.source + ": the log is sampled at " + format_hz(1.0 / log.sample_period) +
                             " but configuration '" + config.name + "' runs at " + format_hz(config.sample_rate_hz) +
                             " (resample the log or use a configuration at its rate)");
  ReferenceResult result;
  result.log_name = log.name;
  result.config = config;
  result.quantized = quantize(log, config.sensor);
  const auto start = std::chrono::steady_clock::now();
  result.series = run_estimator(config, result.quantized, options);
  result.run_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (log.has_truth()) {
    result.paper = paper_error_table(result.series.attitude, result.quantized.truth);
    if (log.has_movement()) result.broad = broad_errors(result.series.attitude, result.quantized.truth, result.quantized.moving);
  }
  return result;
}

}  // namespace mpo
