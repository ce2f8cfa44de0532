// What `mpo tune` minimizes (issue 6): a metric of the double reference, or of the
// generated step (its bit-true model, generated_step_run.hpp), on logs with truth, averaged
// over the logs with equal weight (one tuning for all trials). Only the metric reads the
// truth (opt_quat, movement); the estimator sees the sensor counts alone.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "model/config/config.hpp"
#include "model/log/log.hpp"
#include "model/log/quantize.hpp"
#include "tuning/generated_step_run.hpp"

namespace mpo::tuning {

// total: BROAD total RMSE (default); heading, inclination: its parts; sd: the paper's mean
// of the roll, pitch and heading SD; mean: the mean of their absolute mean errors.
enum class Metric { total, heading, inclination, sd, mean };
Metric parse_metric(const std::string& name);  // std::invalid_argument listing the names
const char* to_string(Metric metric);

// What is scored: the double reference (model/), or the generated step.
enum class Subject { reference, generated };
Subject parse_subject(const std::string& name);  // "reference" or "generated"
const char* to_string(Subject subject);

struct LogScore {
  std::string log;
  double total = 0, heading = 0, inclination = 0;  // BROAD RMSE, deg (NaN without movement flags)
  double metric = 0;                               // the chosen metric, deg
};

class TuningObjective {
 public:
  // The logs are quantized once with the configuration's sensor; all must carry truth
  // (and movement flags for the BROAD metrics): std::invalid_argument naming the log otherwise.
  TuningObjective(const std::vector<Log>& logs, const EstimatorConfig& config, Metric metric, int threads);
  // Scores the generated step instead (the sin/cos/atan tables of mathfn_dir): each
  // evaluation builds the configuration's step graph and formats once, then runs the logs.
  void score_generated_step(const std::string& mathfn_dir);
  Subject subject() const { return tables_ ? Subject::generated : Subject::reference; }

  std::vector<LogScore> scores(const EstimatorConfig& config) const;
  // Mean metric over the logs; a diverged run (NaN) counts as 180 deg so the search moves away.
  double value(const EstimatorConfig& config) const;
  Metric metric() const { return metric_; }
  size_t log_count() const { return logs_.size(); }

 private:
  LogScore score(const QuantizedLog& log, const EstimateSeries& series) const;
  EstimateSeries estimate(const EstimatorConfig& config, const GeneratedStepRun* generated, const QuantizedLog& log) const;

  std::vector<QuantizedLog> logs_;
  Metric metric_;
  int threads_;
  std::shared_ptr<const MathTables> tables_;  // set when the generated step is scored
};

}  // namespace mpo::tuning
