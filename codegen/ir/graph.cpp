#include "codegen/ir/graph.hpp"

#include <cmath>
#include <cstring>
#include <stdexcept>

namespace mpo::ir {

const char* to_string(Op op) {
  switch (op) {
    case Op::input: return "input";
    case Op::state: return "state";
    case Op::constant: return "constant";
    case Op::add: return "add";
    case Op::sub: return "sub";
    case Op::mul: return "mul";
    case Op::neg: return "neg";
    case Op::div: return "div";
    case Op::sqrt: return "sqrt";
    case Op::atan2: return "atan2";
    case Op::asin: return "asin";
    case Op::sin: return "sin";
    case Op::cos: return "cos";
    case Op::dot: return "dot";
    case Op::norm: return "norm";
    case Op::clamp: return "clamp";
    case Op::less: return "less";
    case Op::select: return "select";
    case Op::logical_and: return "and";
    case Op::logical_or: return "or";
    case Op::logical_not: return "not";
  }
  return "?";
}

bool is_boolean(Op op) {
  return op == Op::less || op == Op::logical_and || op == Op::logical_or || op == Op::logical_not;
}

double apply_real(Op op, const std::vector<double>& x, const Node& node) {
  switch (op) {
    case Op::add: return x[0] + x[1];
    case Op::sub: return x[0] - x[1];
    case Op::mul: return x[0] * x[1];
    case Op::neg: return -x[0];
    case Op::div: return x[0] / x[1];
    case Op::sqrt: return std::sqrt(std::max(0.0, x[0]));
    case Op::atan2: return std::atan2(x[0], x[1]);
    case Op::asin: return std::asin(std::max(-1.0, std::min(1.0, x[0])));
    case Op::sin: return std::sin(x[0]);
    case Op::cos: return std::cos(x[0]);
    case Op::clamp: return std::max(node.bounds.lo, std::min(node.bounds.hi, x[0]));
    case Op::dot:
    case Op::norm: {
      double sum = 0.0;
      for (size_t k = 0; k + 1 < x.size(); k += 2) sum += (node.name[k / 2] == '-' ? -1.0 : 1.0) * x[k] * x[k + 1];
      if (op == Op::norm) return std::sqrt(std::max(0.0, sum));
      return std::max(node.bounds.lo, std::min(node.bounds.hi, sum));
    }
    case Op::less: return x[0] < x[1] ? 1.0 : 0.0;
    case Op::select: return x[0] != 0.0 ? x[1] : x[2];
    case Op::logical_and: return (x[0] != 0.0 && x[1] != 0.0) ? 1.0 : 0.0;
    case Op::logical_or: return (x[0] != 0.0 || x[1] != 0.0) ? 1.0 : 0.0;
    case Op::logical_not: return x[0] != 0.0 ? 0.0 : 1.0;
    case Op::input:
    case Op::state:
    case Op::constant: break;
  }
  throw std::logic_error(std::string("apply_real: no value rule for ") + to_string(op));
}

namespace {

uint64_t bits_of(double v) {
  if (v == 0.0) v = 0.0;  // -0 and +0 are one constant
  uint64_t b = 0;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

}  // namespace

int Graph::intern(Node node) {
  Key key{static_cast<int>(node.op), node.args, bits_of(node.value), node.name};
  if (node.op == Op::clamp || node.op == Op::dot) {
    std::get<2>(key) = bits_of(node.bounds.lo) ^ (bits_of(node.bounds.hi) * 0x9E3779B97F4A7C15ull);
  }
  const auto found = index_.find(key);
  if (found != index_.end()) return found->second;
  const int id = static_cast<int>(nodes_.size());
  nodes_.push_back(std::move(node));
  index_.emplace(std::move(key), id);
  return id;
}

int Graph::fold_or_intern(Op op, std::vector<int> args) {
  for (int a : args)
    if (a < 0 || a >= static_cast<int>(nodes_.size())) throw std::logic_error("Graph: argument is not a node");
  bool all_constant = true;
  std::vector<double> values;
  for (int a : args) {
    all_constant = all_constant && is_constant(a);
    values.push_back(node(a).value);
  }
  Node n;
  n.op = op;
  n.args = std::move(args);
  if (all_constant) return constant(apply_real(op, values, n));
  return intern(std::move(n));
}

int Graph::input(const std::string& name, Interval declared) {
  Node n;
  n.op = Op::input;
  n.name = name;
  n.bounds = declared;
  return intern(std::move(n));
}

int Graph::flag_input(const std::string& name) {
  Node n;
  n.op = Op::input;
  n.name = name;
  n.bounds = Interval{0.0, 1.0};
  n.flag = true;
  return intern(std::move(n));
}

int Graph::state(const std::string& name, Interval declared) {
  Node n;
  n.op = Op::state;
  n.name = name;
  n.bounds = declared;
  return intern(std::move(n));
}

int Graph::flag_state(const std::string& name) {
  Node n;
  n.op = Op::state;
  n.name = name;
  n.bounds = Interval{0.0, 1.0};
  n.flag = true;
  return intern(std::move(n));
}

int Graph::constant(double value) {
  if (!std::isfinite(value)) throw std::logic_error("Graph: a constant must be finite");
  Node n;
  n.op = Op::constant;
  n.value = value == 0.0 ? 0.0 : value;
  n.bounds = Interval::point(n.value);
  return intern(std::move(n));
}

// Algebraic identities that are exact in both double and fixed point.
int Graph::add(int a, int b) {
  if (is_constant(a) && constant_value(a) == 0.0) return b;
  if (is_constant(b) && constant_value(b) == 0.0) return a;
  if (b < a) std::swap(a, b);  // commutative: one canonical order for CSE
  return fold_or_intern(Op::add, {a, b});
}

int Graph::sub(int a, int b) {
  if (is_constant(b) && constant_value(b) == 0.0) return a;
  if (is_constant(a) && constant_value(a) == 0.0) return neg(b);
  if (a == b) return constant(0.0);
  return fold_or_intern(Op::sub, {a, b});
}

int Graph::mul(int a, int b) {
  for (int k = 0; k < 2; ++k) {
    const int c = k == 0 ? a : b, other = k == 0 ? b : a;
    if (is_constant(c) && constant_value(c) == 0.0) return constant(0.0);
    if (is_constant(c) && constant_value(c) == 1.0) return other;
    if (is_constant(c) && constant_value(c) == -1.0) return neg(other);
  }
  if (b < a) std::swap(a, b);
  return fold_or_intern(Op::mul, {a, b});
}

int Graph::neg(int a) {
  if (node(a).op == Op::neg) return node(a).args[0];
  return fold_or_intern(Op::neg, {a});
}

int Graph::div(int a, int b) {
  if (is_constant(b) && constant_value(b) == 1.0) return a;
  if (is_constant(b) && constant_value(b) == 0.0) throw std::logic_error("Graph: division by the constant 0");
  if (is_constant(a) && constant_value(a) == 0.0) return constant(0.0);
  return fold_or_intern(Op::div, {a, b});
}

int Graph::dot(const std::vector<DotTerm>& terms) {
  Node n;
  n.op = Op::dot;
  bool all_constant = true;
  std::vector<double> values;
  for (DotTerm t : terms) {
    for (int a : {t.a, t.b})
      if (a < 0 || a >= static_cast<int>(nodes_.size())) throw std::logic_error("Graph: dot argument is not a node");
    if ((is_constant(t.a) && constant_value(t.a) == 0.0) || (is_constant(t.b) && constant_value(t.b) == 0.0)) continue;
    if (t.b < t.a) std::swap(t.a, t.b);  // commutative: one canonical order for CSE
    n.args.push_back(t.a);
    n.args.push_back(t.b);
    n.name += t.minus ? '-' : '+';
    all_constant = all_constant && is_constant(t.a) && is_constant(t.b);
    values.push_back(constant_value(t.a));
    values.push_back(constant_value(t.b));
  }
  if (n.args.empty()) return constant(0.0);
  if (all_constant) return constant(apply_real(Op::dot, values, n));
  if (n.args.size() == 2) return n.name == "+" ? mul(n.args[0], n.args[1]) : neg(mul(n.args[0], n.args[1]));
  return intern(std::move(n));
}

int Graph::dot(const std::vector<DotTerm>& terms, Interval range) { return clamp(dot(terms), range); }

int Graph::sqrt(int a) {
  // The root of a sum of products is taken from the exact 64-bit sum: rounding the sum to
  // its word first would keep no bit of a vector that is short against its interval (the
  // cross product of nearly parallel vectors, whose square drops below the word's LSB).
  const Node& arg = node(a);
  if (arg.op == Op::dot && !arg.bounds.bounded()) {
    Node n;
    n.op = Op::norm;
    n.args = arg.args;
    n.name = arg.name;
    return intern(std::move(n));
  }
  return fold_or_intern(Op::sqrt, {a});
}
int Graph::atan2(int y, int x) { return fold_or_intern(Op::atan2, {y, x}); }
int Graph::asin(int a) { return fold_or_intern(Op::asin, {a}); }
int Graph::sin(int a) { return fold_or_intern(Op::sin, {a}); }
int Graph::cos(int a) { return fold_or_intern(Op::cos, {a}); }

int Graph::clamp(int a, Interval range) {
  if (!(range.lo <= range.hi) || !range.bounded()) throw std::logic_error("Graph: clamp needs a bounded range");
  if (is_constant(a)) return constant(std::max(range.lo, std::min(range.hi, constant_value(a))));
  // A clamped product or sum of products becomes one saturating dot: the exact sum is
  // saturated, so the result takes the clamp's format instead of rounding first in the
  // (often far wider) format of the product's interval.
  const Node& arg = node(a);
  if (arg.op == Op::mul || (arg.op == Op::dot && !arg.bounds.bounded())) {
    Node n;
    n.op = Op::dot;
    n.args = arg.args;
    n.name = arg.op == Op::mul ? std::string("+") : arg.name;
    n.bounds = range;
    return intern(std::move(n));
  }
  Node n;
  n.op = Op::clamp;
  n.args = {a};
  n.bounds = range;
  return intern(std::move(n));
}

int Graph::less(int a, int b) { return fold_or_intern(Op::less, {a, b}); }

int Graph::select(int c, int a, int b) {
  if (a == b) return a;
  if (is_constant(c)) return constant_value(c) != 0.0 ? a : b;
  return fold_or_intern(Op::select, {c, a, b});
}

int Graph::logical_and(int a, int b) {
  if (b < a) std::swap(a, b);
  return fold_or_intern(Op::logical_and, {a, b});
}

int Graph::logical_or(int a, int b) {
  if (b < a) std::swap(a, b);
  return fold_or_intern(Op::logical_or, {a, b});
}

int Graph::logical_not(int a) { return fold_or_intern(Op::logical_not, {a}); }

void Graph::output(const std::string& name, int node_id) { outputs_.emplace_back(name, node_id); }

void Graph::state_update(const std::string& name, int node_id) { state_updates_.emplace_back(name, node_id); }

std::vector<int> Graph::live_nodes() const {
  std::vector<char> live(nodes_.size(), 0);
  std::vector<int> stack;
  for (const auto& root : outputs_) stack.push_back(root.second);
  for (const auto& root : state_updates_) stack.push_back(root.second);
  for (size_t i = 0; i < nodes_.size(); ++i)
    if (nodes_[i].op == Op::state) stack.push_back(static_cast<int>(i));  // the state vector is whole
  while (!stack.empty()) {
    const int id = stack.back();
    stack.pop_back();
    if (live[static_cast<size_t>(id)]) continue;
    live[static_cast<size_t>(id)] = 1;
    for (int a : node(id).args) stack.push_back(a);
  }
  std::vector<int> order;
  for (size_t i = 0; i < nodes_.size(); ++i)
    if (live[i]) order.push_back(static_cast<int>(i));
  return order;
}

}  // namespace mpo::ir
