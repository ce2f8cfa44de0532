// Norm tests on a triad's integer counts (DESIGN.md 5.2 item 1: every threshold decision on
// the same quantities in the reference and the generated step). A test on SI values that
// fixed point and double compute each in its own arithmetic is taken on either side of
// its threshold on some samples, and one flipped decision moves the attitude by hundredths
// of a degree; on the counts both take it identically. The norm is compared squared, in
// counts^2, after each axis is clipped where the test's outcome no longer changes (a
// clipped axis alone exceeds the upper limit), which keeps the sum of squares exact below
// 2^30 in the step's 32-bit words. The mounting rotation keeps norms, so the sensor frame
// serves.
#pragma once

#include <cstdint>

namespace mpo {

constexpr int32_t kMaxCountClip = 16383;  // 3 * 16383^2 < 2^30

// lo2 <= sum_i clip(x_i)^2 <= hi2, clip(x) = max(-clip, min(clip, x)).
struct CountBand {
  int64_t lo2 = 0;   // ceil((lo / lsb)^2), counts^2
  int64_t hi2 = 0;   // floor((hi / lsb)^2), counts^2
  int32_t clip = 0;  // floor(sqrt(hi2)) + 1, at most kMaxCountClip
};

// |x| in [lo, hi] (SI, lo >= 0) for counts of `lsb`: the same test on integers. An upper
// limit beyond the clip's reach is capped (the test then passes every sample whose axes
// stay below kMaxCountClip).
CountBand count_band(double lo, double hi, double lsb);
// clip(x_i)^2 summed over a triad, exactly.
int64_t clipped_square_sum(const int32_t x[3], int32_t clip);
bool within(const CountBand& band, const int32_t x[3]);

}  // namespace mpo
