// The init function's graph (issue 3, stage 6: `init(State*, const Inputs*)`): alignment
// at rest from one sample (eq. 65-67 corrected, as model/measurements/alignment.cpp) and
// every other state word at its start value, as outputs named by the state they set.
// The rules where the reference throws or has no value:
// - accelerometer invalid: level (roll = pitch = 0); outside the gate: its angles anyway
//   (the best tilt there is; the firmware decides whether the vehicle is at rest);
// - magnetometer invalid or its horizontal component zero: heading 0 (as the reference);
// - Euler pitch clamped to the pitch limit (the state's range).
#pragma once

#include <string>
#include <vector>

#include "codegen/ir/graph.hpp"
#include "model/config/config.hpp"

namespace mpo::ir {

// g: an empty graph; attitude_states: q1..q4 or phi, theta, psi. Adds one output per
// state of the step: the attitude, "gps_engaged" = 0, "gyro_held_*" = 0, and for the EKF
// P0 as M0 = c0 P0 and its scale c0 ("ekf_M_i_j", "ekf_scale"; DESIGN.md 5.4).
void build_alignment_graph(Graph& g, const EstimatorConfig& config, const std::vector<std::string>& attitude_states);

}  // namespace mpo::ir
