#include "tuning/generated_step_run.hpp"

#include <stdexcept>

#include "codegen/bittrue/bit_true_estimator.hpp"
#include "codegen/bittrue/fixed_attitude.hpp"
#include "codegen/config/generator_config.hpp"
#include "codegen/mathfn/math_data.hpp"

namespace mpo::tuning {

MathTables::MathTables(const std::string& mathfn_dir)
    : coefficients_(mathfn::quantize(mathfn::load_math_function_data(mathfn_dir))),
      tables_{coefficients_.sin.table(), coefficients_.cos.table(), coefficients_.atan.table()} {}

GeneratedStepRun::GeneratedStepRun(const EstimatorConfig& config, const MathTables& tables)
    : config_(config), step_(ir::build_step_graph(config)), tables_(tables) {
  try {
    formats_ = ir::choose_step_formats(step_, codegen::fixed_point_options(config_));
  } catch (const std::exception& e) {
    throw std::runtime_error("configuration '" + config_.name + "': its generated step cannot be scored (" +
                             e.what() + "); tune it on the double reference");
  }
}

EstimateSeries GeneratedStepRun::run(const QuantizedLog& log) const {
  if (log.inputs.empty()) throw std::invalid_argument("log '" + log.name + "' has no samples");
  EstimateSeries out;
  ir::BitTrueEstimator model(step_, formats_, &tables_.tables());
  model.init(log.inputs.front());
  out.attitude.reserve(log.inputs.size());
  for (const SensorCounts& counts : log.inputs) {
    model.step(counts);
    out.attitude.push_back(ir::fixed_attitude(step_, formats_, config_.form, model.state_words()).q);
  }
  return out;
}

}  // namespace mpo::tuning
