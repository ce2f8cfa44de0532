#include "model/measurements/field_reference.hpp"

#include <algorithm>
#include <cmath>

#include "model/core/lowpass.hpp"

namespace mpo {

double dip_weight(double departure, double gate) {
  return std::max(0.0, std::min(1.0, 2.0 - std::abs(departure) / gate));
}

FieldReference::FieldReference(const EstimatorConfig& config)
    : band_(field_norm_band(config)),
      alpha_(lowpass_coefficient(config.vector.mag_reference_tau, config.sample_period())),
      dip_gate_(config.vector.mag_dip_gate),
      hold_samples_(static_cast<long>(std::ceil(config.vector.mag_hold / config.sample_period()))) {}

void FieldReference::reset(int64_t norm2, double sin_dip) {
  norm2_ = norm2;
  sin_dip_ = sin_dip;
  dip_weight_ = 1.0;
  disturbed_samples_ = 0;
  set_ = true;
}

bool FieldReference::accept(int64_t norm2, double sin_dip) {
  if (!set_) {
    reset(norm2, sin_dip);
    return true;
  }
  const bool close = field_norm_close(band_, norm2, norm2_);
  if (!close && disturbed_samples_ < hold_samples_) {
    ++disturbed_samples_;
    return false;
  }
  if (!close) {
    reset(norm2, sin_dip);  // held long enough: the field has changed, not a passing disturbance
    return true;
  }
  disturbed_samples_ = 0;
  dip_weight_ = mpo::dip_weight(sin_dip - sin_dip_, dip_gate_);
  sin_dip_ += alpha_ * (sin_dip - sin_dip_);
  return true;
}

}  // namespace mpo
