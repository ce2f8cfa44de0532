// Exact references for the fixed-point runtime tests: __int128 arithmetic with the rounding
// rules written out by division (no shifts of negative values), independent of the runtime
// code they check (codegen/runtime/*.hpp). Shared by runtime_test.cpp, runtime_dot_test.cpp
// and c28x_path_test.cpp.
#ifndef MPO_CODEGEN_TESTS_EXACT_REFERENCE_HPP
#define MPO_CODEGEN_TESTS_EXACT_REFERENCE_HPP

#include <cstdint>
#include <limits>

#include "codegen/runtime/mpo_fixed.hpp"

namespace exact {

__extension__ typedef __int128 Wide;

inline Wide pow2(int k) { return static_cast<Wide>(1) << k; }  // 0 <= k <= 126, positive: no UB

// floor(n / d) for d > 0, by truncating division and a correction (no shift involved).
inline Wide floor_div(Wide n, Wide d) {
  Wide q = n / d;
  if (n % d != 0 && n < 0) q -= 1;
  return q;
}

// p / 2^S with the rounding: floor; half up, floor(p / 2^S + 1/2) = floor((2p + 2^S) /
// 2^(S+1)); half even, the nearest integer and on a tie (remainder exactly 2^(S-1)) the even
// one. S < 0 multiplies by 2^-S exactly.
inline Wide scale_exact(Wide p, int s, mpo_fixed::Rounding r) {
  if (s <= 0) return p * pow2(-s);
  if (r == mpo_fixed::floor_rounding) return floor_div(p, pow2(s));
  if (r == mpo_fixed::half_up_rounding) return floor_div(2 * p + pow2(s), pow2(s + 1));
  const Wide q = floor_div(p, pow2(s));
  const Wide twice_rest = 2 * (p - q * pow2(s));  // in [0, 2^(s+1))
  if (twice_rest > pow2(s) || (twice_rest == pow2(s) && q % 2 != 0)) return q + 1;
  return q;
}

struct Expected {
  int32_t word;
  bool saturated;
};

inline Expected saturate_exact(Wide v) {
  if (v > std::numeric_limits<int32_t>::max()) return {std::numeric_limits<int32_t>::max(), true};
  if (v < std::numeric_limits<int32_t>::min()) return {std::numeric_limits<int32_t>::min(), true};
  return {static_cast<int32_t>(v), false};
}

}  // namespace exact

#endif  // MPO_CODEGEN_TESTS_EXACT_REFERENCE_HPP
