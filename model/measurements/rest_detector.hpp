// Rest detection for the vector observation model (issue 6): the sensor is at rest when,
// for rest_time, the low-passed gyro is slow and the accelerometer stays close to its own
// low-pass. Only sensor samples reach it (never the truth). At rest the gyro reads its
// bias, so the observer lets the bias follow the low-passed gyro.
#pragma once

#include "model/config/config.hpp"

namespace mpo {

class RestDetector {
 public:
  RestDetector(const VectorParams& params, double T);
  void reset(const Vec3& gyro, const Vec3& accel);
  // One sample (body frame, SI); returns whether the sensor is at rest after it.
  bool update(const Vec3& gyro, const Vec3& accel, bool valid);
  bool at_rest() const { return rest_samples_ >= needed_; }
  const Vec3& gyro_lowpass() const { return gyro_lp_; }

 private:
  double alpha_;          // T / (tau + T), first-order low-pass
  double gyro_limit_, accel_limit_;
  long needed_;           // samples of rest before at_rest()
  long rest_samples_ = 0;
  Vec3 gyro_lp_ = Vec3::Zero(), accel_lp_ = Vec3::Zero();
};

}  // namespace mpo
