#include "codegen/ranges/range_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace mpo::ir {

const char* to_string(RangeSource source) {
  switch (source) {
    case RangeSource::declared: return "declared";
    case RangeSource::interval: return "interval";
    case RangeSource::profile: return "profile";
    case RangeSource::clamp: return "clamp";
    case RangeSource::function: return "function";
  }
  return "?";
}

std::string label_of(const Graph& graph, int id) {
  const Node& n = graph.node(id);
  if (n.op == Op::input || n.op == Op::state) return n.name;
  return std::string(to_string(n.op)) + "_" + std::to_string(id);
}

namespace {

constexpr double kPi = 3.14159265358979323846;

// The range of sin(x + phase) for x in the interval: the ends plus every extremum inside.
Interval sine_range(const Interval& x, double phase) {
  if (!x.bounded() || x.hi - x.lo >= 2 * kPi) return Interval{-1.0, 1.0};
  const double lo = x.lo + phase, hi = x.hi + phase;
  Interval r{std::min(std::sin(lo), std::sin(hi)), std::max(std::sin(lo), std::sin(hi))};
  for (double k = std::ceil((lo - kPi / 2) / kPi); k * kPi + kPi / 2 <= hi; k += 1.0)
    r = hull(r, Interval::point(std::sin(k * kPi + kPi / 2)));
  // One ulp of slack each side: the fixed-point evaluation and std::sin round differently.
  return Interval{std::max(-1.0, r.lo - 1e-15), std::min(1.0, r.hi + 1e-15)};
}


// x * x: the exact range of a square, which the product rule (treating the two factors as
// independent) widens to [-m^2, m^2].
Interval square_range(const Interval& x) {
  if (x.lo >= 0.0) return Interval{x.lo * x.lo, x.hi * x.hi};
  if (x.hi <= 0.0) return Interval{x.hi * x.hi, x.lo * x.lo};
  return Interval{0.0, std::max(x.lo * x.lo, x.hi * x.hi)};
}

// The interval of each term (a square's exact range where both factors are one node),
// signed, summed.
Interval dot_range(const Node& n, const std::vector<NodeRange>& r) {
  Interval sum = Interval::point(0.0);
  for (size_t k = 0; k + 1 < n.args.size(); k += 2) {
    const Interval& a = r[static_cast<size_t>(n.args[k])].range;
    const Interval term = n.args[k] == n.args[k + 1] ? square_range(a) : a * r[static_cast<size_t>(n.args[k + 1])].range;
    sum = n.name[k / 2] == '-' ? sum - term : sum + term;
  }
  return sum;
}

// The node without sign changes: -x has the magnitude of x.
int unsigned_root(const Graph& g, int id) {
  while (g.node(id).op == Op::neg) id = g.node(id).args[0];
  return id;
}

// Whether `sum` is a sum of squares (an add tree whose leaves are products z * z) with
// z = +-x among its leaves: then sum >= x^2.
// A dot (or norm) node is one when every term is +z*z.
bool sum_of_squares_with(const Graph& g, int sum, int x, bool& found) {
  const Node& n = g.node(sum);
  if (n.op == Op::add) return sum_of_squares_with(g, n.args[0], x, found) && sum_of_squares_with(g, n.args[1], x, found);
  if (n.op == Op::dot || n.op == Op::norm) {
    for (size_t k = 0; k + 1 < n.args.size(); k += 2) {
      if (n.name[k / 2] != '+' || n.args[k] != n.args[k + 1]) return false;
      if (unsigned_root(g, n.args[k]) == unsigned_root(g, x)) found = true;
    }
    return true;
  }
  if (n.op != Op::mul || n.args[0] != n.args[1]) return false;
  if (unsigned_root(g, n.args[0]) == unsigned_root(g, x)) found = true;
  return true;
}

// x / d where d is a Euclidean norm of a vector with x among its components:
// d = clamp(sqrt(S), lo, hi) or d = sqrt(clamp(S, lo, hi)) with S >= x^2 a sum of squares,
// lo > 0, and the upper end never acting (S's interval below it). The clamp can then only
// raise d, so d >= |x| (when sqrt(S) < lo: d = lo > sqrt(S) >= |x|) and |x / d| <= 1. Plain
// interval division cannot see this and gives |x|max / lo.
bool is_quotient_by_norm(const Graph& g, const Node& n, const std::vector<NodeRange>& r) {
  const Node& d = g.node(n.args[1]);
  int sum = -1;
  double lo = 0.0, hi = 0.0, unclamped_hi = 0.0;
  if (d.op == Op::clamp && g.node(d.args[0]).op == Op::sqrt) {
    sum = g.node(d.args[0]).args[0];
    lo = d.bounds.lo;
    hi = d.bounds.hi;
    unclamped_hi = std::sqrt(std::max(0.0, r[static_cast<size_t>(sum)].range.hi));
  } else if (d.op == Op::clamp && g.node(d.args[0]).op == Op::norm) {  // clamp(sqrt(dot)) fused
    sum = d.args[0];
    lo = d.bounds.lo;
    hi = d.bounds.hi;
    unclamped_hi = r[static_cast<size_t>(sum)].range.hi;
  } else if (d.op == Op::sqrt && g.node(d.args[0]).op == Op::clamp) {
    const Node& c = g.node(d.args[0]);
    sum = c.args[0];
    lo = c.bounds.lo;
    hi = c.bounds.hi;
    unclamped_hi = r[static_cast<size_t>(sum)].range.hi;
  } else if (d.op == Op::sqrt && g.node(d.args[0]).op == Op::dot && g.node(d.args[0]).bounds.bounded()) {
    const Node& c = g.node(d.args[0]);  // sqrt(clamp(dot)): the clamp is the dot's own saturation
    sum = d.args[0];
    lo = c.bounds.lo;
    hi = c.bounds.hi;
    unclamped_hi = dot_range(c, r).hi;
  } else {
    return false;
  }
  bool found = false;
  return lo > 0.0 && unclamped_hi <= hi && sum_of_squares_with(g, sum, n.args[0], found) && found;
}

// select(u < v, a, b): a branch is taken only where its condition holds, so a branch that
// is u or v itself is bounded by the other side: when taken, a = u < v, a = v > u; b = u >= v,
// b = v <= u. (Saturations written as selects thus get their exact range.)
Interval select_range(const Graph& g, const Node& n, const std::vector<NodeRange>& r) {
  const auto range = [&](int id) { return r[static_cast<size_t>(id)].range; };
  Interval a = range(n.args[1]), b = range(n.args[2]);
  const Node& c = g.node(n.args[0]);
  if (c.op == Op::less) {
    const int u = c.args[0], v = c.args[1];
    const double inf = std::numeric_limits<double>::infinity();
    if (n.args[1] == u) a = intersect(a, Interval{-inf, range(v).hi});
    if (n.args[1] == v) a = intersect(a, Interval{range(u).lo, inf});
    if (n.args[2] == u) b = intersect(b, Interval{range(v).lo, inf});
    if (n.args[2] == v) b = intersect(b, Interval{-inf, range(u).hi});
    if (!(a.lo <= a.hi)) return range(n.args[2]);  // that branch is never taken
    if (!(b.lo <= b.hi)) return range(n.args[1]);
  }
  return hull(a, b);
}


NodeRange propagate(const Graph& g, const Node& n, const std::vector<NodeRange>& r) {
  const auto arg = [&](size_t i) { return r[static_cast<size_t>(n.args[i])].range; };
  switch (n.op) {
    case Op::input:
    case Op::state: return {n.bounds, RangeSource::declared};
    case Op::constant: return {Interval::point(n.value), RangeSource::declared};
    case Op::add: return {arg(0) + arg(1), RangeSource::interval};
    case Op::sub: return {arg(0) - arg(1), RangeSource::interval};
    case Op::mul:
      if (n.args[0] == n.args[1]) return {square_range(arg(0)), RangeSource::interval};
      return {arg(0) * arg(1), RangeSource::interval};
    case Op::neg: return {-arg(0), RangeSource::interval};
    case Op::dot: {
      const Interval sum = dot_range(n, r);
      if (!n.bounds.bounded()) return {sum, RangeSource::interval};
      const Interval both = intersect(sum, n.bounds);
      return {both.lo <= both.hi ? both : n.bounds, RangeSource::clamp};
    }
    case Op::div:
      // One ulp-scale slack: the fixed-point norm rounds and may come out a little short.
      if (is_quotient_by_norm(g, n, r)) return {intersect(divide(arg(0), arg(1)), Interval{-1.0 - 1e-6, 1.0 + 1e-6}), RangeSource::interval};
      return {divide(arg(0), arg(1)), RangeSource::interval};
    case Op::sqrt: return {square_root(arg(0)), RangeSource::interval};
    case Op::norm: return {square_root(dot_range(n, r)), RangeSource::interval};
    case Op::atan2: return {Interval{-kPi, kPi}, RangeSource::function};
    case Op::asin: return {Interval{-kPi / 2, kPi / 2}, RangeSource::function};
    case Op::sin: return {sine_range(arg(0), 0.0), RangeSource::function};
    case Op::cos: return {sine_range(arg(0), kPi / 2), RangeSource::function};
    case Op::clamp: {
      const Interval both = intersect(arg(0), n.bounds);
      return {both.lo <= both.hi ? both : n.bounds, RangeSource::clamp};
    }
    case Op::select: return {select_range(g, n, r), RangeSource::interval};
    case Op::less:
    case Op::logical_and:
    case Op::logical_or:
    case Op::logical_not: return {Interval{0.0, 1.0}, RangeSource::interval};
  }
  throw std::logic_error("analyse_ranges: unknown op");
}

}  // namespace

std::vector<NodeRange> current_intervals(const Graph& graph) {
  std::vector<NodeRange> ranges(graph.nodes().size());
  for (size_t id = 0; id < graph.nodes().size(); ++id) ranges[id] = propagate(graph, graph.nodes()[id], ranges);
  return ranges;
}

namespace {

bool is_leaf(const Node& n) {
  return n.op == Op::input || n.op == Op::state || n.op == Op::constant || n.op == Op::clamp || is_boolean(n.op) || n.flag;
}

// The nodes the targets depend on down to the leaves (inputs, states, constants, clamps,
// booleans), in id (topological) order; the leaves that vary come out separately.
void cone_of(const Graph& g, const std::vector<int>& targets, std::vector<int>& inner, std::vector<int>& variables) {
  std::vector<char> seen(g.nodes().size(), 0);
  std::vector<int> stack(targets.begin(), targets.end());
  while (!stack.empty()) {
    const int id = stack.back();
    stack.pop_back();
    if (seen[static_cast<size_t>(id)]) continue;
    seen[static_cast<size_t>(id)] = 1;
    const Node& n = g.node(id);
    if (is_leaf(n)) {
      if (n.op != Op::constant && !is_boolean(n.op) && !n.flag) variables.push_back(id);
      continue;
    }
    for (int a : n.args) stack.push_back(a);
  }
  for (size_t id = 0; id < seen.size(); ++id)
    if (seen[id] && !is_leaf(g.nodes()[id])) inner.push_back(static_cast<int>(id));
  std::sort(variables.begin(), variables.end());
}

}  // namespace

std::vector<Interval> subdivided_intervals(const Graph& graph, const std::vector<int>& targets, int max_boxes) {
  std::vector<NodeRange> base = current_intervals(graph);
  std::vector<int> inner, variables;
  cone_of(graph, targets, inner, variables);
  const int d = static_cast<int>(variables.size());
  int splits = 1;
  while (d > 0 && std::pow(static_cast<double>(splits + 1), d) <= max_boxes) ++splits;
  std::vector<Interval> hulls(graph.nodes().size(), Interval{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()});
  std::vector<NodeRange> box = base;
  std::vector<int> index(static_cast<size_t>(d), 0);
  for (;;) {
    for (int v = 0; v < d; ++v) {
      const Interval whole = base[static_cast<size_t>(variables[static_cast<size_t>(v)])].range;
      const double width = (whole.hi - whole.lo) / splits;
      const int k = index[static_cast<size_t>(v)];
      // The outer ends exactly; inner cut points shared by neighbouring boxes.
      box[static_cast<size_t>(variables[static_cast<size_t>(v)])].range =
          Interval{k == 0 ? whole.lo : whole.lo + k * width, k == splits - 1 ? whole.hi : whole.lo + (k + 1) * width};
    }
    for (const int id : inner) {
      box[static_cast<size_t>(id)] = propagate(graph, graph.node(id), box);
      hulls[static_cast<size_t>(id)] = hull(hulls[static_cast<size_t>(id)], box[static_cast<size_t>(id)].range);
    }
    int v = 0;
    while (v < d && ++index[static_cast<size_t>(v)] == splits) index[static_cast<size_t>(v++)] = 0;
    if (v == d) break;
  }
  std::vector<Interval> out(graph.nodes().size());
  for (size_t id = 0; id < out.size(); ++id) {
    out[id] = base[id].range;
    if (hulls[id].lo <= hulls[id].hi) out[id] = intersect(out[id], hulls[id]);
  }
  return out;
}

std::vector<int> nodes_needing_profiles(const Graph& graph) {
  std::vector<NodeRange> ranges(graph.nodes().size());
  std::vector<int> needing;
  for (const int live : graph.live_nodes()) {
    const size_t id = static_cast<size_t>(live);
    NodeRange r = propagate(graph, graph.nodes()[id], ranges);
    if (!r.range.bounded() || std::isnan(r.range.lo) || std::isnan(r.range.hi)) {
      needing.push_back(live);
      r = {Interval{-1.0, 1.0}, RangeSource::profile};  // stands for its profiled bound
    }
    ranges[id] = r;
  }
  return needing;
}

std::vector<NodeRange> analyse_ranges(const Graph& graph, const ProfileBounds& profiles) {
  std::vector<NodeRange> ranges(graph.nodes().size());
  for (const int live : graph.live_nodes()) {
    const size_t id = static_cast<size_t>(live);
    NodeRange r = propagate(graph, graph.nodes()[id], ranges);
    if (!r.range.bounded() || std::isnan(r.range.lo) || std::isnan(r.range.hi)) {
      const std::string label = label_of(graph, static_cast<int>(id));
      const auto profile = profiles.find(label);
      if (profile == profiles.end())
        throw std::runtime_error("range analysis: node " + label + " (" + to_string(graph.nodes()[id].op) +
                                 ") has an unbounded interval and no profiled bound; record one over logs with "
                                 "`mpo profile --config FILE --log LOG` (codegen/profiles/<config>.csv)");
      r = {profile->second, RangeSource::profile};
    }
    ranges[id] = r;
  }
  return ranges;
}

}  // namespace mpo::ir
