// The bit-exact comparison of issue 3: a generated configuration against the bit-true
// model, init and then every step of a log, every state word, saturation counter and
// output word at every sample. It returns the first mismatch, naming the signal, so a test
// can assert both that the code agrees and (mutation tests) that a disagreement is found.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "codegen/bittrue/bit_true_estimator.hpp"
#include "codegen/qformat/step_formats.hpp"
#include "codegen/step/step_graph.hpp"
#include "backtoback/generated_steps.hpp"
#include "model/log/quantize.hpp"

namespace mpo::verify {

struct Mismatch {
  bool found = false;
  long sample = -1;     // -1: after init
  std::string signal;   // a state name, "counter <label>", "attitude[k]", "status" or "saturations"
  std::string message;  // sample, signal, both words and both values
};

struct BitExactRun {
  Mismatch first;       // the first difference, if any
  size_t steps = 0;     // steps compared (all of the log when nothing differs)
  int32_t saturations = 0;  // the Outputs' saturation total after the last step compared
  std::string counters;     // the bit-true model's non-zero counters at the end, "label count, ..."
};

// The first difference between `generated` and `model` after a step (or init, sample -1):
// state words, then counters, then (given the step's outputs) the Outputs' words.
Mismatch first_difference(const GeneratedStep& generated, const ir::StepGraph& s, const ir::StepFormats& f,
                          const ir::BitTrueEstimator& model, long sample, const std::vector<int32_t>* outputs);

// Runs `generated` and the bit-true model of (s, formats) side by side on `log`.
BitExactRun compare_with_bit_true(const GeneratedStep& generated, const ir::StepGraph& s, const ir::StepFormats& formats,
                                  const mpo_step::math_tables& tables, const QuantizedLog& log);

// "state q1: generated word ... (value), bit-true word ... (value)".
std::string describe_state(const ir::StepGraph& s, const ir::StepFormats& f, size_t i, int32_t got, int32_t want);

}  // namespace mpo::verify
