// The paper's forms with gyro-bias states in the dataflow graph (issue 6; the reference is
// model/estimators/bias_states.hpp and AttitudeEstimator): states "bias_x/y/z" (body,
// rad/s, held within the configured bias_limit), the augmented gain problem's F and G as nodes, and
// the bias rows of the correction.
#pragma once

#include "codegen/step/node_matrix.hpp"
#include "model/config/config.hpp"

namespace mpo::ir {

// The three bias states, 3 x 1.
NodeMatrix bias_state_nodes(Graph& g, const EstimatorConfig& c);
// [[F_d, -G_d], [0, I]] and [[G_d, 0], [0, I]].
NodeMatrix bias_augmented_transition_nodes(Graph& g, const NodeMatrix& F_d, const NodeMatrix& G_d);
NodeMatrix bias_augmented_input_nodes(Graph& g, const NodeMatrix& G_d);
// b(k+1) = b + L_b e, each held within bias_limit (AttitudeEstimator::correct_bias); L_b
// is the gain's last three rows. Writes the states.
void update_bias_states(Graph& g, const EstimatorConfig& c, const NodeMatrix& b, const NodeMatrix& L,
                        const NodeMatrix& e);

}  // namespace mpo::ir
