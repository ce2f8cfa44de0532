#include "graph_rewrite.hpp"

#include <stdexcept>
#include <vector>

namespace mpo::gentest {

namespace {

using ir::Op;

// One node of the original rebuilt in `out`, its arguments already mapped.
int rebuild(ir::Graph& out, const ir::Node& n, const std::vector<int>& a) {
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
      std::vector<ir::DotTerm> terms;
      for (size_t k = 0; k + 1 < a.size(); k += 2) terms.push_back(ir::DotTerm{a[k], a[k + 1], n.name[k / 2] == '-'});
      if (n.op == Op::norm) return out.sqrt(out.dot(terms));
      return n.bounds.bounded() ? out.dot(terms, n.bounds) : out.dot(terms);
    }
    case Op::less: return out.less(a[0], a[1]);
    case Op::select: return out.select(a[0], a[1], a[2]);
    case Op::logical_and: return out.logical_and(a[0], a[1]);
    case Op::logical_or: return out.logical_or(a[0], a[1]);
    case Op::logical_not: return out.logical_not(a[0]);
  }
  throw std::logic_error(std::string("graph rewrite: no rule for ") + ir::to_string(n.op));
}

std::vector<std::string> state_names_of(const ir::Graph& g) {
  std::vector<std::string> names;
  for (const ir::Node& n : g.nodes())
    if (n.op == Op::state) names.push_back(n.name);
  return names;
}

}  // namespace

ir::Graph with_nodes_zeroed(const ir::Graph& g, const std::set<int>& zeroed) {
  ir::Graph out;
  std::vector<int> mapped(g.nodes().size(), -1);
  for (const int id : g.live_nodes()) {  // construction order: arguments come first
    const ir::Node& n = g.node(id);
    if (zeroed.count(id)) {
      mapped[static_cast<size_t>(id)] = out.constant(0.0);
      continue;
    }
    std::vector<int> args;
    for (const int arg : n.args) args.push_back(mapped[static_cast<size_t>(arg)]);
    mapped[static_cast<size_t>(id)] = rebuild(out, n, args);
  }
  for (const auto& [name, id] : g.outputs()) out.output(name, mapped[static_cast<size_t>(id)]);
  for (const auto& [name, id] : g.state_updates()) out.state_update(name, mapped[static_cast<size_t>(id)]);
  return out;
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
