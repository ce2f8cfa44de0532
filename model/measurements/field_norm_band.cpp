#include "model/measurements/field_norm_band.hpp"

#include <algorithm>
#include <cmath>

#include "model/measurements/count_limits.hpp"

namespace mpo {

namespace {

// The largest power of two p with p * bound <= kFieldProductLimit (at least 1).
int64_t power_of_two_scale(double bound) {
  int64_t p = 1;
  while (double(2 * p) * bound <= double(kFieldProductLimit)) p *= 2;
  return p;
}

}  // namespace

FieldNormBand field_norm_band(const EstimatorConfig& config) {
  const TriadSpec& spec = config.sensor.mag;
  const double gate = config.vector.mag_norm_gate;
  FieldNormBand b;
  for (int i = 0; i < 3; ++i) b.offset[i] = static_cast<int32_t>(std::lround(config.magnetometer.offset(i) / spec.lsb));
  b.clip = static_cast<int32_t>(std::min<double>(std::ceil(kGatedFieldLimitUt / spec.lsb), kMaxCountClip));
  const double n2_max = double(b.norm2_max());
  const double upper_ratio = (1.0 + gate) * (1.0 + gate);
  const bool has_upper = upper_ratio * n2_max <= double(kFieldProductLimit);
  b.scale = power_of_two_scale(has_upper ? upper_ratio * n2_max : n2_max);
  b.upper = has_upper ? std::llround(double(b.scale) * upper_ratio) : 0;
  b.lower = gate < 1.0 ? std::llround(double(b.scale) * (1.0 - gate) * (1.0 - gate)) : 0;
  return b;
}

int64_t field_norm2(const FieldNormBand& band, const int16_t counts[3]) {
  int32_t d[3];
  for (int i = 0; i < 3; ++i) d[i] = int32_t(counts[i]) - band.offset[i];
  return clipped_square_sum(d, band.clip);
}

bool field_norm_close(const FieldNormBand& band, int64_t norm2, int64_t reference_norm2) {
  const int64_t scaled = band.scale * norm2;
  if (band.upper > 0 && scaled > band.upper * reference_norm2) return false;
  return band.lower <= 0 || band.lower * reference_norm2 <= scaled;
}

}  // namespace mpo
