#include "codegen/step/alignment_graph.hpp"

#include "codegen/step/angle_nodes.hpp"
#include "codegen/step/ekf_gain_graph.hpp"
#include "codegen/step/measurement_graph.hpp"
#include "codegen/step/step_inputs.hpp"
#include "model/estimators/bias_states.hpp"

namespace mpo::ir {

void build_alignment_graph(Graph& g, const EstimatorConfig& config, const std::vector<std::string>& attitude_states) {
  const MeasurementParams& mp = config.measurement;
  const StepInputs in = make_step_inputs(g, config);
  const AccelAngles acc = accel_angles(g, mp, in.accel);  // at rest: no eq. 18
  const int zero = g.constant(0.0);
  const int roll = g.select(in.accel_valid, acc.roll, zero);     // phi0, eq. 66 corrected
  const int pitch = g.select(in.accel_valid, acc.pitch, zero);   // theta0, eq. 65 corrected
  const MagneticHeading heading = magnetic_heading_node(g, mp, roll, pitch, in.mag);  // psi0, eq. 67
  const int heading_valid = g.logical_and(in.mag_valid, g.logical_not(heading.field_vanishes));
  const int yaw = g.select(heading_valid, wrap_pi_node(g, heading.psi), zero);

  NodeMatrix q0;
  if (config.form == Form::quat) {
    q0 = quaternion_of_euler(g, roll, pitch, yaw);  // eq. 12 corrected
    for (int i = 0; i < 4; ++i) g.output(attitude_states[static_cast<size_t>(i)], q0(i, 0));
  } else {
    const double limit = mp.pitch_limit;
    g.output(attitude_states[0], roll);
    g.output(attitude_states[1], g.clamp(pitch, Interval{-limit, limit}));
    g.output(attitude_states[2], yaw);
  }
  g.output("gps_engaged", zero);
  for (const char* axis : {"x", "y", "z"}) g.output(std::string("gyro_held_") + axis, zero);
  if (has_bias_states(config))  // bias states start at zero (AttitudeEstimator::init)
    for (const char* axis : {"x", "y", "z"}) g.output(std::string("bias_") + axis, zero);
  if (config.kind == EstimatorKind::ekf) {
    const EkfGraphParams p = ekf_graph_params(config);
    const NodeMatrix M0 = ekf_initial_covariance(g, p, q0);
    for (int i = 0; i < M0.rows; ++i)
      for (int j = i; j < M0.cols; ++j) g.output(ekf_M_state_name(p.prefix, i, j), M0(i, j));
    g.output(ekf_scale_state_name(p.prefix), g.constant(ekf_initial_scale(p, config.form == Form::quat)));
  }
}

}  // namespace mpo::ir
