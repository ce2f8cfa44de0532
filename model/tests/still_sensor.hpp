// Counts of a perfect still sensor built from a known attitude and field, for the
// estimator tests (vector observer, bias states): independent of the simulator.
#pragma once

#include "model/config/config.hpp"
#include "model/log/sensor_counts.hpp"

namespace mpo::testing_support {

// An Earth field of 50 uT with a 60 deg dip towards magnetic north, `declination` (rad,
// east positive) from true north, NED.
Vec3 still_field_ned(double declination = 0.0);

int16_t count_of(double value, const TriadSpec& t);

// The counts a perfect sensor reads at attitude q (body to NED), at rest (1 g), its gyro
// reading `gyro` (a turn rate or a bias), in `field` (NED, uT).
SensorCounts still_counts(const EstimatorConfig& c, const Quat& q, const Vec3& gyro, const Vec3& field);

// What the estimator reads of a gyro rate w: w rounded to counts, back in rad/s.
Vec3 quantized_gyro(const EstimatorConfig& c, const Vec3& w);

}  // namespace mpo::testing_support
