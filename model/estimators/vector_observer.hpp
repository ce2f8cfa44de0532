// The vector observation model's estimator (issue 6, config.hpp VectorParams): state q
// (body to NED) and gyro bias b (body, rad/s), plus the low-passed accelerometer in the
// navigation frame. Per sample k, following the step contract's order (DESIGN.md 5.2):
//   innovation e(k) at q(k): tilt  e_xy = (u x [0 0 -1])_xy, u = lowpass(C(q) f) / |.|,
//                            heading e_z = -(atan2(m_E, m_N) - declination), m = C(q) m_b,
//                            or the GPS course's error when the switch says so;
//   q(k+1) = [1, delta/2] (x) q(k) (x) exp((w - b(k)) T / 2), normalized, delta = L_angle o e,
//   b(k+1) = b(k) + C(q)^T (L_bias o e), or at rest b + (T/tau)(gyro - b).
// L is the constant per-axis gain of vector_gain.hpp. Inclination is never corrected by
// the magnetometer (e_z turns about the vertical only) and heading never by the
// accelerometer beyond the frame it is measured in.
#pragma once

#include "model/config/config.hpp"
#include "model/estimators/vector_gain.hpp"
#include "model/log/sensor_counts.hpp"
#include "model/measurements/body_inputs.hpp"
#include "model/measurements/field_reference.hpp"
#include "model/measurements/heading_source.hpp"
#include "model/measurements/measurement.hpp"
#include "model/measurements/rest_detector.hpp"

namespace mpo {

// The accelerometer gate | |f| / g - 1 | <= accel_gate as a band of counts.
CountBand accel_gate_band(const EstimatorConfig& config);

struct VectorDiagnostics {
  Vec3 innovation = Vec3::Zero();  // e(k), rad, nav axes (0 where a channel is skipped)
  HeadingSource heading_source = HeadingSource::none;
  bool accel_used = false;     // the sample entered the low-pass
  bool at_rest = false;
  bool mag_disturbed = false;  // the field departed from the reference (heading held)
};

class VectorObserver {
 public:
  explicit VectorObserver(const EstimatorConfig& config);

  // The first sample (its counts also start the rest detector) and the aligned attitude.
  void init(const SensorCounts& first, const Quat& attitude);
  void step(const SensorCounts& counts);

  const Quat& attitude() const { return q_; }
  const Vec3& bias() const { return b_; }
  const VectorGain& gain() const { return gain_; }
  const VectorDiagnostics& diagnostics() const { return diagnostics_; }
  // The reference's own sensitivity (issue 17): adds to the attitude (then renormalized, as
  // the step keeps it), the bias and the navigation-frame accelerometer low-pass.
  void perturb(const Vec4& dq, const Vec3& db, const Vec3& d_accel_lowpass);

 private:
  Vec3 tilt_innovation(const BodyInputs& in, const SensorCounts& counts, const Mat3& C);
  double heading_innovation(const BodyInputs& in, const SensorCounts& counts, const Mat3& C);
  void update_bias(const Vec3& e, const Mat3& C, const Vec3& gyro, bool heading_used, bool at_rest);

  EstimatorConfig config_;
  VectorGain gain_;
  GpsCourseSwitch gps_switch_;
  RestDetector rest_;
  CountBand accel_gate_;
  FieldReference field_;
  Quat q_ = Quat(1, 0, 0, 0);
  Vec3 b_ = Vec3::Zero();
  Vec3 accel_lowpass_ = Vec3::Zero();  // nav frame, m/s^2
  Vec3 last_good_gyro_ = Vec3::Zero();
  VectorDiagnostics diagnostics_;
};

}  // namespace mpo
