// The bit-true model (issue 3, stage 7): evaluates the dataflow graph with exactly the
// emitted integer semantics, by calling the same runtime functions (codegen/runtime/) with
// the formats of the same table, without going through the emitted text. The harness uses
// it as the other side of every bit-exact check.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "codegen/ir/graph.hpp"
#include "codegen/qformat/formats.hpp"
#include "codegen/runtime/mpo_step_ops.hpp"

namespace mpo::ir {

struct BitTrueResult {
  std::vector<int32_t> words;           // per node (0 for dead nodes)
  std::vector<int32_t> outputs;         // in Graph::outputs() order
  std::vector<int32_t> next_states;     // in state_ids() order
};

// The runtime's enumerator for a rounding of the format table.
mpo_fixed::Rounding runtime_rounding(Rounding rounding);

class BitTrueModel {
 public:
  // tables: the configuration's quantized math-function polynomials (they must outlive
  // the model); only needed when the graph has sin, cos, atan2 or asin.
  BitTrueModel(const Graph& graph, const FixedFormats& formats, const mpo_step::math_tables* tables = nullptr);

  const std::vector<int>& input_ids() const { return input_ids_; }
  const std::vector<int>& state_ids() const { return state_ids_; }

  // inputs: integer words in input_ids() order; states: words in state_ids() order.
  // saturations: one counter per saturating signal, plus the last one for any unexpected
  // overflow; updated in place like the generated code's counters.
  BitTrueResult step(const std::vector<int32_t>& inputs, const std::vector<int32_t>& states,
                     std::vector<uint16_t>& saturations) const;
  size_t counter_count() const { return static_cast<size_t>(formats_.saturation_counters) + 1; }

 private:
  const mpo_step::math_tables& tables() const;
  int32_t evaluate(int id, const std::vector<int32_t>& w, std::vector<uint16_t>& saturations) const;

  const Graph& graph_;
  const FixedFormats& formats_;
  const mpo_step::math_tables* tables_;
  std::vector<int> live_;
  std::vector<int> input_ids_;
  std::vector<int> state_ids_;
  std::vector<int> input_slot_;  // node id -> index in inputs / states
};

}  // namespace mpo::ir
