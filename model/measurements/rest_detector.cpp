#include "model/measurements/rest_detector.hpp"

#include <algorithm>
#include <cmath>

namespace mpo {

CountBand gyro_rest_band(const EstimatorConfig& config) {
  return count_band(0.0, config.vector.rest_gyro, config.sensor.gyro.lsb);
}

CountBand accel_rest_band(const EstimatorConfig& config) {
  return count_band(0.0, config.vector.rest_accel, config.sensor.accel.lsb);
}

long rest_samples_needed(const EstimatorConfig& config) {
  return static_cast<long>(std::ceil(config.vector.rest_time / config.sample_period()));
}

RestDetector::RestDetector(const EstimatorConfig& config)
    : gyro_(gyro_rest_band(config)), accel_(accel_rest_band(config)), needed_(rest_samples_needed(config)) {}

void RestDetector::reset(const SensorCounts& first) {
  std::copy(first.accel, first.accel + 3, previous_accel_);
  rest_samples_ = 0;
}

bool RestDetector::update(const SensorCounts& counts) {
  int32_t gyro[3], change[3];
  for (int i = 0; i < 3; ++i) {
    gyro[i] = counts.gyro[i];
    change[i] = int32_t(counts.accel[i]) - int32_t(previous_accel_[i]);
  }
  std::copy(counts.accel, counts.accel + 3, previous_accel_);
  const bool still = within(gyro_, gyro) && within(accel_, change);
  rest_samples_ = counts.gyro_valid && counts.accel_valid && still ? rest_samples_ + 1 : 0;
  if (rest_samples_ > needed_) rest_samples_ = needed_;  // saturate: a counter of bounded width
  return at_rest();
}

}  // namespace mpo
