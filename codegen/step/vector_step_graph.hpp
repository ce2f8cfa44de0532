// The vector observation model's step (issue 6) in the dataflow graph, rule for rule as
// the reference's VectorObserver (model/estimators/vector_observer.cpp): the rest
// detector, the accelerometer low-passed in the nav frame, the magnetometer's horizontal
// heading with the disturbance hold, the constant gains of vector_gain.hpp as constants,
// the bias states and the quaternion prediction of the GiNaC model at w - b.
#pragma once

#include "codegen/step/step_graph.hpp"

namespace mpo::ir {

void vector_step(StepGraph& s, const EstimatorConfig& config);
// The init graph's outputs for the vector model's own states (the attitude comes from the
// common alignment, build_alignment_graph).
void build_vector_alignment(Graph& init, const EstimatorConfig& config);

}  // namespace mpo::ir
