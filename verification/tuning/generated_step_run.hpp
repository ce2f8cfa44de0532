// The generated step's estimates on a log, for `mpo tune --on generated` (issue 6): the
// bit-true model of the configuration built exactly as `mpo generate` builds it, which the
// generated code equals word for word (`mpo verify` checks that on every run). So the
// tuning and its cross-validation can be scored on the fixed point the target runs.
#pragma once

#include <memory>
#include <string>

#include "codegen/mathfn/quantize.hpp"
#include "codegen/qformat/step_formats.hpp"
#include "codegen/runtime/mpo_step_ops.hpp"
#include "codegen/step/step_graph.hpp"
#include "model/estimators/run_estimator.hpp"

namespace mpo::tuning {

// The sin, cos and atan tables of codegen/mathfn/data, with their storage.
class MathTables {
 public:
  explicit MathTables(const std::string& mathfn_dir);
  MathTables(const MathTables&) = delete;  // tables_ points into coefficients_
  MathTables& operator=(const MathTables&) = delete;
  const mpo_step::math_tables& tables() const { return tables_; }

 private:
  mathfn::QuantizedCoefficients coefficients_;
  mpo_step::math_tables tables_;
};

class GeneratedStepRun {
 public:
  // Builds the step graph and its Q formats (GiNaC: from one thread at a time). A
  // configuration whose formats need profiled bounds (codegen/profiles/) is refused with a
  // std::runtime_error naming it: a tuned configuration has no profile of its own.
  GeneratedStepRun(const EstimatorConfig& config, const MathTables& tables);
  // Safe to call from several threads: each call steps its own bit-true estimator.
  EstimateSeries run(const QuantizedLog& log) const;

 private:
  EstimatorConfig config_;
  ir::StepGraph step_;
  ir::StepFormats formats_;
  const MathTables& tables_;
};

}  // namespace mpo::tuning
