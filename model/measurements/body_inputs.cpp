#include "model/measurements/body_inputs.hpp"

#include <algorithm>

namespace mpo {

namespace {

void saturate_triad(int16_t counts[3], const TriadSpec& spec) {
  for (int i = 0; i < 3; ++i)
    counts[i] = static_cast<int16_t>(std::max(spec.min_count, std::min(spec.max_count, int(counts[i]))));
}

}  // namespace

SensorCounts declared_range_counts(const SensorCounts& counts, const SensorSpec& sensor) {
  SensorCounts out = counts;
  saturate_triad(out.gyro, sensor.gyro);
  saturate_triad(out.accel, sensor.accel);
  saturate_triad(out.mag, sensor.mag);
  return out;
}

Vec3 counts_to_si(const int16_t counts[3], const TriadSpec& spec) {
  return Vec3(counts[0] * spec.lsb, counts[1] * spec.lsb, counts[2] * spec.lsb);
}

Vec3 calibrated_mag(const Vec3& mag_si, const MagnetometerCalibration& cal) {
  // The default is skipped, not multiplied out, so an uncalibrated configuration keeps its
  // inputs bit for bit whatever the compiler does with 1 * x + 0 * y.
  return cal.is_identity() ? mag_si : Vec3(cal.soft_iron * (mag_si - cal.offset));
}

BodyInputs body_inputs(const SensorCounts& counts, const EstimatorConfig& config) {
  BodyInputs in;
  in.gyro = config.mounting * counts_to_si(counts.gyro, config.sensor.gyro);
  in.accel = config.mounting * counts_to_si(counts.accel, config.sensor.accel);
  in.mag = config.mounting * calibrated_mag(counts_to_si(counts.mag, config.sensor.mag), config.magnetometer);
  in.gyro_valid = counts.gyro_valid;
  in.accel_valid = counts.accel_valid;
  in.mag_valid = counts.mag_valid;
  return in;
}

}  // namespace mpo
