// The MPO gain in the dataflow graph: the reduced symmetric form of DESIGN.md 5.3, the
// same recursions as the reference (model/estimators/mpo_gain.cpp), with the constant
// Laguerre inner products L(i)^T R_L^-1 L(i') computed here by the generator and only the
// 3 Np x 3 Np Cholesky solve left to the step (issue 3, stage 2).
#pragma once

#include <vector>

#include "codegen/step/node_matrix.hpp"
#include "model/core/types.hpp"
#include "model/estimators/mpo_gain.hpp"

namespace mpo::ir {

struct GainGraphInput {
  NodeMatrix F_d;            // n x n at x(k), w(k)
  NodeMatrix G_d;            // n x w (w = 3 gyro axes, 6 with bias states)
  std::vector<int> active;   // p boolean nodes (H = [I 0], a skipped channel contributes nothing)
};

// L_o (n x p). The Cholesky pivots of M are clamped to [1/2, their interval's upper end]:
// M = I + (PSD) has eigenvalues >= 1, so every pivot is >= 1 in exact arithmetic and the
// clamp never acts (it would count).
// Q: one weight per column of G_d.
NodeMatrix mpo_reduced_gain(Graph& g, const MpoGain& gain, const VecX& Q, const GainGraphInput& in);

}  // namespace mpo::ir
