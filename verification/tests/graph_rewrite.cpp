#include "graph_rewrite.hpp"

#include <stdexcept>
#include <vector>

#include "codegen/ir/graph_rebuild.hpp"

namespace mpo::gentest {

namespace {

using ir::Op;

std::vector<std::string> state_names_of(const ir::Graph& g) {
  std::vector<std::string> names;
  for (const ir::Node& n : g.nodes())
    if (n.op == Op::state) names.push_back(n.name);
  return names;
}

}  // namespace

ir::Graph with_nodes_zeroed(const ir::Graph& g, const std::set<int>& zeroed) {
  return ir::rebuild_graph(g, [&](ir::Graph& out, int id, const std::vector<int>& mapped) {
           return zeroed.count(id) ? out.constant(0.0) : ir::rebuild_unchanged(out, g.node(id), mapped);
         })
      .graph;
}

ir::StepGraph with_gain_zeroed(const ir::StepGraph& s) {
  ir::StepGraph m = s;
  m.graph = with_nodes_zeroed(s.graph, std::set<int>(s.gain.begin(), s.gain.end()));
  m.gain.clear();
  if (state_names_of(m.graph) != s.state_names)
    throw std::logic_error("graph rewrite: zeroing the gain changed the state vector");
  return m;
}

}  // namespace mpo::gentest
