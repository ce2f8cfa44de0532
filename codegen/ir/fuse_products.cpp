#include "codegen/ir/fuse_products.hpp"

#include <stdexcept>

#include "codegen/ir/graph_rebuild.hpp"

namespace mpo::ir {

namespace {

bool is_sum(Op op) { return op == Op::add || op == Op::sub; }

class SumFusion {
 public:
  SumFusion(const Graph& g, const std::set<int>& keep)
      : g_(g), uses_(g.nodes().size(), 0), only_summed_(g.nodes().size(), true), pinned_(g.nodes().size(), false) {
    for (const int id : g.live_nodes())
      for (const int a : g.node(id).args) {
        ++uses_[static_cast<size_t>(a)];
        if (!is_sum(g.node(id).op)) only_summed_[static_cast<size_t>(a)] = false;
      }
    for (const auto& root : g.outputs()) pinned_[static_cast<size_t>(root.second)] = true;
    for (const auto& root : g.state_updates()) pinned_[static_cast<size_t>(root.second)] = true;
    for (const int id : keep) pinned_[static_cast<size_t>(id)] = true;
  }

  // Every input, state and live node rebuilt (rebuild_graph); a sum with a product among
  // its absorbed operands becomes a dot.
  RebuiltGraph run() const {
    return rebuild_graph(g_, [this](Graph& out, int id, const std::vector<int>& m) {
      return is_sum(g_.node(id).op) ? fused_sum(out, m, id) : rebuild_unchanged(out, g_.node(id), m);
    });
  }

 private:
  // An operand used once (and by nothing that must keep it) is absorbed. A shared product
  // is too when every use is a sum: each of them then multiplies again (one multiply)
  // instead of rounding a word of its own (about six instructions on x86, more on a
  // 32-bit core). Any other shared operand keeps its word: it would be computed twice.
  bool absorbable(int id) const {
    const size_t k = static_cast<size_t>(id);
    if (pinned_[k]) return false;
    const Node& n = g_.node(id);
    if (n.op == Op::mul && only_summed_[k]) return true;
    const bool product_or_sum =
        n.op == Op::mul || n.op == Op::neg || is_sum(n.op) || (n.op == Op::dot && !n.bounds.bounded());
    return product_or_sum && uses_[k] == 1;
  }

  static int mapped(const std::vector<int>& m, int id) {
    const int to = m[static_cast<size_t>(id)];
    if (to < 0) throw std::logic_error("fuse_sums_of_products: an argument was not rebuilt");
    return to;
  }

  // The terms of node `id` with sign `minus`, expanding absorbed operands.
  void collect(Graph& out, const std::vector<int>& m, int id, bool minus, bool top, std::vector<DotTerm>& terms,
               bool& has_product) const {
    const Node& n = g_.node(id);
    if (top || absorbable(id)) {
      switch (n.op) {
        case Op::add:
          collect(out, m, n.args[0], minus, false, terms, has_product);
          collect(out, m, n.args[1], minus, false, terms, has_product);
          return;
        case Op::sub:
          collect(out, m, n.args[0], minus, false, terms, has_product);
          collect(out, m, n.args[1], !minus, false, terms, has_product);
          return;
        case Op::neg: collect(out, m, n.args[0], !minus, false, terms, has_product); return;
        case Op::mul:
          terms.push_back(DotTerm{mapped(m, n.args[0]), mapped(m, n.args[1]), minus});
          has_product = true;
          return;
        case Op::dot:
          for (size_t k = 0; k + 1 < n.args.size(); k += 2)
            terms.push_back(DotTerm{mapped(m, n.args[k]), mapped(m, n.args[k + 1]), minus != (n.name[k / 2] == '-')});
          has_product = true;
          return;
        default: break;
      }
    }
    terms.push_back(DotTerm{mapped(m, id), out.constant(1.0), minus});
  }

  int fused_sum(Graph& out, const std::vector<int>& m, int id) const {
    std::vector<DotTerm> terms;
    bool has_product = false;
    collect(out, m, id, false, true, terms, has_product);
    if (!has_product) return rebuild_unchanged(out, g_.node(id), m);
    return out.dot(terms);
  }

  const Graph& g_;
  std::vector<int> uses_;          // uses by live nodes
  std::vector<bool> only_summed_;  // every live use is a sum's operand
  std::vector<bool> pinned_;       // a root or kept: never absorbed
};

// The live part of `fused` only (absorbed operands were rebuilt before their consumer
// absorbed them and are dead now), with the ids composed.
FusedGraph compacted(const RebuiltGraph& fused, const Graph& original) {
  const RebuiltGraph live = rebuild_graph(fused.graph, [&fused](Graph& out, int id, const std::vector<int>& m) {
    return rebuild_unchanged(out, fused.graph.node(id), m);
  });
  FusedGraph out{live.graph, std::vector<int>(original.nodes().size(), -1)};
  for (size_t id = 0; id < fused.mapped.size(); ++id)
    if (fused.mapped[id] >= 0) out.mapped[id] = live.mapped[static_cast<size_t>(fused.mapped[id])];
  return out;
}

}  // namespace

FusedGraph fuse_sums_of_products(const Graph& g, const std::set<int>& keep) {
  return compacted(SumFusion(g, keep).run(), g);
}

}  // namespace mpo::ir
