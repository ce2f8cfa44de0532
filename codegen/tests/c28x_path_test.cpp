// The C28x path of the runtime (codegen/runtime/mpo_c28x.hpp, issue 19), built on the host
// against the intrinsics' emulations (c28x/c28x_intrinsics_emulated.hpp, force-included by
// CMake). First the emulations against their instructions' documented behaviour, then each
// C28x form against an exact __int128 reference or the portable form it replaces:
// exhaustive over small widths, random over the full range, and every edge.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <utility>

#include "codegen/runtime/mpo_step_ops.hpp"
#include "codegen/tests/exact_reference.hpp"

#if !MPO_C28X_INTRINSICS || MPO_NATIVE_64
#error "c28x_path_test must be built with c28x/c28x_intrinsics_emulated.hpp included first"
#endif

namespace {

using exact::Wide;
using mpo_fixed::Rounding;

constexpr int32_t kMax = std::numeric_limits<int32_t>::max();
constexpr int32_t kMin = std::numeric_limits<int32_t>::min();
const Rounding kRoundings[] = {mpo_fixed::floor_rounding, mpo_fixed::half_up_rounding, mpo_fixed::half_even_rounding};

// ---- The emulations against the instructions -------------------------------------------

// CSB ACC: the leading bits equal to the sign bit, minus one (0 and -1 give 31), then LSLL.
TEST(C28xEmulation, Norm32CountsRedundantSignBitsAndNormalises) {
  struct Case {
    uint32_t in;
    int shift;
    uint32_t out;
  };
  const Case cases[] = {{0u, 31, 0u},
                        {0xFFFFFFFFu, 31, 0x80000000u},
                        {0x80000000u, 0, 0x80000000u},
                        {0x7FFFFFFFu, 0, 0x7FFFFFFFu},
                        {0x40000000u, 0, 0x40000000u},
                        {0x20000000u, 1, 0x40000000u},
                        {1u, 30, 0x40000000u},
                        {3u, 29, 0x60000000u},
                        {0xC0000000u, 1, 0x80000000u},
                        {0xBFFFFFFFu, 0, 0xBFFFFFFFu},
                        {0xFFFF0000u, 15, 0x80000000u}};
  for (const Case& c : cases) {
    int shift = -1;
    const long out = __norm32(static_cast<long>(static_cast<int32_t>(c.in)), &shift);
    EXPECT_EQ(shift, c.shift) << std::hex << c.in;
    EXPECT_EQ(static_cast<uint32_t>(out), c.out) << std::hex << c.in;
  }
}

// RPT #31 || SUBCUL with ACC = the high word and P = the low word leaves the quotient in P and
// the remainder in ACC: hand-worked 100 / 7 and a 64-bit numerator against the host's '/'.
TEST(C28xEmulation, RepeatedSubculIsARestoringDivision) {
  unsigned long remainder = 0;
  EXPECT_EQ(__rpt_subcul(100ul, 7ul, remainder, 31), 14ul);
  EXPECT_EQ(remainder, 2ul);
  const uint64_t n = (static_cast<uint64_t>(5) << 32) + 3u;
  remainder = 5;
  EXPECT_EQ(__rpt_subcul(3ul, 7ul, remainder, 31), static_cast<unsigned long>(n / 7));
  EXPECT_EQ(remainder, static_cast<unsigned long>(n % 7));
}

TEST(C28xEmulation, MaxMinAreSignedAndIqmpyTruncates) {
  EXPECT_EQ(__lmax(-1, 1), 1);
  EXPECT_EQ(__lmax(kMin, kMax), kMax);
  EXPECT_EQ(__lmin(-1, 1), -1);
  EXPECT_EQ(__lmin(kMin, kMax), kMin);
  EXPECT_EQ(__IQmpy(3, 1, 1), 1);    // 1.5 truncated
  EXPECT_EQ(__IQmpy(-3, 1, 1), -2);  // -1.5 to minus infinity
  EXPECT_EQ(__IQmpy(kMin, 2, 1), kMin);      // -2^32 / 2
  EXPECT_EQ(__IQmpy(kMin, kMin, 30), 0);     // 2^62 / 2^30 = 2^32: its low word (callers prove a fit first)
  EXPECT_EQ(__IQmpy(0x12345678, 0x10000, 16), 0x12345678);
}

// ---- The C28x forms against exact references --------------------------------------------

TEST(C28xPath, LeadingZerosEqualThePortableHalvings) {
  for (uint32_t x = 1; x < (1u << 20); ++x) ASSERT_EQ(mpo_fixed::leading_zeros32(x), mpo_fixed::leading_zeros32_portable(x)) << x;
  for (int k = 0; k < 32; ++k)
    for (uint32_t low = 0; low < 64; ++low) {
      const uint32_t x = (1u << k) | (low & ((1u << k) - 1u));
      ASSERT_EQ(mpo_fixed::leading_zeros32(x), 31 - k) << x;
      const uint32_t all_below = (1u << k) | ((1u << k) - 1u);
      ASSERT_EQ(mpo_fixed::leading_zeros32(all_below), 31 - k) << all_below;
    }
  std::mt19937 rng(19);
  for (int i = 0; i < 1000000; ++i) {
    const uint32_t x = static_cast<uint32_t>(rng()) | 1u;
    ASSERT_EQ(mpo_fixed::leading_zeros32(x), mpo_fixed::leading_zeros32_portable(x)) << x;
  }
}

void expect_quotient(uint64_t n, uint32_t d) {
  ASSERT_EQ(mpo_fixed::divide_64_by_32(n, d), static_cast<uint32_t>(n / d)) << n << " / " << d;
  ASSERT_EQ(mpo_fixed::divide_64_by_32(n, d), mpo_fixed::divide_64_by_32_digits(n, d)) << n << " / " << d;
}

// Every numerator n < d 2^32 whose words are 8-bit, for every divisor below 2^8; then random
// full-width operands, and the edges of the precondition.
TEST(C28xPath, SubculDivisionEqualsTheExactQuotient) {
  for (uint32_t d = 1; d < 256; ++d)
    for (uint32_t high = 0; high < d; ++high)
      for (uint32_t low = 0; low < 256; ++low) expect_quotient((static_cast<uint64_t>(high) << 32) | low, d);
  std::mt19937_64 rng(28335);
  for (int i = 0; i < 1000000; ++i) {
    const uint32_t d = static_cast<uint32_t>(rng() >> (rng() % 32)) | 1u;
    const uint64_t n = ((static_cast<uint64_t>(static_cast<uint32_t>(rng()) % d)) << 32) | static_cast<uint32_t>(rng());
    expect_quotient(n, d);
  }
  const uint32_t edges[] = {1u, 2u, 3u, 0x7FFFFFFFu, 0x80000000u, 0x80000001u, 0xFFFFFFFEu, 0xFFFFFFFFu};
  for (const uint32_t d : edges) {
    expect_quotient(0, d);
    expect_quotient(static_cast<uint64_t>(d) * 0xFFFFFFFFu, d);                           // quotient 2^32 - 1
    expect_quotient((static_cast<uint64_t>(d) << 32) - 1u, d);                            // the largest n
    expect_quotient(static_cast<uint64_t>(d - 1u) << 32, d);
    expect_quotient(d, d);
  }
  for (uint32_t n = 0; n < 4096; ++n)
    for (uint32_t d = 1; d < 64; ++d) ASSERT_EQ(mpo_fixed::divide_32_by_32(n, d), n / d);
}

// mul_q under proven_in_range takes __IQmpy and the low word for shifts 1..30: every product
// of two 8-bit words at every shift and rounding, then random full-width words whose result
// fits, against the exact rounded product.
void expect_product(int32_t a, int32_t b, int s, Rounding r) {
  const Wide exact_word = exact::scale_exact(static_cast<Wide>(a) * b, s, r);
  if (exact_word > kMax || exact_word < kMin) return;  // not proven in range: not this path
  ASSERT_EQ(mpo_step::mul_q(a, s, b, 0, 0, r, mpo_fixed::proven_in_range), static_cast<int32_t>(exact_word))
      << a << " * " << b << " >> " << s << " rounding " << r;
}

TEST(C28xPath, ProductsShiftedByIqmpyEqualTheExactRoundedProduct) {
  for (int s = 1; s <= 30; ++s)
    for (const Rounding r : kRoundings)
      for (int32_t a = -128; a < 128; ++a)
        for (int32_t b = -128; b < 128; ++b) expect_product(a * (s > 16 ? 65536 : 1), b * (s > 23 ? 256 : 1), s, r);
  std::mt19937 rng(30);
  for (int i = 0; i < 2000000; ++i) {
    const int32_t a = static_cast<int32_t>(rng());
    const int32_t b = static_cast<int32_t>(rng()) >> (rng() % 31);
    expect_product(a, b, 1 + static_cast<int>(rng() % 30), kRoundings[rng() % 3]);
  }
  // Ties: products whose dropped bits are exactly one half, both parities, both signs.
  for (int s = 1; s <= 30; ++s)
    for (const Rounding r : kRoundings)
      for (int32_t q = -5; q <= 5; ++q) {
        const int64_t tie = static_cast<int64_t>(q) * (static_cast<int64_t>(1) << s) + (static_cast<int64_t>(1) << (s - 1));
        if (tie >= kMin && tie <= kMax) expect_product(static_cast<int32_t>(tie), 1, s, r);
      }
  for (const Rounding r : kRoundings) {
    expect_product(kMin, kMin, 30, r);  // 2^32: does not fit, skipped by the reference
    expect_product(kMin, -kMax, 31 - 1, r);
    expect_product(kMax, kMax, 30, r);
    expect_product(kMin, 1, 1, r);
    expect_product(kMax, 1, 1, r);
  }
}

// The saturation of a 64-bit value by its two words, against the exact clamp.
TEST(C28xPath, SaturateByWordsEqualsTheExactClamp) {
  const int64_t edges[] = {0, 1, -1, kMax, static_cast<int64_t>(kMax) + 1, kMin, static_cast<int64_t>(kMin) - 1,
                           static_cast<int64_t>(1) << 32, -(static_cast<int64_t>(1) << 32),
                           (static_cast<int64_t>(1) << 32) - 1, static_cast<int64_t>(1) << 62,
                           -(static_cast<int64_t>(1) << 62), std::numeric_limits<int64_t>::max(),
                           std::numeric_limits<int64_t>::min()};
  std::mt19937_64 rng(64);
  for (int i = 0; i < 1000014; ++i) {
    const int64_t v = i < 14 ? edges[i] : static_cast<int64_t>(rng()) >> (rng() % 64);
    uint16_t counter = 0;
    const exact::Expected e = exact::saturate_exact(v);
    ASSERT_EQ(mpo_fixed::saturate(v, &counter), e.word) << v;
    ASSERT_EQ(counter, e.saturated ? 1 : 0) << v;
  }
}

// The clamps by MAXL and MINL: a bounded dot's exact sum, and a word to a coarser format.
TEST(C28xPath, ClampsByMaxlMinlEqualTheExactClamp) {
  std::mt19937_64 rng(2);
  for (int i = 0; i < 1000000; ++i) {
    int32_t lo = static_cast<int32_t>(rng()) >> (rng() % 32);
    int32_t hi = static_cast<int32_t>(rng()) >> (rng() % 32);
    if (lo > hi) std::swap(lo, hi);
    const int64_t acc = static_cast<int64_t>(rng()) >> (2 + rng() % 62);  // |acc| < 2^62, as shift64 needs
    const int shift = static_cast<int>(rng() % 40);
    const Rounding r = kRoundings[rng() % 3];
    const Wide v = exact::scale_exact(acc, shift, r);
    const int32_t expected = v > hi ? hi : (v < lo ? lo : static_cast<int32_t>(v));
    uint16_t counter = 0;
    ASSERT_EQ(mpo_step::dot_finish_clamped(acc, 40, 40 - shift, lo, hi, r, &counter), expected) << acc;
    ASSERT_EQ(counter, (v > hi || v < lo) ? 1 : 0);
    const int32_t a = static_cast<int32_t>(rng());
    const int na = 20 + static_cast<int>(rng() % 12);
    const int nr = na - static_cast<int>(rng() % 20);
    const Wide w = exact::scale_exact(a, na - nr, r);
    const int32_t clamped = w > hi ? hi : (w < lo ? lo : static_cast<int32_t>(w));
    counter = 0;
    ASSERT_EQ(mpo_step::clamp_q(a, na, nr, lo, hi, r, &counter), clamped) << a;
    ASSERT_EQ(counter, (w > hi || w < lo) ? 1 : 0);
  }
  for (int32_t a = -300; a <= 300; ++a)
    for (int32_t lo = -4; lo <= 4; ++lo)
      for (int32_t hi = lo; hi <= 4; ++hi) {
        uint16_t counter = 0;
        const int32_t expected = a > hi ? hi : (a < lo ? lo : a);
        ASSERT_EQ(mpo_step::clamp_q(a, 0, 0, lo, hi, mpo_fixed::half_even_rounding, &counter), expected);
        ASSERT_EQ(mpo_step::dot_finish_clamped(a, 0, 0, lo, hi, mpo_fixed::half_even_rounding, &counter), expected);
      }
}

}  // namespace
