// Parts of the step graph that both the paper's steps (step_graph.cpp) and the vector
// observation model's (vector_step_graph.cpp) use.
#pragma once

#include "codegen/step/step_inputs.hpp"
#include "codegen/symbolic/kinematics_model.hpp"

namespace mpo::ir {

// The gyro rate the prediction uses: the sample when valid, else the last good one (the
// states "gyro_held_*"), DESIGN.md 5.2 and issue 5's fault handling.
NodeMatrix held_gyro(Graph& g, const EstimatorConfig& c, const StepInputs& in);

struct Kinematics {
  NodeMatrix f, F_d, G_d;
};

// f(x, w), F_d and G_d of the GiNaC model at the nodes x and w.
Kinematics kinematics(Graph& g, const symbolic::SymbolicModel& model, const NodeMatrix& x, const NodeMatrix& w);

}  // namespace mpo::ir
