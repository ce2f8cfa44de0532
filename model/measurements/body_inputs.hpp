// Step contract item 1 (DESIGN.md 5.2): the reference converts the integer inputs back to
// SI with the configuration's LSB constants and rotates them into the body frame.
#pragma once

#include "model/config/config.hpp"
#include "model/log/sensor_counts.hpp"

namespace mpo {

struct BodyInputs {
  Vec3 gyro = Vec3::Zero();   // rad/s, body
  Vec3 accel = Vec3::Zero();  // m/s^2, body specific force
  Vec3 mag = Vec3::Zero();    // uT, body
  bool gyro_valid = false;
  bool accel_valid = false;
  bool mag_valid = false;
};

// The counts saturated into each triad's declared range [min_count, max_count], as the
// generated step saturates its inputs (codegen/step/step_inputs.cpp): what the estimator
// works on.
SensorCounts declared_range_counts(const SensorCounts& counts, const SensorSpec& sensor);

// SI value of one triad of counts: count * lsb, in the sensor frame.
Vec3 counts_to_si(const int16_t counts[3], const TriadSpec& spec);

// The [magnetometer] calibration in the sensor frame: S (m - b).
Vec3 calibrated_mag(const Vec3& mag_si, const MagnetometerCalibration& cal);

// All three triads converted and rotated by the mounting rotation C_s^b; the magnetometer
// calibrated first (calibrated_mag).
BodyInputs body_inputs(const SensorCounts& counts, const EstimatorConfig& config);

}  // namespace mpo
