#include "codegen/bittrue/bit_true_model.hpp"

#include <stdexcept>


namespace mpo::ir {

mpo_fixed::Rounding runtime_rounding(Rounding rounding) {
  switch (rounding) {
    case Rounding::floor: return mpo_fixed::floor_rounding;
    case Rounding::half_up: return mpo_fixed::half_up_rounding;
    case Rounding::half_even: return mpo_fixed::half_even_rounding;
  }
  return mpo_fixed::half_even_rounding;
}

BitTrueModel::BitTrueModel(const Graph& graph, const FixedFormats& formats, const mpo_step::math_tables* tables)
    : graph_(graph), formats_(formats), tables_(tables), live_(graph.live_nodes()), input_slot_(graph.nodes().size(), -1) {
  for (const int id : live_) {
    const Node& n = graph.node(id);
    if (n.op == Op::input) {
      input_slot_[static_cast<size_t>(id)] = static_cast<int>(input_ids_.size());
      input_ids_.push_back(id);
    }
  }
  // Every state that is read or written is part of the state vector.
  for (size_t id = 0; id < graph.nodes().size(); ++id)
    if (graph.nodes()[id].op == Op::state) {
      input_slot_[id] = static_cast<int>(state_ids_.size());
      state_ids_.push_back(static_cast<int>(id));
    }
}

const mpo_step::math_tables& BitTrueModel::tables() const {
  if (!tables_) throw std::logic_error("bit-true model: the graph has math functions but no tables were given");
  return *tables_;
}

int32_t BitTrueModel::evaluate(int id, const std::vector<int32_t>& w, std::vector<uint16_t>& sat) const {
  const Node& n = graph_.node(id);
  const NodeFormat& f = formats_.nodes[static_cast<size_t>(id)];
  const mpo_fixed::Rounding rounding = runtime_rounding(formats_.options.rounding);
  uint16_t* counter = f.saturates ? &sat[static_cast<size_t>(f.saturation_index)] : &sat.back();
  const auto a = [&](size_t i) { return w[static_cast<size_t>(n.args[i])]; };
  const auto na = [&](size_t i) { return formats_.nodes[static_cast<size_t>(n.args[i])].n; };
  switch (n.op) {
    case Op::constant: return f.constant_word;
    case Op::add: return mpo_step::add_q(a(0), na(0), a(1), na(1), f.n, rounding, counter);
    case Op::sub: return mpo_step::sub_q(a(0), na(0), a(1), na(1), f.n, rounding, counter);
    case Op::mul: return mpo_step::mul_q(a(0), na(0), a(1), na(1), f.n, rounding, counter);
    case Op::neg: return mpo_step::neg_q(a(0), counter);
    case Op::div: return mpo_step::div_q(a(0), na(0), a(1), na(1), f.n, rounding, counter);
    case Op::sqrt: return mpo_step::sqrt_q(a(0), na(0), f.n, rounding, counter);
    case Op::dot:
    case Op::norm: {
      int64_t sum = 0;
      for (size_t k = 0; k + 1 < n.args.size(); k += 2) {
        const int64_t term = mpo_step::dot_term(a(k), na(k), a(k + 1), na(k + 1), f.accumulator_n, rounding);
        sum = n.name[k / 2] == '-' ? sum - term : sum + term;
      }
      if (n.op == Op::norm) return mpo_step::sqrt_finish(sum, f.accumulator_n, f.n, rounding, counter);
      if (n.bounds.bounded())
        return mpo_step::dot_finish_clamped(sum, f.accumulator_n, f.n, f.clamp_lo, f.clamp_hi, rounding, counter);
      return mpo_step::dot_finish(sum, f.accumulator_n, f.n, rounding, counter);
    }
    case Op::clamp: return mpo_step::clamp_q(a(0), na(0), f.n, f.clamp_lo, f.clamp_hi, rounding, counter);
    case Op::less: return mpo_step::less_q(a(0), na(0), a(1), na(1)) ? 1 : 0;
    case Op::select:
      return mpo_step::select_q(a(0) != 0, a(1), na(1), a(2), na(2), f.n, rounding, counter);
    case Op::logical_and: return (a(0) != 0 && a(1) != 0) ? 1 : 0;
    case Op::logical_or: return (a(0) != 0 || a(1) != 0) ? 1 : 0;
    case Op::logical_not: return a(0) != 0 ? 0 : 1;
    case Op::atan2: return mpo_step::atan2_q(a(0), na(0), a(1), na(1), f.n, tables(), rounding, counter);
    case Op::asin: return mpo_step::asin_q(a(0), na(0), f.n, tables(), rounding, counter);
    case Op::sin: return mpo_step::sin_q(a(0), na(0), f.n, tables(), rounding, counter);
    case Op::cos: return mpo_step::cos_q(a(0), na(0), f.n, tables(), rounding, counter);
    case Op::input:
    case Op::state: break;
  }
  throw std::logic_error(std::string("bit-true model: no integer rule yet for ") + to_string(n.op));
}

BitTrueResult BitTrueModel::step(const std::vector<int32_t>& inputs, const std::vector<int32_t>& states,
                                 std::vector<uint16_t>& saturations) const {
  if (inputs.size() != input_ids_.size() || states.size() != state_ids_.size())
    throw std::invalid_argument("bit-true model: wrong number of inputs or states");
  if (saturations.size() != counter_count()) saturations.assign(counter_count(), 0);
  BitTrueResult r;
  r.words.assign(graph_.nodes().size(), 0);
  for (const int id : live_) {
    const Node& n = graph_.node(id);
    const size_t slot = static_cast<size_t>(input_slot_[static_cast<size_t>(id)]);
    if (n.op == Op::input)
      r.words[static_cast<size_t>(id)] = inputs[slot];
    else if (n.op == Op::state)
      r.words[static_cast<size_t>(id)] = states[slot];
    else
      r.words[static_cast<size_t>(id)] = evaluate(id, r.words, saturations);
  }
  for (const auto& out : graph_.outputs()) r.outputs.push_back(r.words[static_cast<size_t>(out.second)]);
  r.next_states = states;
  for (const auto& update : graph_.state_updates()) {
    for (size_t k = 0; k < state_ids_.size(); ++k) {
      if (graph_.node(state_ids_[k]).name != update.first) continue;
      const int from = formats_.nodes[static_cast<size_t>(update.second)].n;
      const int to = formats_.nodes[static_cast<size_t>(state_ids_[k])].n;
      r.next_states[k] = mpo_step::to_format(r.words[static_cast<size_t>(update.second)], from, to,
                                             runtime_rounding(formats_.options.rounding),
                                             &saturations.back());
    }
  }
  return r;
}

}  // namespace mpo::ir
