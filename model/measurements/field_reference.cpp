#include "model/measurements/field_reference.hpp"

#include <cmath>

#include "model/core/lowpass.hpp"

namespace mpo {

FieldReference::FieldReference(const VectorParams& params, double T)
    : alpha_(lowpass_coefficient(params.mag_reference_tau, T)),
      norm_gate_(params.mag_norm_gate),
      dip_gate_(params.mag_dip_gate),
      hold_samples_(static_cast<long>(std::ceil(params.mag_hold / T))) {}

void FieldReference::reset(double norm, double sin_dip) {
  norm_ = norm;
  sin_dip_ = sin_dip;
  disturbed_samples_ = 0;
  set_ = true;
}

bool FieldReference::accept(double norm, double sin_dip) {
  if (!set_) {
    reset(norm, sin_dip);
    return true;
  }
  const bool close = std::abs(norm - norm_) <= norm_gate_ * norm_ && std::abs(sin_dip - sin_dip_) <= dip_gate_;
  if (!close && disturbed_samples_ < hold_samples_) {
    ++disturbed_samples_;
    return false;
  }
  if (!close) {
    reset(norm, sin_dip);  // held long enough: the field has changed, not a passing disturbance
    return true;
  }
  disturbed_samples_ = 0;
  norm_ += alpha_ * (norm - norm_);
  sin_dip_ += alpha_ * (sin_dip - sin_dip_);
  return true;
}

}  // namespace mpo
