#include "model/measurements/count_limits.hpp"

#include <algorithm>
#include <cmath>

namespace mpo {

CountBand count_band(double lo, double hi, double lsb) {
  CountBand b;
  const double cap = 3.0 * double(kMaxCountClip) * double(kMaxCountClip);
  const double lo_counts = lo / lsb, hi_counts = hi / lsb;
  b.lo2 = static_cast<int64_t>(std::min(std::ceil(lo_counts * lo_counts), cap));
  b.hi2 = static_cast<int64_t>(std::min(std::floor(hi_counts * hi_counts), cap));
  const double root = std::floor(std::sqrt(static_cast<double>(b.hi2)));
  b.clip = static_cast<int32_t>(std::min(root + 1.0, double(kMaxCountClip)));
  return b;
}

int64_t clipped_square_sum(const int32_t x[3], int32_t clip) {
  int64_t sum = 0;
  for (int i = 0; i < 3; ++i) {
    const int64_t c = std::max<int64_t>(-clip, std::min<int64_t>(clip, x[i]));
    sum += c * c;
  }
  return sum;
}

bool within(const CountBand& band, const int32_t x[3]) {
  const int64_t s = clipped_square_sum(x, band.clip);
  return band.lo2 <= s && s <= band.hi2;
}

}  // namespace mpo
