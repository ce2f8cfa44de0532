#include "codegen/bittrue/bit_true_estimator.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "codegen/step/step_inputs.hpp"

namespace mpo::ir {

BitTrueEstimator::BitTrueEstimator(const StepGraph& s, const StepFormats& formats, const mpo_step::math_tables* tables)
    : graph_(s), formats_(formats), step_(s.graph, formats.step, tables), init_(s.init, formats.init, tables),
      states_(s.state_names.size(), 0), counters_(step_.counter_count(), 0) {}

std::vector<int32_t> BitTrueEstimator::input_words(const BitTrueModel& model, const Graph& g, const SensorCounts& counts) const {
  const std::map<std::string, double> values = step_input_values(counts);
  std::vector<int32_t> w;
  for (const int id : model.input_ids()) w.push_back(static_cast<int32_t>(values.at(g.node(id).name)));
  return w;
}

void BitTrueEstimator::init(const SensorCounts& first) {
  std::vector<uint16_t> init_counters(init_.counter_count(), 0);
  const BitTrueResult r = init_.step(input_words(init_, graph_.init, first), {}, init_counters);
  const mpo_fixed::Rounding rounding = runtime_rounding(formats_.init.options.rounding);
  counters_.assign(step_.counter_count(), 0);
  // As the emitted init: an overflow converting to the state's format is unexpected and
  // counted; the init graph's own clamps are not the step's saturations.
  counters_.back() = init_counters.back();
  for (size_t k = 0; k < graph_.state_names.size(); ++k) {
    const std::string& name = graph_.state_names[k];
    bool set = false;
    for (size_t o = 0; o < graph_.init.outputs().size(); ++o) {
      const auto& out = graph_.init.outputs()[o];
      if (out.first != name) continue;
      states_[k] = mpo_step::to_format(r.outputs[o], formats_.init.nodes[static_cast<size_t>(out.second)].n,
                                       formats_.state_n.at(name), rounding, &counters_.back());
      set = true;
    }
    if (!set) throw std::logic_error("bit-true init: state '" + name + "' is not set");
  }
  outputs_.clear();
}

std::vector<int32_t> BitTrueEstimator::generated_outputs() const {
  const size_t n = graph_.attitude_states.size();
  const size_t flags = sizeof(kStatusFlags) / sizeof(kStatusFlags[0]);
  std::vector<int32_t> words(outputs_.begin(), outputs_.begin() + static_cast<long>(n));
  uint32_t total = 0;
  for (const uint16_t c : counters_) total += c;
  int32_t status = total != 0 ? 1 << flags : 0;
  for (size_t k = 0; k < flags; ++k)
    if (outputs_[n + k] != 0) status |= 1 << k;
  words.push_back(status);
  words.push_back(static_cast<int32_t>(std::min<uint32_t>(total, 0xFFFF)));
  return words;
}

void BitTrueEstimator::step(const SensorCounts& counts) {
  BitTrueResult r = step_.step(input_words(step_, graph_.graph, counts), states_, counters_);
  states_ = std::move(r.next_states);
  outputs_ = std::move(r.outputs);
  node_words_ = std::move(r.words);
}

}  // namespace mpo::ir
