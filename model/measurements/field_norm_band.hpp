// The magnetometer's norm test on integer counts (issue 6; DESIGN.md 5.2 item 1): a sample
// counts for heading only while |m|^2 stays within [(1 - gate)^2, (1 + gate)^2] times the
// reference field's. Taken on the counts, the reference and the generated step decide it
// identically (a test on |m| that each arithmetic computes in its own way is taken on
// either side of its threshold on some samples, and the heading then moves by the whole
// bounded correction; on BROAD 07 that alone put fixed point 0.05 deg from double).
//
// n2 = sum_i clip(c_i - o_i)^2 with o the hard-iron offset rounded to counts and each axis
// clipped at the gated field limit (below). The ratio test is
//   lower * ref2 <= scale * n2 <= upper * ref2,
// scale a power of two and lower, upper = round(scale (1 -+ gate)^2): every product of an
// integer below 2^29, so exact in the step's 32-bit words. The soft-iron matrix is left
// out: for a usable calibration it is close to a scaled identity, whose scale the ratio
// does not see; its anisotropy spreads |S (c - o)| over orientations by its condition
// number, so config.cpp refuses a calibration whose spread exceeds half the gate.
#pragma once

#include <cstdint>

#include "model/config/config.hpp"

namespace mpo {

// No axis of the Earth's field exceeds about 66 uT (the strongest total field, near the
// south magnetic pole, IGRF-13); beyond 100 uT a sample is disturbed whatever the
// reference, so the clip there changes no decision against an Earth-field reference.
constexpr double kGatedFieldLimitUt = 100.0;
constexpr int64_t kFieldProductLimit = int64_t(1) << 29;

struct FieldNormBand {
  int32_t offset[3] = {0, 0, 0};  // hard-iron offset, counts (sensor axes)
  int32_t clip = 0;               // per-axis clip, counts
  int64_t scale = 1;              // a power of two
  int64_t lower = 0;              // 0: no lower test (gate >= 1)
  int64_t upper = 0;              // 0: no upper test (a gate too wide for 2^29 products)
  int64_t norm2_max() const { return 3 * int64_t(clip) * int64_t(clip); }
};

FieldNormBand field_norm_band(const EstimatorConfig& config);
// sum_i clip(c_i - o_i)^2, exactly.
int64_t field_norm2(const FieldNormBand& band, const int16_t counts[3]);
bool field_norm_close(const FieldNormBand& band, int64_t norm2, int64_t reference_norm2);

}  // namespace mpo
