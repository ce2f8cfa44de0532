#include "model/estimators/vector_observer.hpp"

#include <algorithm>
#include <cmath>

#include "model/core/angles.hpp"
#include "model/core/lowpass.hpp"
#include "model/measurements/gps_fix.hpp"
#include "model/rotations/rotations.hpp"

namespace mpo {

namespace {

double yaw_of(const Quat& q) {
  return std::atan2(2.0 * (q(0) * q(3) + q(1) * q(2)), 1.0 - 2.0 * (q(2) * q(2) + q(3) * q(3)));
}

}  // namespace

VectorObserver::VectorObserver(const EstimatorConfig& config)
    : config_(config),
      gain_(vector_gain(config)),
      gps_switch_(config.gps, config.sample_rate_hz),
      rest_(config.vector, config.sample_period()),
      field_(config.vector, config.sample_period()) {}

void VectorObserver::init(const BodyInputs& first, const Quat& attitude) {
  q_ = attitude.normalized();
  b_.setZero();
  last_good_gyro_.setZero();
  gps_switch_.reset();
  const Mat3 C = dcm_from_quat(q_);
  accel_lowpass_ = first.accel_valid ? Vec3(C * first.accel) : Vec3(0.0, 0.0, -config_.measurement.gravity);
  rest_.reset(first.gyro, first.accel);
  field_.clear();
  if (first.mag_valid && first.mag.norm() > 0.0) {
    const Vec3 m = C * first.mag;
    field_.reset(m.norm(), m(2) / m.norm());
  }
}

// The accelerometer low-passed in the navigation frame: motion accelerations average out
// over accel_tau (velocity stays bounded), gravity does not. Samples far from 1 g skip it.
Vec3 VectorObserver::tilt_innovation(const BodyInputs& in, const Mat3& C) {
  const VectorParams& p = config_.vector;
  const double g = config_.measurement.gravity;
  diagnostics_.accel_used = in.accel_valid && std::abs(in.accel.norm() / g - 1.0) <= p.accel_gate;
  if (diagnostics_.accel_used)
    accel_lowpass_ += lowpass_coefficient(p.accel_tau, config_.sample_period()) * (C * in.accel - accel_lowpass_);
  const double n = accel_lowpass_.norm();
  if (!(n > 0.5 * g)) return Vec3::Zero();  // no usable gravity direction (free fall, bad start)
  const Vec3 u = accel_lowpass_ / n;
  return Vec3(-u(1), u(0), 0.0);  // u x [0 0 -1]: the rotation that turns u to down
}

double VectorObserver::heading_innovation(const BodyInputs& in, const SensorCounts& counts, const Mat3& C) {
  const VectorParams& p = config_.vector;
  diagnostics_.heading_source = HeadingSource::none;
  diagnostics_.mag_disturbed = false;
  double e = 0.0;
  if (gps_switch_.update(counts.gps)) {
    diagnostics_.heading_source = HeadingSource::gps_course;
    e = wrap_pi(gps_course_rad(counts.gps) - yaw_of(q_));
  } else if (in.mag_valid) {
    const Vec3 m = C * in.mag;
    const double norm = m.norm();
    const double horizontal = std::hypot(m(0), m(1));
    if (!(horizontal > 0.0)) return 0.0;
    if (!field_.accept(norm, m(2) / norm)) {
      diagnostics_.mag_disturbed = true;
      return 0.0;
    }
    diagnostics_.heading_source = HeadingSource::magnetic;
    e = -wrap_pi(std::atan2(m(1), m(0)) - config_.measurement.declination);
  }
  return std::max(-p.heading_limit, std::min(p.heading_limit, e));  // bounded against outliers
}

void VectorObserver::update_bias(const Vec3& e, const Mat3& C, bool heading_used, bool at_rest) {
  const VectorParams& p = config_.vector;
  if (!p.bias) return;
  if (at_rest) {
    b_ += lowpass_coefficient(p.rest_bias_tau, config_.sample_period()) * (rest_.gyro_lowpass() - b_);
  } else {
    // The heading channel's bias share is frozen while the field is disturbed (it would
    // otherwise soak up the disturbance as a z bias); e_z is 0 then anyway.
    const Vec3 nav(gain_.tilt.bias * e(0), gain_.tilt.bias * e(1), heading_used ? gain_.heading.bias * e(2) : 0.0);
    b_ += C.transpose() * nav;
  }
  for (int i = 0; i < 3; ++i) b_(i) = std::max(-p.bias_limit, std::min(p.bias_limit, b_(i)));
}

void VectorObserver::step(const SensorCounts& counts) {
  const BodyInputs in = body_inputs(counts, config_);
  if (in.gyro_valid) last_good_gyro_ = in.gyro;
  diagnostics_.at_rest = rest_.update(in.gyro, in.accel, in.gyro_valid && in.accel_valid);
  const Mat3 C = dcm_from_quat(q_);
  Vec3 e = tilt_innovation(in, C);
  e(2) = heading_innovation(in, counts, C);
  diagnostics_.innovation = e;
  const bool heading_used = diagnostics_.heading_source != HeadingSource::none;
  const Vec3 delta(gain_.tilt.angle * e(0), gain_.tilt.angle * e(1), gain_.heading.angle * e(2));
  const Quat prediction = quat_multiply(q_, quat_from_rotation_vector((last_good_gyro_ - b_) * config_.sample_period()));
  update_bias(e, C, heading_used, diagnostics_.at_rest);
  // The correction as [1, delta/2] then eq. 7's normalization: a turn by 2 atan(|delta|/2),
  // |delta| - |delta|^3/12, with no sine or cosine in the generated step (|delta| < 0.01).
  const Quat turn(1.0, 0.5 * delta(0), 0.5 * delta(1), 0.5 * delta(2));
  q_ = quat_normalized(quat_multiply(turn, prediction));
  accel_lowpass_ += delta.cross(accel_lowpass_);  // the low-pass turns with the correction
}

}  // namespace mpo
