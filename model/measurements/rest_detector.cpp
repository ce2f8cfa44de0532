#include "model/measurements/rest_detector.hpp"

#include <cmath>

#include "model/core/lowpass.hpp"

namespace mpo {

RestDetector::RestDetector(const VectorParams& params, double T)
    : alpha_(lowpass_coefficient(params.rest_filter_tau, T)),
      gyro_limit_(params.rest_gyro),
      accel_limit_(params.rest_accel),
      needed_(static_cast<long>(std::ceil(params.rest_time / T))) {}

void RestDetector::reset(const Vec3& gyro, const Vec3& accel) {
  gyro_lp_ = gyro;
  accel_lp_ = accel;
  rest_samples_ = 0;
}

bool RestDetector::update(const Vec3& gyro, const Vec3& accel, bool valid) {
  if (!valid) {
    rest_samples_ = 0;
    return false;
  }
  gyro_lp_ += alpha_ * (gyro - gyro_lp_);
  accel_lp_ += alpha_ * (accel - accel_lp_);
  const bool still = gyro_lp_.norm() <= gyro_limit_ && (accel - accel_lp_).norm() <= accel_limit_;
  rest_samples_ = still ? rest_samples_ + 1 : 0;
  if (rest_samples_ > needed_) rest_samples_ = needed_;  // saturate: a counter of bounded width
  return at_rest();
}

}  // namespace mpo
