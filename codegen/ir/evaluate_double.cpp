#include "codegen/ir/evaluate_double.hpp"

#include <stdexcept>

namespace mpo::ir {

namespace {

double named(const std::map<std::string, double>& table, const std::string& name, const char* what) {
  const auto found = table.find(name);
  if (found == table.end()) throw std::invalid_argument(std::string("evaluate_double: no value for ") + what + " '" + name + "'");
  return found->second;
}

}  // namespace

DoubleResult evaluate_double(const Graph& graph, const std::map<std::string, double>& inputs,
                             const std::map<std::string, double>& states) {
  return evaluate_double(graph, inputs, states, NodePerturbation());
}

DoubleResult evaluate_double(const Graph& graph, const std::map<std::string, double>& inputs,
                             const std::map<std::string, double>& states, const NodePerturbation& perturb) {
  DoubleResult r;
  r.values.assign(graph.nodes().size(), 0.0);
  std::vector<double> args;
  for (const int id : graph.live_nodes()) {
    const Node& n = graph.node(id);
    double v = 0.0;
    if (n.op == Op::input) {
      v = named(inputs, n.name, "input");
    } else if (n.op == Op::state) {
      v = named(states, n.name, "state");
    } else if (n.op == Op::constant) {
      v = n.value;
    } else {
      args.clear();
      for (int a : n.args) args.push_back(r.values[static_cast<size_t>(a)]);
      v = apply_real(n.op, args, n);
      if (perturb) v = perturb(id, v);
    }
    r.values[static_cast<size_t>(id)] = v;
  }
  for (const auto& out : graph.outputs()) r.outputs[out.first] = r.values[static_cast<size_t>(out.second)];
  for (const auto& update : graph.state_updates()) r.next_states[update.first] = r.values[static_cast<size_t>(update.second)];
  return r;
}

}  // namespace mpo::ir
