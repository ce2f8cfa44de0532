// The measurement y(k) of the step contract (DESIGN.md 5.2 items 2-5 and 5.6) in the
// dataflow graph, rule for rule as the reference's MeasurementBuilder
// (model/measurements/measurement.cpp and README.md there).
#pragma once

#include <array>

#include "codegen/step/step_inputs.hpp"

namespace mpo::ir {

struct MeasurementNodes {
  NodeMatrix euler;                 // 3 x 1: phi_acc, theta_acc, psi_meas in (-pi, pi]
  std::array<int, 3> euler_active{};
  NodeMatrix quat;                  // 4 x 1, sign rule applied
  int quat_active = -1;
  int accel_used = -1;
  int gps_in_use = -1;              // also the next value of the state "gps_engaged"
  int heading_used = -1;
};

// Item 2: roll and pitch from the accelerometer (eq. 70-71 corrected), the gate's test.
struct AccelAngles {
  NodeMatrix f_gate;  // f with each component saturated a little beyond the gate
  int norm = -1, roll = -1, pitch = -1, in_gate = -1;
};
AccelAngles accel_angles(Graph& g, const MeasurementParams& params, const NodeMatrix& f);

// Items 3-4: the true heading from the magnetometer tilt-compensated with roll and pitch.
struct MagneticHeading {
  int psi = -1;             // [0, 2 pi)
  int field_vanishes = -1;  // the horizontal component is exactly zero
};
MagneticHeading magnetic_heading_node(Graph& g, const MeasurementParams& params, int roll, int pitch, const NodeMatrix& mag);

// q: the estimate x(k) as a unit quaternion (4 x 1 nodes).
MeasurementNodes build_measurement(Graph& g, const EstimatorConfig& config, const StepInputs& in, const NodeMatrix& q);

// Euler angles of a unit quaternion by eq. 13 (the reference's eq. 14 band is 1e-6 rad).
std::array<int, 3> euler_of_quaternion(Graph& g, const NodeMatrix& q);
// Building blocks the vector observation model's step shares (vector_step_graph.cpp):
// a . b as one exact dot, a x b, C_b^n of a unit quaternion (eq. 10, entries clamped to
// [-1, 1]), and the GPS-course switch with its hysteresis state "gps_engaged".
int dot3_node(Graph& g, const NodeMatrix& a, const NodeMatrix& b);
NodeMatrix cross_nodes(Graph& g, const NodeMatrix& a, const NodeMatrix& b);
NodeMatrix dcm_nodes(Graph& g, const NodeMatrix& q);
int gps_switch_node(Graph& g, const EstimatorConfig& config, const StepInputs& in);

// Eq. 12 corrected (DESIGN.md 5.1).
NodeMatrix quaternion_of_euler(Graph& g, int roll, int pitch, int yaw);

}  // namespace mpo::ir
