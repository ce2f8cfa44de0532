#include "codegen/step/bias_state_nodes.hpp"

#include <string>
#include <vector>

#include "codegen/step/angle_nodes.hpp"
#include "model/estimators/bias_states.hpp"

namespace mpo::ir {

namespace {

const char* const kBiasStates[] = {"bias_x", "bias_y", "bias_z"};

}  // namespace

NodeMatrix bias_state_nodes(Graph& g, const EstimatorConfig& c) {
  const double limit = bias_limit(c);
  NodeMatrix b = constant_matrix(g, 3, 1, 0.0);
  for (int i = 0; i < 3; ++i) b(i, 0) = g.state(kBiasStates[i], Interval{-limit, limit});
  return b;
}

NodeMatrix bias_augmented_transition_nodes(Graph& g, const NodeMatrix& F_d, const NodeMatrix& G_d) {
  const int n = F_d.rows;
  NodeMatrix F = identity_matrix(g, n + 3);
  set_block(F, 0, 0, F_d);
  for (int r = 0; r < n; ++r)
    for (int j = 0; j < 3; ++j) F(r, n + j) = g.neg(G_d(r, j));
  return F;
}

NodeMatrix bias_augmented_input_nodes(Graph& g, const NodeMatrix& G_d) {
  const int n = G_d.rows;
  NodeMatrix G = constant_matrix(g, n + 3, 6, 0.0);
  set_block(G, 0, 0, G_d);
  for (int j = 0; j < 3; ++j) G(n + j, 3 + j) = g.constant(1.0);
  return G;
}

void update_bias_states(Graph& g, const EstimatorConfig& c, const NodeMatrix& b, const NodeMatrix& L,
                        const NodeMatrix& e) {
  const double limit = bias_limit(c);
  const int n = L.rows - 3;
  const int one = g.constant(1.0);
  for (int i = 0; i < 3; ++i) {
    // The sum accumulated exactly and rounded once (a MAC chain).
    std::vector<DotTerm> terms{DotTerm{b(i, 0), one, false}};
    for (int j = 0; j < L.cols; ++j) terms.push_back(DotTerm{L(n + i, j), e(j, 0), false});
    const int next = g.dot(terms);
    g.state_update(kBiasStates[i], limit_node(g, next, -limit, limit));
  }
}

}  // namespace mpo::ir
