// The dataflow graph evaluated in double: the real-number meaning of the step that the
// fixed-point back ends approximate (used to check the graph against the reference, and as
// the "double" side of quantization measurements).
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "codegen/ir/graph.hpp"

namespace mpo::ir {

struct DoubleResult {
  std::vector<double> values;                 // per node (0 for dead nodes)
  std::map<std::string, double> outputs;
  std::map<std::string, double> next_states;
};

// Inputs and states by name; a missing one throws naming it.
DoubleResult evaluate_double(const Graph& graph, const std::map<std::string, double>& inputs,
                             const std::map<std::string, double>& states);

// The same with each computed node's value passed through `perturb(id, value)` before its
// users see it: error attribution (e.g. rounding only some nodes to their Q format).
using NodePerturbation = std::function<double(int id, double value)>;
DoubleResult evaluate_double(const Graph& graph, const std::map<std::string, double>& inputs,
                             const std::map<std::string, double>& states, const NodePerturbation& perturb);

}  // namespace mpo::ir
