// The dataflow graph of one estimator step (issue 3, stage 3): a DAG of scalar operations
// built by the step builder, hash-consed so that equal subexpressions are one node
// (common-subexpression elimination), folded where every argument is a constant, and
// ordered by construction, so a node's arguments always precede it and the order is
// deterministic. Outputs and state updates are the roots; dead nodes are those no root
// reaches.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "codegen/ir/interval.hpp"

namespace mpo::ir {

enum class Op {
  input,     // an integer step input (sensor count, validity bit, GPS field)
  state,     // a state word read at the start of the step
  constant,  // a real constant, quantized by the back ends
  add,
  sub,
  mul,
  neg,
  div,
  sqrt,
  atan2,     // radians in [-pi, pi]
  asin,      // radians in [-pi/2, pi/2]
  sin,
  cos,
  dot,       // sum of +-a_i b_i, accumulated exactly in 64 bits and rounded once (a MAC chain)
  norm,      // sqrt of a dot's exact sum (sqrt(dot) fused): a short vector keeps every bit
  clamp,     // clamp(x, lo, hi): saturates (and counts) into a proven or declared range
  less,      // boolean: a < b
  select,    // select(c, a, b) = c ? a : b, c boolean
  logical_and,
  logical_or,
  logical_not,
};

const char* to_string(Op op);
bool is_boolean(Op op);

// One term of a dot node: +-a*b.
struct DotTerm {
  int a = -1;
  int b = -1;
  bool minus = false;
};

struct Node {
  Op op = Op::constant;
  std::vector<int> args;
  double value = 0.0;      // constant; lo of clamp is args-free: stored in `bounds`
  Interval bounds;         // input/state: declared range; clamp, saturating dot: the clamp range
  std::string name;        // input/state name; dot: one '+' or '-' per term
  bool flag = false;       // a 0/1 input (validity bit, new-fix flag)
};

class Graph {
 public:
  int input(const std::string& name, Interval declared);
  int flag_input(const std::string& name);  // a 0/1 input, boolean
  int state(const std::string& name, Interval declared);
  int flag_state(const std::string& name);  // a 0/1 state (hysteresis), boolean
  int constant(double value);

  int add(int a, int b);
  int sub(int a, int b);
  int mul(int a, int b);
  int neg(int a);
  int div(int a, int b);
  int sqrt(int a);
  int atan2(int y, int x);
  int asin(int a);
  int sin(int a);
  int cos(int a);
  int clamp(int a, Interval range);
  // sum of +-a_i b_i; args are a_0, b_0, a_1, b_1, ... Terms with a constant 0 factor drop
  // out; one plain term is a mul; all-constant terms fold.
  int dot(const std::vector<DotTerm>& terms);
  // The same sum saturated into `range` (counted, as a clamp) where the 64-bit sum is
  // rounded: its word has the range's format, so no bits are lost to a sum whose interval
  // is wider than its proven or declared range.
  int dot(const std::vector<DotTerm>& terms, Interval range);
  int less(int a, int b);
  int select(int c, int a, int b);
  int logical_and(int a, int b);
  int logical_or(int a, int b);
  int logical_not(int a);

  // Roots: named results. A state update writes the state of the same name.
  void output(const std::string& name, int node);
  void state_update(const std::string& name, int node);

  const std::vector<Node>& nodes() const { return nodes_; }
  const Node& node(int id) const { return nodes_[static_cast<size_t>(id)]; }
  const std::vector<std::pair<std::string, int>>& outputs() const { return outputs_; }
  const std::vector<std::pair<std::string, int>>& state_updates() const { return state_updates_; }
  // Nodes some root reaches, in construction (topological) order.
  std::vector<int> live_nodes() const;
  bool is_constant(int id) const { return node(id).op == Op::constant; }
  double constant_value(int id) const { return node(id).value; }

 private:
  int intern(Node node);
  int fold_or_intern(Op op, std::vector<int> args);

  using Key = std::tuple<int, std::vector<int>, uint64_t, std::string>;
  std::vector<Node> nodes_;
  std::map<Key, int> index_;
  std::vector<std::pair<std::string, int>> outputs_;
  std::vector<std::pair<std::string, int>> state_updates_;
};

// The value of one operation in double, shared by constant folding and the double
// evaluator so the two cannot disagree.
double apply_real(Op op, const std::vector<double>& args, const Node& node);

}  // namespace mpo::ir
