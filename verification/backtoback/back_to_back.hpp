// One configuration on one log (issue 4, DESIGN.md 8): the double reference (model/), the
// bit-true model and the generated code built for the host, stepped side by side on the
// same quantized integer inputs. The generated code is compared with the bit-true model
// word for word at every sample; the bit-true model with the reference per angle.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "backtoback/configuration_catalog.hpp"
#include "backtoback/generated_steps.hpp"
#include "backtoback/verify_result.hpp"
#include "codegen/runtime/mpo_step_ops.hpp"
#include "model/log/log.hpp"
#include "model/log/quantize.hpp"

namespace mpo::verify {

// What the run needs besides the configuration and the generated code.
struct RunInputs {
  const Log* log = nullptr;               // truth and times (edge expectations read it)
  const QuantizedLog* quantized = nullptr;  // the log at the configuration's sensor
  std::string log_kind;                   // LogInfo::kind
  std::string scenario;                   // the edge scenario's name, when log_kind is "edge"
  const mpo_step::math_tables* tables = nullptr;
  bool expectations = true;               // evaluate the edge scenario's expectations
  std::size_t series_points = 2000;       // decimation of the figures' series
  // Called every few thousand samples with the samples done (progress display).
  std::function<void(std::size_t)> progress;
};

RunResult run_back_to_back(const PreparedConfiguration& configuration, const GeneratedStep& generated, const RunInputs& inputs);

}  // namespace mpo::verify
