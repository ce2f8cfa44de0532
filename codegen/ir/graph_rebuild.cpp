#include "codegen/ir/graph_rebuild.hpp"

#include <stdexcept>
#include <string>

namespace mpo::ir {

int rebuild_node(Graph& out, const Node& n, const std::vector<int>& a) {
  switch (n.op) {
    case Op::input: return n.flag ? out.flag_input(n.name) : out.input(n.name, n.bounds);
    case Op::state: return n.flag ? out.flag_state(n.name) : out.state(n.name, n.bounds);
    case Op::constant: return out.constant(n.value);
    case Op::add: return out.add(a[0], a[1]);
    case Op::sub: return out.sub(a[0], a[1]);
    case Op::mul: return out.mul(a[0], a[1]);
    case Op::neg: return out.neg(a[0]);
    case Op::div: return out.div(a[0], a[1]);
    case Op::sqrt: return out.sqrt(a[0]);
    case Op::atan2: return out.atan2(a[0], a[1]);
    case Op::asin: return out.asin(a[0]);
    case Op::sin: return out.sin(a[0]);
    case Op::cos: return out.cos(a[0]);
    case Op::clamp: return out.clamp(a[0], n.bounds);
    case Op::dot:
    case Op::norm: {
      std::vector<DotTerm> terms;
      for (size_t k = 0; k + 1 < a.size(); k += 2) terms.push_back(DotTerm{a[k], a[k + 1], n.name[k / 2] == '-'});
      if (n.op == Op::norm) return out.sqrt(out.dot(terms));
      return n.bounds.bounded() ? out.dot(terms, n.bounds) : out.dot(terms);
    }
    case Op::less: return out.less(a[0], a[1]);
    case Op::select: return out.select(a[0], a[1], a[2]);
    case Op::logical_and: return out.logical_and(a[0], a[1]);
    case Op::logical_or: return out.logical_or(a[0], a[1]);
    case Op::logical_not: return out.logical_not(a[0]);
  }
  throw std::logic_error(std::string("graph rebuild: no rule for ") + to_string(n.op));
}

int rebuild_unchanged(Graph& out, const Node& n, const std::vector<int>& mapped) {
  std::vector<int> args;
  for (const int a : n.args) {
    const int m = mapped[static_cast<size_t>(a)];
    if (m < 0) throw std::logic_error("graph rebuild: an argument of a " + std::string(to_string(n.op)) + " was not rebuilt");
    args.push_back(m);
  }
  return rebuild_node(out, n, args);
}

RebuiltGraph rebuild_graph(const Graph& g, const NodeRule& rule) {
  RebuiltGraph r;
  r.mapped.assign(g.nodes().size(), -1);
  std::vector<bool> live(g.nodes().size(), false);
  for (const int id : g.live_nodes()) live[static_cast<size_t>(id)] = true;
  for (size_t id = 0; id < g.nodes().size(); ++id) {
    const Op op = g.nodes()[id].op;
    if (live[id] || op == Op::input || op == Op::state) r.mapped[id] = rule(r.graph, static_cast<int>(id), r.mapped);
  }
  for (const auto& [name, id] : g.outputs()) r.graph.output(name, r.mapped[static_cast<size_t>(id)]);
  for (const auto& [name, id] : g.state_updates()) r.graph.state_update(name, r.mapped[static_cast<size_t>(id)]);
  return r;
}

}  // namespace mpo::ir
