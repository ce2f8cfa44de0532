// Rest detection for the vector observation model (issue 6): the sensor is at rest when,
// for rest_time, every sample's gyro is slow and its accelerometer has hardly changed since
// the previous sample. Only sensor samples reach it (never the truth). At rest the gyro
// reads its bias, so the observer lets the bias follow the gyro.
//
// Both tests are taken on the integer counts (count_limits.hpp), so the fixed-point step
// and the double reference can never take them differently: a decision on a low-pass in
// either arithmetic flipped on samples near the threshold and moved heading by 0.056 deg
// on a BROAD trial.
#pragma once

#include <cstdint>

#include "model/config/config.hpp"
#include "model/log/sensor_counts.hpp"
#include "model/measurements/count_limits.hpp"

namespace mpo {

// |gyro| <= rest_gyro, and |f(k) - f(k-1)| <= rest_accel, in counts.
CountBand gyro_rest_band(const EstimatorConfig& config);
CountBand accel_rest_band(const EstimatorConfig& config);
// Samples of rest before the bias follows the gyro: ceil(rest_time / T).
long rest_samples_needed(const EstimatorConfig& config);

class RestDetector {
 public:
  explicit RestDetector(const EstimatorConfig& config);
  void reset(const SensorCounts& first);
  // One sample; returns whether the sensor is at rest after it.
  bool update(const SensorCounts& counts);
  bool at_rest() const { return rest_samples_ >= needed_; }

 private:
  CountBand gyro_, accel_;
  long needed_;
  long rest_samples_ = 0;
  int16_t previous_accel_[3] = {0, 0, 0};
};

}  // namespace mpo
