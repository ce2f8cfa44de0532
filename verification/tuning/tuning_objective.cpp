#include "tuning/tuning_objective.hpp"

#include <cmath>
#include <exception>
#include <stdexcept>
#include <thread>

#include "model/estimators/run_estimator.hpp"
#include "model/metrics/error_metrics.hpp"

namespace mpo::tuning {

namespace {

constexpr double kDiverged = 180.0;  // deg: the worst an attitude error can be

double mean_of(double a, double b, double c) { return (a + b + c) / 3.0; }

}  // namespace

Metric parse_metric(const std::string& name) {
  if (name == "total") return Metric::total;
  if (name == "heading") return Metric::heading;
  if (name == "inclination") return Metric::inclination;
  if (name == "sd") return Metric::sd;
  if (name == "mean") return Metric::mean;
  throw std::invalid_argument("unknown metric '" + name + "' (expected total, heading, inclination, sd or mean)");
}

const char* to_string(Metric metric) {
  switch (metric) {
    case Metric::total: return "total";
    case Metric::heading: return "heading";
    case Metric::inclination: return "inclination";
    case Metric::sd: return "sd";
    case Metric::mean: return "mean";
  }
  return "total";
}

Subject parse_subject(const std::string& name) {
  if (name == "reference") return Subject::reference;
  if (name == "generated") return Subject::generated;
  throw std::invalid_argument("unknown subject '" + name + "' (expected reference or generated)");
}

const char* to_string(Subject subject) { return subject == Subject::generated ? "generated" : "reference"; }

TuningObjective::TuningObjective(const std::vector<Log>& logs, const EstimatorConfig& config, Metric metric, int threads)
    : metric_(metric), threads_(std::max(1, threads)) {
  const bool broad = metric == Metric::total || metric == Metric::heading || metric == Metric::inclination;
  for (const Log& log : logs) {
    if (!log.has_truth()) throw std::invalid_argument(log.source + ": the log has no truth to tune against");
    if (broad && !log.has_movement())
      throw std::invalid_argument(log.source + ": the log has no movement flags for the BROAD metric '" +
                                  std::string(to_string(metric)) + "' (use --metric sd or mean)");
    if (std::abs(log.sample_period - config.sample_period()) > 1e-3 * config.sample_period())
      throw std::invalid_argument(log.source + ": sampled at " + std::to_string(1.0 / log.sample_period) +
                                  " Hz, but configuration '" + config.name + "' runs at " +
                                  std::to_string(config.sample_rate_hz) + " Hz");
    logs_.push_back(quantize(log, config.sensor));
  }
  if (logs_.empty()) throw std::invalid_argument("tuning needs at least one log");
}

void TuningObjective::score_generated_step(const std::string& mathfn_dir) {
  tables_ = std::make_shared<const MathTables>(mathfn_dir);
}

EstimateSeries TuningObjective::estimate(const EstimatorConfig& config, const GeneratedStepRun* generated,
                                         const QuantizedLog& log) const {
  return generated ? generated->run(log) : run_estimator(config, log);
}

LogScore TuningObjective::score(const QuantizedLog& log, const EstimateSeries& series) const {
  LogScore s;
  s.log = log.name;
  s.total = s.heading = s.inclination = std::nan("");
  if (!log.moving.empty()) {
    const BroadErrors b = broad_errors(series.attitude, log.truth, log.moving);
    s.total = b.total_rmse_deg;
    s.heading = b.heading_rmse_deg;
    s.inclination = b.inclination_rmse_deg;
  }
  switch (metric_) {
    case Metric::total: s.metric = s.total; break;
    case Metric::heading: s.metric = s.heading; break;
    case Metric::inclination: s.metric = s.inclination; break;
    case Metric::sd:
    case Metric::mean: {
      const PaperErrorTable t = paper_error_table(series.attitude, log.truth);
      s.metric = metric_ == Metric::sd ? mean_of(t.roll.sd_deg, t.pitch.sd_deg, t.heading.sd_deg)
                                       : mean_of(std::abs(t.roll.mean_deg), std::abs(t.pitch.mean_deg),
                                                 std::abs(t.heading.mean_deg));
      break;
    }
  }
  return s;
}

std::vector<LogScore> TuningObjective::scores(const EstimatorConfig& config) const {
  std::vector<LogScore> out(logs_.size());
  // GiNaC is not thread-safe: the step graph is built here, before the threads start.
  std::unique_ptr<const GeneratedStepRun> generated;
  if (tables_) generated = std::make_unique<const GeneratedStepRun>(config, *tables_);
  // The logs are independent runs: split them over the threads, each writing its own slots.
  std::vector<std::thread> workers;
  const size_t n = logs_.size();
  const size_t count = std::min(n, static_cast<size_t>(threads_));
  std::vector<std::exception_ptr> failures(count);
  for (size_t w = 0; w < count; ++w)
    workers.emplace_back([&, w] {
      try {
        for (size_t i = w; i < n; i += count) out[i] = score(logs_[i], estimate(config, generated.get(), logs_[i]));
      } catch (...) {
        failures[w] = std::current_exception();  // rethrown on the caller's thread
      }
    });
  for (std::thread& t : workers) t.join();
  for (const std::exception_ptr& f : failures)
    if (f) std::rethrow_exception(f);
  return out;
}

double TuningObjective::value(const EstimatorConfig& config) const {
  double sum = 0.0;
  for (const LogScore& s : scores(config)) sum += std::isfinite(s.metric) ? s.metric : kDiverged;
  return sum / static_cast<double>(logs_.size());
}

}  // namespace mpo::tuning
