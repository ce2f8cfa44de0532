// Both functions of a configuration in the bit-true model: init (alignment, every state
// word set, the counters cleared) and step, on one sample's integer inputs at a time. This
// is what the generated init and step must equal word for word.
#pragma once

#include <cstdint>
#include <vector>

#include "codegen/bittrue/bit_true_model.hpp"
#include "codegen/qformat/step_formats.hpp"
#include "codegen/step/step_graph.hpp"
#include "model/log/sensor_counts.hpp"

namespace mpo::ir {

class BitTrueEstimator {
 public:
  // s, formats and tables must outlive the estimator.
  BitTrueEstimator(const StepGraph& s, const StepFormats& formats, const mpo_step::math_tables* tables);

  void init(const SensorCounts& first);
  void step(const SensorCounts& counts);

  const std::vector<int32_t>& state_words() const { return states_; }    // StepGraph::state_names order
  const std::vector<int32_t>& output_words() const { return outputs_; }  // the step graph's outputs, last step
  // Every node's word in the last step (0 for dead nodes): what the harness measures each
  // signal's headroom against its Q format with.
  const std::vector<int32_t>& step_node_words() const { return node_words_; }
  // Per saturating signal of the step, then the unexpected-overflow counter.
  const std::vector<uint16_t>& counters() const { return counters_; }
  const BitTrueModel& step_model() const { return step_; }
  // What the generated step's Outputs hold after the last step, as words: the attitude, the
  // status bits (kStatusFlags in order, then "any counter non-zero"), the saturating sum of
  // the counters (the contract of codegen/generate's step wrapper).
  std::vector<int32_t> generated_outputs() const;

 private:
  std::vector<int32_t> input_words(const BitTrueModel& model, const Graph& g, const SensorCounts& counts) const;

  const StepGraph& graph_;
  const StepFormats& formats_;
  BitTrueModel step_;
  BitTrueModel init_;
  std::vector<int32_t> states_;
  std::vector<int32_t> outputs_;
  std::vector<int32_t> node_words_;
  std::vector<uint16_t> counters_;
};

}  // namespace mpo::ir
