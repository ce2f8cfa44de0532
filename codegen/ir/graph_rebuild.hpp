// One node of a graph rebuilt in another through the public builder (codegen/ir/graph.hpp),
// its arguments already mapped to the new graph's ids. The builder's identities and
// fusions apply again (x * 0 = 0, sqrt of a dot is a norm, a clamped dot saturates), so a
// rewrite pass changes what it means to and the rest follows. Used by the sum-of-products
// fusion (fuse_products.hpp) and the mutation tests (verification/tests/graph_rewrite.hpp).
#pragma once

#include <functional>
#include <vector>

#include "codegen/ir/graph.hpp"

namespace mpo::ir {

int rebuild_node(Graph& out, const Node& n, const std::vector<int>& mapped_args);

// A graph rebuilt node by node, and where each node of the original went.
struct RebuiltGraph {
  Graph graph;
  std::vector<int> mapped;  // original node id -> id in `graph` (-1: not rebuilt)
};

// The id in `out` of original node `id`, given the ids of the nodes rebuilt before it.
using NodeRule = std::function<int(Graph& out, int id, const std::vector<int>& mapped)>;

// Every input and state of g (so the state vector is unchanged) and every live node, in
// construction order (arguments first), rebuilt into a new graph by `rule`; then g's outputs
// and state updates, mapped. The one loop of every graph rewrite: the sum-of-products
// fusion, its compaction, the mutation tests' zeroed nodes.
RebuiltGraph rebuild_graph(const Graph& g, const NodeRule& rule);

// The rule that rebuilds each node as it is (rebuild_node on the mapped arguments).
int rebuild_unchanged(Graph& out, const Node& n, const std::vector<int>& mapped);

}  // namespace mpo::ir
