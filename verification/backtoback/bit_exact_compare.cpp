#include "backtoback/bit_exact_compare.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <sstream>

#include "codegen/ranges/range_analysis.hpp"

namespace mpo::verify {

std::string describe_state(const ir::StepGraph& s, const ir::StepFormats& f, size_t i, int32_t got, int32_t want) {
  const int nq = f.state_n.at(s.state_names[i]);
  std::ostringstream o;
  o << "state " << s.state_names[i] << ": generated word " << got << " (" << std::ldexp(double(got), -nq)
    << "), bit-true word " << want << " (" << std::ldexp(double(want), -nq) << ")";
  return o.str();
}

namespace {

const std::string kCounter = "counter ";

std::string where(long sample) { return sample < 0 ? "after init" : "sample " + std::to_string(sample); }

// Counter k's signal: the saturating node it belongs to, or the unexpected-overflow counter.
std::string counter_name(const ir::StepGraph& s, const ir::StepFormats& f, size_t k) {
  for (size_t id = 0; id < f.step.nodes.size(); ++id)
    if (f.step.nodes[id].saturates && static_cast<size_t>(f.step.nodes[id].saturation_index) == k)
      return kCounter + ir::label_of(s.graph, static_cast<int>(id));
  return kCounter + "unexpected_overflows";
}

std::string output_name(const ir::StepGraph& s, size_t k) {
  if (k < s.attitude_states.size()) return "attitude[" + std::to_string(k) + "] (" + s.attitude_states[k] + ")";
  return k == s.attitude_states.size() ? "status" : "saturations";
}

}  // namespace

Mismatch first_difference(const GeneratedStep& generated, const ir::StepGraph& s, const ir::StepFormats& f,
                          const ir::BitTrueEstimator& model, long sample, const std::vector<int32_t>* outputs) {
  Mismatch m;
  m.sample = sample;
  const std::vector<int32_t> words = generated.state_words();
  for (size_t i = 0; i < words.size() && i < model.state_words().size(); ++i)
    if (words[i] != model.state_words()[i]) {
      m.found = true;
      m.signal = s.state_names[i];
      m.message = where(sample) + ", " + describe_state(s, f, i, words[i], model.state_words()[i]);
      return m;
    }
  const std::vector<uint16_t> counters = generated.counters();
  for (size_t k = 0; k < counters.size() && k < model.counters().size(); ++k)
    if (counters[k] != model.counters()[k]) {
      m.found = true;
      m.signal = counter_name(s, f, k);
      m.message = where(sample) + ", " + m.signal + ": generated " + std::to_string(counters[k]) + ", bit-true " +
                  std::to_string(model.counters()[k]);
      return m;
    }
  if (words.size() != model.state_words().size() || counters.size() != model.counters().size()) {
    m.found = true;
    m.signal = "state layout";
    m.message = "the generated state has " + std::to_string(words.size()) + " words and " + std::to_string(counters.size()) +
                " counters, the bit-true model " + std::to_string(model.state_words().size()) + " and " +
                std::to_string(model.counters().size());
    return m;
  }
  if (!outputs) return m;
  const std::vector<int32_t> want = model.generated_outputs();
  for (size_t k = 0; k < want.size(); ++k)
    if (k >= outputs->size() || (*outputs)[k] != want[k]) {
      m.found = true;
      m.signal = output_name(s, k);
      m.message = where(sample) + ", output " + m.signal + ": generated " +
                  (k < outputs->size() ? std::to_string((*outputs)[k]) : "missing") + ", bit-true " + std::to_string(want[k]);
      return m;
    }
  return m;
}

BitExactRun compare_with_bit_true(const GeneratedStep& generated, const ir::StepGraph& s, const ir::StepFormats& formats,
                                  const mpo_step::math_tables& tables, const QuantizedLog& log) {
  BitExactRun run;
  if (log.inputs.empty()) {
    run.first = Mismatch{true, -1, "log", "the log " + log.name + " has no samples"};
    return run;
  }
  ir::BitTrueEstimator model(s, formats, &tables);
  model.init(log.inputs.front());
  generated.init(log.inputs.front());
  run.first = first_difference(generated, s, formats, model, -1, nullptr);
  for (size_t k = 0; k < log.inputs.size() && !run.first.found; ++k) {
    model.step(log.inputs[k]);
    const std::vector<int32_t> outputs = generated.step(log.inputs[k]);
    run.first = first_difference(generated, s, formats, model, static_cast<long>(k), &outputs);
    run.steps = k + 1;
    run.saturations = outputs.back();
  }
  for (size_t k = 0; k < model.counters().size(); ++k)
    if (model.counters()[k] != 0)
      run.counters += (run.counters.empty() ? "" : ", ") + counter_name(s, formats, k).substr(kCounter.size()) + " " + std::to_string(model.counters()[k]);
  return run;
}

}  // namespace mpo::verify
