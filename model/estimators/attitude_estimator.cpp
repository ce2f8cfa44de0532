#include "model/estimators/attitude_estimator.hpp"

#include <algorithm>
#include <stdexcept>

#include "model/estimators/bias_states.hpp"
#include "model/estimators/ekf_bounds.hpp"
#include "model/core/angles.hpp"
#include "model/kinematics/euler_kinematics.hpp"
#include "model/kinematics/quaternion_kinematics.hpp"
#include "model/measurements/alignment.hpp"
#include "model/measurements/body_inputs.hpp"
#include "model/rotations/rotations.hpp"

namespace mpo {

namespace {

int channel_count(Form form) { return form == Form::quat ? 4 : 3; }

}  // namespace

AttitudeEstimator::AttitudeEstimator(const EstimatorConfig& config) : config_(config), builder_(config) {
  if (config_.model == ObservationModel::vector)
    vector_.emplace(config_);
  else if (config_.kind == EstimatorKind::mpo)
    mpo_.emplace(make_mpo_gain(config_));
  continuous_state_names_ = make_continuous_state_names();
}

void AttitudeEstimator::init(const SensorCounts& raw_first) {
  const SensorCounts first = declared_range_counts(raw_first, config_.sensor);
  const BodyInputs in = body_inputs(first, config_);
  const Quat aligned = align_at_rest(in, config_.measurement).quat;
  if (vector_) {
    vector_->init(first, aligned);  // the vector observer keeps its own attitude
    return;
  }
  init(aligned);
}

void AttitudeEstimator::init(const Quat& attitude) {
  if (vector_) {
    const SensorCounts none;  // no sample: the low-pass starts at 1 g down, the field reference unset
    vector_->init(none, attitude);  // VectorObserver::init normalizes
    return;
  }
  q_ = attitude.normalized();
  x_ = euler_from_quat(q_);
  builder_.reset();
  last_good_gyro_.setZero();
  b_.setZero();
  if (config_.kind == EstimatorKind::ekf) make_ekf();
}

// P0 from the stated roll, pitch, yaw uncertainties (DESIGN.md 5.4); for the quaternion
// they are mapped through G(q0) of eq. 64, since a small rotation dtheta moves q by G dtheta.
// Bias states ([ekf] bias) start at zero with variance P0_bias^2, uncorrelated.
void AttitudeEstimator::make_ekf() {
  const EkfBounds bounds = ekf_bounds(config_);
  const Vec3& variance = bounds.initial_variance;  // sigma^2 capped (ekf_bounds.hpp)
  const bool quat = config_.form == Form::quat;
  const int n = channel_count(config_.form);
  MatX P0 = MatX::Zero(n + bounds.bias_states, n + bounds.bias_states);
  if (quat) {
    const Eigen::Matrix<double, 4, 3> G = quat_input_jacobian(q_);
    P0.topLeftCorner(4, 4) = G * variance.asDiagonal() * G.transpose();
  } else {
    P0.topLeftCorner(3, 3) = variance.asDiagonal();
  }
  P0.bottomRightCorner(bounds.bias_states, bounds.bias_states).diagonal().setConstant(bounds.initial_bias_variance);
  ekf_.emplace(P0, quat ? config_.ekf.R_quat : config_.ekf.R_euler, bounds.p_min, bounds.p_max);
}

Quat AttitudeEstimator::attitude() const {
  if (vector_) return vector_->attitude();
  return config_.form == Form::quat ? q_ : quat_from_euler(x_);
}

Euler AttitudeEstimator::euler() const { return config_.form == Form::quat ? euler_from_quat(attitude()) : x_; }

GainProblem AttitudeEstimator::gain_problem(const MatX& F_d, const MatX& G_d, const Measurement& m) const {
  const int p = channel_count(config_.form);
  const std::vector<bool> active(static_cast<size_t>(p), m.quat_active);
  GainProblem problem = has_bias_states(config_)
                            ? GainProblem{bias_augmented_transition(F_d, G_d), bias_augmented_input(G_d),
                                          bias_augmented_weights(config_), bias_augmented_measurement(p), active}
                            : GainProblem{F_d, G_d, config_.kind == EstimatorKind::mpo ? config_.mpo.Q : config_.ekf.Q,
                                          MatX::Identity(p, p), active};
  if (config_.form == Form::euler)
    for (int j = 0; j < 3; ++j) problem.active[static_cast<size_t>(j)] = m.euler_active[static_cast<size_t>(j)];
  return problem;
}

MatX AttitudeEstimator::gain(const GainProblem& problem) {
  if (ekf_) return ekf_->update(problem);
  return config_.mpo.gain_form == GainForm::literal ? mpo_->literal(problem) : mpo_->reduced(problem);
}

void AttitudeEstimator::step(const SensorCounts& raw_counts) {
  const SensorCounts counts = declared_range_counts(raw_counts, config_.sensor);
  if (vector_) {
    vector_->step(counts);
    const VectorDiagnostics& v = vector_->diagnostics();
    diagnostics_.measurement.heading_source = v.heading_source;
    diagnostics_.measurement.accel_used = v.accel_used;
    if (spectral_radius_enabled_) diagnostics_.spectral_radius = vector_spectral_radius(config_, vector_->gain());
    return;
  }
  const BodyInputs in = body_inputs(counts, config_);
  diagnostics_.gyro_held = !in.gyro_valid;
  if (in.gyro_valid) last_good_gyro_ = in.gyro;
  const Measurement m = builder_.build(counts, attitude());
  diagnostics_.measurement = m;
  if (config_.form == Form::quat)
    step_quaternion(last_good_gyro_, m);
  else
    step_euler(last_good_gyro_, m);
}

// b += L_b e, each bias held within bias_limit (an algorithmic limit, as the step's).
void AttitudeEstimator::correct_bias(const MatX& L_o, const VecX& innovation) {
  if (!has_bias_states(config_)) return;
  const Vec3 next = b_ + L_o.bottomRows(kBiasStates) * innovation;
  const double limit = bias_limit(config_);
  for (int i = 0; i < 3; ++i) b_(i) = std::max(-limit, std::min(limit, next(i)));
}

void AttitudeEstimator::step_quaternion(const Vec3& w, const Measurement& m) {
  const QuatTransition t = quat_transition(q_, w - b_, config_.sample_period());
  const GainProblem problem = gain_problem(t.F_d, t.G_d, m);
  const MatX L_o = gain(problem);
  const Vec4 innovation = m.quat_active ? Vec4(m.quat - q_) : Vec4::Zero();
  const Quat prediction = t.F_d * q_;
  diagnostics_.F_d = problem.F_d;
  diagnostics_.L_o = L_o;
  diagnostics_.H_active = problem.H_active();
  if (spectral_radius_enabled_)
    diagnostics_.spectral_radius = spectral_radius(problem.F_d, L_o, diagnostics_.H_active, &prediction);
  q_ = (prediction + L_o.topRows(4) * innovation).normalized();  // eq. 7
  correct_bias(L_o, innovation);
}

void AttitudeEstimator::step_euler(const Vec3& w, const Measurement& m) {
  const EulerTransition t = euler_transition(x_, w - b_, config_.sample_period(), config_.measurement.pitch_limit);
  const GainProblem problem = gain_problem(t.F_d, t.G_d, m);
  const MatX L_o = gain(problem);
  Vec3 innovation = Vec3::Zero();
  const Vec3 x = to_vector(x_);
  for (int j = 0; j < 3; ++j)
    if (m.euler_active[static_cast<size_t>(j)]) innovation(j) = m.euler(j) - x(j);
  innovation(0) = wrap_pi(innovation(0));
  innovation(2) = wrap_pi(innovation(2));  // heading innovations wrapped (step contract item 7)
  diagnostics_.F_d = problem.F_d;
  diagnostics_.L_o = L_o;
  diagnostics_.H_active = problem.H_active();
  if (spectral_radius_enabled_)
    diagnostics_.spectral_radius = spectral_radius(problem.F_d, L_o, diagnostics_.H_active, nullptr);
  const Vec3 next = to_vector(t.next) + L_o.topRows(3) * innovation;
  correct_bias(L_o, innovation);
  const double limit = config_.measurement.pitch_limit;
  x_ = Euler{wrap_pi(next(0)), std::max(-limit, std::min(limit, next(1))), wrap_pi(next(2))};
}

// DESIGN.md 5.6: the quaternion norm direction is never corrected (eq. 7 removes it), so
// the radius is taken of (I - q q^T)(F_d - L_o H) with q the normalized prediction.
double AttitudeEstimator::spectral_radius(const MatX& F_d, const MatX& L_o, const MatX& H, const Quat* prediction) const {
  MatX closed_loop = F_d - L_o * H;
  if (prediction) {
    const Quat q = prediction->normalized();
    MatX projection = MatX::Identity(closed_loop.rows(), closed_loop.cols());
    projection.topLeftCorner(4, 4) -= q * q.transpose();  // the bias states, if any, unprojected
    closed_loop = projection * closed_loop;
  }
  return Eigen::EigenSolver<MatX>(closed_loop, false).eigenvalues().cwiseAbs().maxCoeff();
}

std::vector<std::string> AttitudeEstimator::make_continuous_state_names() const {
  std::vector<std::string> names;
  if (config_.form == Form::quat || vector_)
    names = {"q1", "q2", "q3", "q4"};
  else
    names = {"phi", "theta", "psi"};
  if (vector_ || has_bias_states(config_)) names.insert(names.end(), {"bias_x", "bias_y", "bias_z"});
  if (vector_) names.insert(names.end(), {"accel_lp_x", "accel_lp_y", "accel_lp_z"});
  return names;
}

void AttitudeEstimator::perturb_continuous_state(const std::vector<double>& delta) {
  if (delta.size() != continuous_state_names_.size())
    throw std::invalid_argument("perturb_continuous_state: " + std::to_string(delta.size()) + " deltas for " +
                                std::to_string(continuous_state_names_.size()) + " states");
  if (vector_) {
    vector_->perturb(Vec4(delta[0], delta[1], delta[2], delta[3]), Vec3(delta[4], delta[5], delta[6]),
                     Vec3(delta[7], delta[8], delta[9]));
    return;
  }
  std::size_t next = 0;
  if (config_.form == Form::quat) {
    q_ = (q_ + Vec4(delta[0], delta[1], delta[2], delta[3])).normalized();
    next = 4;
  } else {
    const double limit = config_.measurement.pitch_limit;
    x_ = Euler{wrap_pi(x_.roll + delta[0]), std::max(-limit, std::min(limit, x_.pitch + delta[1])),
               wrap_pi(x_.yaw + delta[2])};
    next = 3;
  }
  if (has_bias_states(config_)) b_ += Vec3(delta[next], delta[next + 1], delta[next + 2]);
}

}  // namespace mpo
