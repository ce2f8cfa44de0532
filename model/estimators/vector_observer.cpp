#include "model/estimators/vector_observer.hpp"

#include <algorithm>
#include <cmath>

#include "model/core/angles.hpp"
#include "model/core/lowpass.hpp"
#include "model/measurements/gps_fix.hpp"
#include "model/rotations/rotations.hpp"

namespace mpo {

namespace {

// 1 / |v| for |v|^2 = n2 in (0.25 g^2, 2.25 g^2): two Newton steps r <- r (3 - n2 r^2) / 2
// from r = 1 / g, no root and no division in the generated step. The relative error
// d = r |v| - 1 goes to about -(3/2) d^2 per step: from 1/3 at the band's edges to 4 %, and
// from 5 % (a low-passed specific force within 5 % of g) to 2e-5. What the tilt channel
// needs is the direction of v, so this is a gain error of that size, not a bias.
double inverse_norm(double n2, double g) {
  double r = 1.0 / g;
  for (int i = 0; i < 2; ++i) r *= 0.5 * (3.0 - n2 * r * r);
  return r;
}

// q (3 - |q|^2) / 2: one Newton step towards |q| = 1, without a root or a division in the
// generated step. Here |q|^2 = 1 + eps, eps = |delta|^2 / 4, and the step leaves
// |q|^2 - 1 = -(3/4) eps^2 + O(eps^3): below 1e-9 for |delta| < 0.01, and corrected again
// by the next sample. |q|^2 is limited to [0.5, 1.5] first (a guard the step shares; from
// anywhere in it the iteration converges).
// m_down / |m|, |m| at least 1e-3 uT (the step's guard before it divides).
double sin_dip(const Vec3& m_nav) { return std::max(-1.0, std::min(1.0, m_nav(2) / std::max(1e-3, m_nav.norm()))); }

// The heading innovation (wrapped into [-pi, pi]) bounded against outliers, continuously on
// the circle: sign(e) min(|e|, limit, pi - |e|). A plain clamp jumps from +limit to -limit
// where the wrap crosses 180 deg, and fixed point and double take that crossing on
// different samples (on BROAD 32, with its magnet, steps of 2 L limit between the two).
double bounded_heading(double e, double limit) {
  const double a = std::min(std::min(std::abs(e), limit), kPi - std::abs(e));
  return e < 0.0 ? -a : a;
}

Quat newton_normalized(const Quat& q) {
  const double n2 = std::max(0.5, std::min(1.5, q.squaredNorm()));
  Quat out = q * (0.5 * (3.0 - n2));
  for (int i = 0; i < 4; ++i) out(i) = std::max(-1.0, std::min(1.0, out(i)));
  return out;
}

}  // namespace

CountBand accel_gate_band(const EstimatorConfig& config) {
  const double g = config.measurement.gravity, gate = config.vector.accel_gate;
  return count_band(std::max(0.0, 1.0 - gate) * g, (1.0 + gate) * g, config.sensor.accel.lsb);
}

VectorObserver::VectorObserver(const EstimatorConfig& config)
    : config_(config),
      gain_(vector_gain(config)),
      gps_switch_(config.gps, config.sample_rate_hz),
      rest_(config),
      accel_gate_(accel_gate_band(config)),
      field_(config) {}

void VectorObserver::init(const SensorCounts& first_counts, const Quat& attitude) {
  const BodyInputs first = body_inputs(first_counts, config_);
  q_ = attitude.normalized();
  b_.setZero();
  last_good_gyro_.setZero();
  gps_switch_.reset();
  const Mat3 C = dcm_from_quat(q_);
  accel_lowpass_ = first.accel_valid ? Vec3(C * first.accel) : Vec3(0.0, 0.0, -config_.measurement.gravity);
  rest_.reset(first_counts);
  field_.clear();
  const int64_t norm2 = field_norm2(field_.band(), first_counts.mag);
  if (first.mag_valid && norm2 > 0) field_.reset(norm2, sin_dip(C * first.mag));
}

// The accelerometer low-passed in the navigation frame: motion accelerations average out
// over accel_tau (velocity stays bounded), gravity does not. Samples far from 1 g skip it.
Vec3 VectorObserver::tilt_innovation(const BodyInputs& in, const SensorCounts& counts, const Mat3& C) {
  const VectorParams& p = config_.vector;
  const double g = config_.measurement.gravity;
  // | |f| / g - 1 | <= gate, taken on the counts (count_limits.hpp) as the step takes it.
  const int32_t f[3] = {counts.accel[0], counts.accel[1], counts.accel[2]};
  diagnostics_.accel_used = in.accel_valid && within(accel_gate_, f);
  if (diagnostics_.accel_used)
    accel_lowpass_ += lowpass_coefficient(p.accel_tau, config_.sample_period()) * (C * in.accel - accel_lowpass_);
  const double n2 = accel_lowpass_.squaredNorm();
  // No usable gravity direction (free fall, a bad start, seconds of acceleration over 1 g).
  if (!(0.25 * g * g < n2 && n2 < 2.25 * g * g)) return Vec3::Zero();
  const double r = inverse_norm(n2, g);
  return Vec3(-accel_lowpass_(1) * r, accel_lowpass_(0) * r, 0.0);  // u x [0 0 -1], u = lowpass r
}

double VectorObserver::heading_innovation(const BodyInputs& in, const SensorCounts& counts, const Mat3& C) {
  const VectorParams& p = config_.vector;
  diagnostics_.heading_source = HeadingSource::none;
  diagnostics_.mag_disturbed = false;
  // Either source is a target angle minus the angle of a horizontal vector: the GPS course
  // minus the yaw of q (eq. 13's atan2), or the declination minus the field's angle from
  // north in the estimated frame. So one atan2 serves both (the generated step selects its
  // arguments).
  double target = 0.0, x = 0.0, y = 0.0, weight = 1.0;
  if (gps_switch_.update(counts.gps)) {
    diagnostics_.heading_source = HeadingSource::gps_course;
    target = gps_course_rad(counts.gps);
    y = 2.0 * (q_(0) * q_(3) + q_(1) * q_(2));
    x = 1.0 - 2.0 * (q_(2) * q_(2) + q_(3) * q_(3));
  } else if (in.mag_valid) {
    const Vec3 m = C * in.mag;
    if (!(m(0) * m(0) + m(1) * m(1) > 0.0)) return 0.0;
    if (!field_.accept(field_norm2(field_.band(), counts.mag), sin_dip(m))) {
      diagnostics_.mag_disturbed = true;
      return 0.0;
    }
    diagnostics_.heading_source = HeadingSource::magnetic;
    target = config_.measurement.declination;
    weight = field_.dip_weight();
    y = m(1);
    x = m(0);
  } else {
    return 0.0;
  }
  return weight * bounded_heading(wrap_pi(target - std::atan2(y, x)), p.heading_limit);
}

void VectorObserver::update_bias(const Vec3& e, const Mat3& C, const Vec3& gyro, bool heading_used, bool at_rest) {
  const VectorParams& p = config_.vector;
  if (!p.bias) return;
  if (at_rest) {
    b_ += lowpass_coefficient(p.rest_bias_tau, config_.sample_period()) * (gyro - b_);  // at rest the gyro reads its bias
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
  diagnostics_.at_rest = rest_.update(counts);
  const Mat3 C = dcm_from_quat(q_);
  Vec3 e = tilt_innovation(in, counts, C);
  e(2) = heading_innovation(in, counts, C);
  diagnostics_.innovation = e;
  const bool heading_used = diagnostics_.heading_source != HeadingSource::none;
  const Vec3 delta(gain_.tilt.angle * e(0), gain_.tilt.angle * e(1), gain_.heading.angle * e(2));
  const Quat prediction = quat_multiply(q_, quat_from_rotation_vector((last_good_gyro_ - b_) * config_.sample_period()));
  update_bias(e, C, in.gyro, heading_used, diagnostics_.at_rest);
  // The correction as [1, delta/2] then eq. 7's normalization: a turn by 2 atan(|delta|/2),
  // |delta| - |delta|^3/12, with no sine or cosine in the generated step (|delta| < 0.01).
  const Quat turn(1.0, 0.5 * delta(0), 0.5 * delta(1), 0.5 * delta(2));
  q_ = newton_normalized(quat_multiply(turn, prediction));
  accel_lowpass_ += delta.cross(accel_lowpass_);  // the low-pass turns with the correction
}

void VectorObserver::perturb(const Vec4& dq, const Vec3& db, const Vec3& d_accel_lowpass) {
  q_ = (q_ + dq).normalized();
  b_ += db;
  accel_lowpass_ += d_accel_lowpass;
}

}  // namespace mpo
