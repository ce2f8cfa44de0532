// Tests of codegen/runtime/mpo_fixed.hpp (DESIGN.md section 6) against an independent exact
// reference: every expected word comes from __int128 arithmetic written here with division
// (never the header's shifts), and sqrt results are checked by integer squares.
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "codegen/runtime/mpo_fixed.hpp"
#include "codegen/tests/exact_reference.hpp"

namespace {

using exact::Expected;
using exact::floor_div;
using exact::pow2;
using exact::saturate_exact;
using exact::scale_exact;
using exact::Wide;

constexpr int32_t kMax = std::numeric_limits<int32_t>::max();
constexpr int32_t kMin = std::numeric_limits<int32_t>::min();
constexpr int64_t kMax64 = std::numeric_limits<int64_t>::max();
constexpr int64_t kMin64 = std::numeric_limits<int64_t>::min();

using mpo_fixed::floor_rounding;
using mpo_fixed::half_even_rounding;
using mpo_fixed::half_up_rounding;
using mpo_fixed::Rounding;

// a * 2^S / b rounded to nearest, ties away from zero: floor(|n| / |d| + 1/2) with the sign.
Wide divide_exact(Wide n, Wide d) {
  const Wide mn = n < 0 ? -n : n;
  const Wide md = d < 0 ? -d : d;
  const Wide q = (2 * mn + md) / (2 * md);
  return ((n < 0) != (d < 0)) ? -q : q;
}

// ---- Inputs ----------------------------------------------------------------------------

const std::vector<int32_t>& edge_words() {
  static const std::vector<int32_t> words = {
      0,         1,         -1,         2,          -2,          3,           -3,
      kMax,      kMin,      kMax - 1,   kMin + 1,   1 << 15,     -(1 << 15),  (1 << 15) - 1,
      1 << 16,   -(1 << 16), 46340,     46341,      -46341,      1 << 23,     -(1 << 23),
      1 << 24,   1 << 30,   -(1 << 30), 0x12345678, -0x12345678, 3355443,     5033164};
  return words;
}

// A word with a random number of significant bits and a random sign, so that every shift
// amount sees both saturating and in-range products.
int32_t random_word(std::mt19937_64& rng) {
  const int bits = static_cast<int>(rng() % 33);  // 0..32
  if (bits == 32) return static_cast<int32_t>(static_cast<uint32_t>(rng()));
  const int64_t magnitude = static_cast<int64_t>(rng() & ((static_cast<uint64_t>(1) << bits) - 1));
  return static_cast<int32_t>((rng() & 1) ? -magnitude : magnitude);
}

// ---- multiply<S, R> --------------------------------------------------------------------

template <int S, Rounding R>
void check_multiply_one(int32_t a, int32_t b) {
  uint16_t counter = 0;
  const int32_t got = mpo_fixed::multiply<S, R>::apply(a, b, &counter);
  const Expected want = saturate_exact(scale_exact(static_cast<Wide>(a) * b, S, R));
  ASSERT_EQ(got, want.word) << "multiply<" << S << ", " << R << ">(" << a << ", " << b << ")";
  ASSERT_EQ(counter, want.saturated ? 1 : 0) << "multiply<" << S << ", " << R << ">(" << a << ", " << b << ")";
}

// Products that are an exact tie, an odd multiple of 2^(S-1), of both signs.
std::vector<std::pair<int32_t, int32_t>> tie_pairs(int s) {
  std::vector<std::pair<int32_t, int32_t>> pairs;
  if (s < 1) return pairs;
  const int i = s - 1 < 30 ? s - 1 : 30;  // a = +-2^i
  const int j = s - 1 - i;                // b = odd * 2^j, j <= 32 - 1 = 31
  std::vector<int64_t> bs;
  if (j <= 29) {
    for (int64_t odd : {1, 3, 5, 7, -1, -3, -5}) bs.push_back(odd * (static_cast<int64_t>(1) << j));
  } else if (j == 30) {
    bs = {static_cast<int64_t>(1) << 30, -(static_cast<int64_t>(1) << 30)};
  } else {
    bs = {kMin};  // -2^31
  }
  for (int64_t b : bs) {
    pairs.emplace_back(static_cast<int32_t>(static_cast<int64_t>(1) << i), static_cast<int32_t>(b));
    pairs.emplace_back(static_cast<int32_t>(-(static_cast<int64_t>(1) << i)), static_cast<int32_t>(b));
  }
  return pairs;
}

template <int S, Rounding R>
void check_multiply_shift() {
  for (int32_t a : edge_words())
    for (int32_t b : edge_words()) check_multiply_one<S, R>(a, b);
  for (const auto& ab : tie_pairs(S)) {
    // The pair really is a tie: the remainder is exactly half an LSB.
    const Wide p = static_cast<Wide>(ab.first) * ab.second;
    ASSERT_TRUE(2 * (p - floor_div(p, pow2(S)) * pow2(S)) == pow2(S)) << "not a tie";
    check_multiply_one<S, R>(ab.first, ab.second);
  }
  std::mt19937_64 rng(0x5EED0000u + static_cast<unsigned>(S + 64) * 2u + static_cast<unsigned>(R));
  for (int k = 0; k < 1100; ++k) check_multiply_one<S, R>(random_word(rng), random_word(rng));
  for (int k = 0; k < 1100; ++k)
    check_multiply_one<S, R>(static_cast<int32_t>(static_cast<uint32_t>(rng())),
                             static_cast<int32_t>(static_cast<uint32_t>(rng())));
}

// Every S from First to Last (2 x 1100 random pairs each: ~2e5 random products per rounding).
template <int First, int Last, Rounding R>
struct MultiplyShifts {
  static void check() {
    check_multiply_shift<First, R>();
    if (::testing::Test::HasFatalFailure()) return;
    MultiplyShifts<First + 1, Last, R>::check();
  }
};
template <int Last, Rounding R>
struct MultiplyShifts<Last, Last, R> {
  static void check() { check_multiply_shift<Last, R>(); }
};

TEST(MpoFixedMultiply, FloorMatchesExactReferenceForEveryShift) {
  MultiplyShifts<-31, 62, floor_rounding>::check();
}

TEST(MpoFixedMultiply, HalfUpMatchesExactReferenceForEveryShift) {
  MultiplyShifts<-31, 62, half_up_rounding>::check();
}

TEST(MpoFixedMultiply, HalfEvenMatchesExactReferenceForEveryShift) {
  MultiplyShifts<-31, 62, half_even_rounding>::check();
}

// Ties go to the even neighbour: 0.5 -> 0, 1.5 -> 2, 2.5 -> 2, -0.5 -> 0, -1.5 -> -2.
TEST(MpoFixedMultiply, HalfEvenTiesHandComputed) {
  uint16_t c = 0;
  EXPECT_EQ((mpo_fixed::multiply<1, half_even_rounding>::apply(1, 1, &c)), 0);
  EXPECT_EQ((mpo_fixed::multiply<1, half_even_rounding>::apply(3, 1, &c)), 2);
  EXPECT_EQ((mpo_fixed::multiply<1, half_even_rounding>::apply(5, 1, &c)), 2);
  EXPECT_EQ((mpo_fixed::multiply<1, half_even_rounding>::apply(-1, 1, &c)), 0);
  EXPECT_EQ((mpo_fixed::multiply<1, half_even_rounding>::apply(-3, 1, &c)), -2);
  EXPECT_EQ((mpo_fixed::multiply<2, half_even_rounding>::apply(3, 1, &c)), 1);  // 0.75 -> 1, not a tie
  EXPECT_EQ(c, 0);
}

TEST(MpoFixedMultiply, TiesAtHalfAnLsbHandComputed) {
  uint16_t c = 0;
  // 1 * 1 / 2 = 0.5: floor 0, half-up 1; -1 * 1 / 2 = -0.5: floor -1, half-up 0 (ties up).
  EXPECT_EQ((mpo_fixed::multiply<1, floor_rounding>::apply(1, 1, &c)), 0);
  EXPECT_EQ((mpo_fixed::multiply<1, half_up_rounding>::apply(1, 1, &c)), 1);
  EXPECT_EQ((mpo_fixed::multiply<1, floor_rounding>::apply(-1, 1, &c)), -1);
  EXPECT_EQ((mpo_fixed::multiply<1, half_up_rounding>::apply(-1, 1, &c)), 0);
  // 3 * 1 / 2 = 1.5 -> 1 and 2; -1.5 -> -2 and -1.
  EXPECT_EQ((mpo_fixed::multiply<1, floor_rounding>::apply(3, 1, &c)), 1);
  EXPECT_EQ((mpo_fixed::multiply<1, half_up_rounding>::apply(3, 1, &c)), 2);
  EXPECT_EQ((mpo_fixed::multiply<1, floor_rounding>::apply(-3, 1, &c)), -2);
  EXPECT_EQ((mpo_fixed::multiply<1, half_up_rounding>::apply(-3, 1, &c)), -1);
  // Q24 x Q24 -> Q24: 0.5 LSB is 2^23 in the product; (2^12 * 2^11) -> 2^23 / 2^24.
  EXPECT_EQ((mpo_fixed::multiply<24, floor_rounding>::apply(1 << 12, 1 << 11, &c)), 0);
  EXPECT_EQ((mpo_fixed::multiply<24, half_up_rounding>::apply(1 << 12, 1 << 11, &c)), 1);
  EXPECT_EQ((mpo_fixed::multiply<24, half_up_rounding>::apply(-(1 << 12), 1 << 11, &c)), 0);
  // S = 62: INT32_MIN^2 = 2^62 -> exactly 1; INT32_MIN * 2^30 = -2^61 -> -0.5: floor -1, half-up 0.
  EXPECT_EQ((mpo_fixed::multiply<62, floor_rounding>::apply(kMin, kMin, &c)), 1);
  EXPECT_EQ((mpo_fixed::multiply<62, floor_rounding>::apply(kMin, 1 << 30, &c)), -1);
  EXPECT_EQ((mpo_fixed::multiply<62, half_up_rounding>::apply(kMin, 1 << 30, &c)), 0);
  EXPECT_EQ(c, 0);
  // S = 0: INT32_MIN * -1 = 2^31 saturates to INT32_MAX; S = -31: 1 * 1 * 2^31 saturates too,
  // but -1 * 1 * 2^31 = INT32_MIN fits exactly, and -2 * 2^31 saturates.
  EXPECT_EQ((mpo_fixed::multiply<0, floor_rounding>::apply(kMin, -1, &c)), kMax);
  EXPECT_EQ((mpo_fixed::multiply<-31, floor_rounding>::apply(1, 1, &c)), kMax);
  EXPECT_EQ(c, 2);
  EXPECT_EQ((mpo_fixed::multiply<-31, floor_rounding>::apply(-1, 1, &c)), kMin);
  EXPECT_EQ(c, 2);
  EXPECT_EQ((mpo_fixed::multiply<-31, half_up_rounding>::apply(-2, 1, &c)), kMin);
  EXPECT_EQ(c, 3);
}

// ---- IQmath (hardware-facts.md section 5) ----------------------------------------------

// _IQ24(A) is (long)((A) * 16777216.0L): the cast truncates toward zero.
int32_t iq24(long double x) { return static_cast<int32_t>(static_cast<long>(x * 16777216.0L)); }

TEST(MpoFixedIqmath, MpyFloorsAndRmpyRoundsHalfUpOneLsbApartForPoint2TimesPoint3) {
  // By hand: 0.2 (double) = 0.2000000000000000111..., * 2^24 = 3355443.2000000002 -> 3355443
  //          = 0x00333333; 0.3 (double) = 0.2999999999999999889..., * 2^24 = 5033164.7999999998
  //          -> 5033164 = 0x004CCCCC (truncated, not rounded to 5033165).
  // Product: 3355443 * 5033164 = 16888494911652 = 1006632 * 2^24 + 12415140, and
  //          12415140 >= 2^23 = 8388608, so the fraction is 0.74 LSB:
  //          _IQmpy  = floor            = 1006632 = 0x000F5C28,
  //          _IQrmpy = floor(+ 2^23)    = 1006633 = 0x000F5C29 (0.06 * 2^24 = 1006632.96).
  const int32_t a = iq24(0.2);
  const int32_t b = iq24(0.3);
  EXPECT_EQ(a, 0x00333333);
  EXPECT_EQ(b, 0x004CCCCC);
  EXPECT_EQ(static_cast<int64_t>(a) * b, 16888494911652LL);
  uint16_t counter = 0;
  const int32_t iq_mpy = mpo_fixed::multiply<24, floor_rounding>::apply(a, b, &counter);
  const int32_t iq_rmpy = mpo_fixed::multiply<24, half_up_rounding>::apply(a, b, &counter);
  EXPECT_EQ(iq_mpy, 0x000F5C28);
  EXPECT_EQ(iq_rmpy, 0x000F5C29);
  EXPECT_EQ(iq_rmpy - iq_mpy, 1);
  EXPECT_EQ(counter, 0);
}

TEST(MpoFixedIqmath, Iq24MacroTruncatesNegativeTowardZero) {
  // -0.1 * 2^24 = -1677721.6: the cast gives -1677721, not floor -1677722.
  EXPECT_EQ(iq24(-0.1), -1677721);
  uint16_t counter = 0;
  // _IQmpy floors the negative product: -1677721 * 3355443 / 2^24 = -335544.2... -> -335545.
  const Wide p = static_cast<Wide>(-1677721) * 3355443;
  EXPECT_EQ((mpo_fixed::multiply<24, floor_rounding>::apply(-1677721, 3355443, &counter)),
            static_cast<int32_t>(floor_div(p, pow2(24))));
  EXPECT_EQ((mpo_fixed::multiply<24, floor_rounding>::apply(-1677721, 3355443, &counter)), -335545);
}

// ---- rescale<D, R> ---------------------------------------------------------------------

template <int D, Rounding R>
void check_rescale_one(int32_t a) {
  uint16_t counter = 0;
  const int32_t got = mpo_fixed::rescale<D, R>::apply(a, &counter);
  const Expected want = saturate_exact(scale_exact(a, D, R));
  ASSERT_EQ(got, want.word) << "rescale<" << D << ", " << R << ">(" << a << ")";
  ASSERT_EQ(counter, want.saturated ? 1 : 0) << "rescale<" << D << ", " << R << ">(" << a << ")";
}

template <int D>
void check_rescale_shift() {
  std::mt19937_64 rng(0xDE5CA1Eu + static_cast<unsigned>(D + 64));
  std::vector<int32_t> words = edge_words();
  if (D > 0) {  // exact ties: odd multiples of 2^(D-1), both signs
    for (int32_t odd : {1, 3, -1, -3}) words.push_back(static_cast<int32_t>(odd * (static_cast<int64_t>(1) << (D - 1))));
  }
  for (int k = 0; k < 2000; ++k) words.push_back(random_word(rng));
  for (int32_t a : words) {
    check_rescale_one<D, floor_rounding>(a);
    check_rescale_one<D, half_up_rounding>(a);
    check_rescale_one<D, half_even_rounding>(a);
  }
}

template <int First, int Last>
struct RescaleShifts {
  static void check() {
    check_rescale_shift<First>();
    if (::testing::Test::HasFatalFailure()) return;
    RescaleShifts<First + 1, Last>::check();
  }
};
template <int Last>
struct RescaleShifts<Last, Last> {
  static void check() { check_rescale_shift<Last>(); }
};

TEST(MpoFixedRescale, EveryFormatChangeMatchesExactReference) { RescaleShifts<-31, 31>::check(); }

TEST(MpoFixedRescale, HandComputed) {
  uint16_t c = 0;
  EXPECT_EQ((mpo_fixed::rescale<1, floor_rounding>::apply(-3, &c)), -2);    // -1.5 -> -2
  EXPECT_EQ((mpo_fixed::rescale<1, half_up_rounding>::apply(-3, &c)), -1);  // -1.5 -> -1
  EXPECT_EQ((mpo_fixed::rescale<31, half_up_rounding>::apply(kMax, &c)), 1);  // 0.99.. -> 1
  EXPECT_EQ((mpo_fixed::rescale<31, floor_rounding>::apply(kMin, &c)), -1);
  EXPECT_EQ((mpo_fixed::rescale<-8, floor_rounding>::apply(1 << 22, &c)), 1 << 30);
  EXPECT_EQ(c, 0);
  EXPECT_EQ((mpo_fixed::rescale<-8, floor_rounding>::apply(1 << 23, &c)), kMax);
  EXPECT_EQ((mpo_fixed::rescale<-31, floor_rounding>::apply(-1, &c)), kMin);  // -2^31 fits
  EXPECT_EQ(c, 1);
  EXPECT_EQ((mpo_fixed::rescale<-31, floor_rounding>::apply(-2, &c)), kMin);
  EXPECT_EQ(c, 2);
}

// ---- add, sub, neg, saturate, select ---------------------------------------------------

TEST(MpoFixedWordOps, AddSubNegMatchExactReference) {
  std::mt19937_64 rng(0xADD5u);
  std::vector<int32_t> words = edge_words();
  for (int k = 0; k < 300; ++k) words.push_back(random_word(rng));
  for (int k = 0; k < 100; ++k) words.push_back(static_cast<int32_t>(static_cast<uint32_t>(rng())));
  for (int32_t a : words) {
    uint16_t c = 0;
    Expected want = saturate_exact(-static_cast<Wide>(a));
    ASSERT_EQ(mpo_fixed::neg(a, &c), want.word) << a;
    ASSERT_EQ(c, want.saturated ? 1 : 0);
    for (int32_t b : words) {
      c = 0;
      want = saturate_exact(static_cast<Wide>(a) + b);
      ASSERT_EQ(mpo_fixed::add(a, b, &c), want.word) << a << " + " << b;
      ASSERT_EQ(c, want.saturated ? 1 : 0) << a << " + " << b;
      c = 0;
      want = saturate_exact(static_cast<Wide>(a) - b);
      ASSERT_EQ(mpo_fixed::sub(a, b, &c), want.word) << a << " - " << b;
      ASSERT_EQ(c, want.saturated ? 1 : 0) << a << " - " << b;
    }
  }
}

TEST(MpoFixedWordOps, HandComputedEdges) {
  uint16_t c = 0;
  EXPECT_EQ(mpo_fixed::neg(kMin, &c), kMax);  // -(-2^31) = 2^31 does not fit
  EXPECT_EQ(c, 1);
  EXPECT_EQ(mpo_fixed::neg(kMax, &c), kMin + 1);
  EXPECT_EQ(mpo_fixed::add(kMax, 1, &c), kMax);
  EXPECT_EQ(mpo_fixed::add(kMin, -1, &c), kMin);
  EXPECT_EQ(mpo_fixed::sub(kMin, 1, &c), kMin);
  EXPECT_EQ(mpo_fixed::sub(0, kMin, &c), kMax);
  EXPECT_EQ(c, 5);
  EXPECT_EQ(mpo_fixed::add(kMax, kMin, &c), -1);
  EXPECT_EQ(mpo_fixed::sub(-1, kMin, &c), kMax);
  EXPECT_EQ(c, 5);
}

TEST(MpoFixedWordOps, SaturateEdges) {
  const struct {
    int64_t in;
    int32_t out;
    bool saturated;
  } cases[] = {{0, 0, false},
               {kMax, kMax, false},
               {static_cast<int64_t>(kMax) + 1, kMax, true},
               {kMin, kMin, false},
               {static_cast<int64_t>(kMin) - 1, kMin, true},
               {kMax64, kMax, true},
               {kMin64, kMin, true},
               {-1, -1, false}};
  for (const auto& t : cases) {
    uint16_t c = 0;
    EXPECT_EQ(mpo_fixed::saturate(t.in, &c), t.out) << t.in;
    EXPECT_EQ(c, t.saturated ? 1 : 0) << t.in;
  }
}

TEST(MpoFixedWordOps, SelectPicksByCondition) {
  EXPECT_EQ(mpo_fixed::select(true, 5, -7), 5);
  EXPECT_EQ(mpo_fixed::select(false, 5, -7), -7);
  EXPECT_EQ(mpo_fixed::select(true, kMin, kMax), kMin);
  EXPECT_EQ(mpo_fixed::select(false, kMin, kMax), kMax);
}

TEST(MpoFixedCounter, SaturatesAt0xFFFF) {
  uint16_t c = 0xFFFD;
  mpo_fixed::add(kMax, 1, &c);
  EXPECT_EQ(c, 0xFFFE);
  mpo_fixed::add(kMax, 1, &c);
  EXPECT_EQ(c, 0xFFFF);
  mpo_fixed::add(kMax, 1, &c);
  mpo_fixed::neg(kMin, &c);
  mpo_fixed::multiply<-31, floor_rounding>::apply(kMax, kMax, &c);
  EXPECT_EQ(c, 0xFFFF);  // stays, never wraps to 0
  mpo_fixed::add(1, 1, &c);
  EXPECT_EQ(c, 0xFFFF);
}

// ---- divide<S> -------------------------------------------------------------------------

template <int S>
void check_divide_one(int32_t a, int32_t b) {
  uint16_t counter = 0;
  const int32_t got = mpo_fixed::divide<S>::apply(a, b, &counter);
  Expected want;
  if (b == 0) {  // documented: saturate toward the sign of a, 0 / 0 = 0; always counted
    want = {a > 0 ? kMax : (a < 0 ? kMin : 0), true};
  } else {
    want = saturate_exact(divide_exact(static_cast<Wide>(a) * pow2(S), b));
  }
  ASSERT_EQ(got, want.word) << "divide<" << S << ">(" << a << ", " << b << ")";
  ASSERT_EQ(counter, want.saturated ? 1 : 0) << "divide<" << S << ">(" << a << ", " << b << ")";
}

template <int S>
void check_divide_shift() {
  for (int32_t a : edge_words())
    for (int32_t b : edge_words()) check_divide_one<S>(a, b);
  std::mt19937_64 rng(0xD1Du + static_cast<unsigned>(S));
  for (int k = 0; k < 3000; ++k) {
    const int32_t b = random_word(rng);
    check_divide_one<S>(random_word(rng), b);
  }
  // Exact ties: b = m * 2^(S+1) and a = m * (2q + 1) give a * 2^S / b = q + 1/2.
  if (S <= 30) {
    const int64_t step = static_cast<int64_t>(1) << (S + 1);
    std::vector<int64_t> ms = {1, -1};
    if (S <= 28) ms.insert(ms.end(), {3, -3});
    for (int64_t m : ms) {
      int64_t b = m * step;
      if (b > kMax) b = kMin;  // S = 30, m = 1: use -2^31 instead of 2^31
      for (int k = 0; k < 200; ++k) {
        const int64_t q = static_cast<int64_t>(rng() % 2001) - 1000;  // both signs of a
        const int64_t a = (b / step) * (2 * q + 1);
        check_divide_one<S>(static_cast<int32_t>(a), static_cast<int32_t>(b));
        const Wide n = static_cast<Wide>(a) * pow2(S);
        ASSERT_TRUE(2 * (n % b) == b || 2 * (n % b) == -b) << "not a tie";
      }
    }
  }
}

template <int First, int Last>
struct DivideShifts {
  static void check() {
    check_divide_shift<First>();
    if (::testing::Test::HasFatalFailure()) return;
    DivideShifts<First + 1, Last>::check();
  }
};
template <int Last>
struct DivideShifts<Last, Last> {
  static void check() { check_divide_shift<Last>(); }
};

TEST(MpoFixedDivide, EveryShiftMatchesExactReference) { DivideShifts<0, 31>::check(); }

TEST(MpoFixedDivide, SignsTiesZeroAndSaturationHandComputed) {
  uint16_t c = 0;
  // 7 / 2 = 3.5: ties away from zero, in every sign combination.
  EXPECT_EQ(mpo_fixed::divide<0>::apply(7, 2, &c), 4);
  EXPECT_EQ(mpo_fixed::divide<0>::apply(-7, 2, &c), -4);
  EXPECT_EQ(mpo_fixed::divide<0>::apply(7, -2, &c), -4);
  EXPECT_EQ(mpo_fixed::divide<0>::apply(-7, -2, &c), 4);
  // 1/3 -> 0, 2/3 -> 1, -2/3 -> -1, 5/3 = 1.67 -> 2.
  EXPECT_EQ(mpo_fixed::divide<0>::apply(1, 3, &c), 0);
  EXPECT_EQ(mpo_fixed::divide<0>::apply(2, 3, &c), 1);
  EXPECT_EQ(mpo_fixed::divide<0>::apply(-2, 3, &c), -1);
  EXPECT_EQ(mpo_fixed::divide<0>::apply(5, 3, &c), 2);
  // Q24 / Q24 -> Q24 with S = 24: 1.0 / 3.0 = 5592405.33 -> 5592405.
  EXPECT_EQ(mpo_fixed::divide<24>::apply(1 << 24, 3 << 24, &c), 5592405);
  // S = 31: 1 * 2^31 / -2^31 = -1 exactly.
  EXPECT_EQ(mpo_fixed::divide<31>::apply(1, kMin, &c), -1);
  EXPECT_EQ(c, 0);
  // Saturation: INT32_MIN / -1 = 2^31; INT32_MAX * 2^31 / 1.
  EXPECT_EQ(mpo_fixed::divide<0>::apply(kMin, -1, &c), kMax);
  EXPECT_EQ(mpo_fixed::divide<31>::apply(kMax, 1, &c), kMax);
  EXPECT_EQ(mpo_fixed::divide<31>::apply(kMin, 1, &c), kMin);
  EXPECT_EQ(c, 3);
  // b = 0: toward the sign of a, counted every time.
  EXPECT_EQ(mpo_fixed::divide<5>::apply(3, 0, &c), kMax);
  EXPECT_EQ(mpo_fixed::divide<5>::apply(-3, 0, &c), kMin);
  EXPECT_EQ(mpo_fixed::divide<5>::apply(0, 0, &c), 0);
  EXPECT_EQ(c, 6);
}

// ---- divide_64_by_32 (Knuth's Algorithm D) and leading_zeros32 ------------------------
// Reference: the host's own 64-bit unsigned division (hardware, independent of the header).

uint32_t random_bits32(std::mt19937_64& rng) {  // a random number of significant bits, 1..32
  const int bits = 1 + static_cast<int>(rng() % 32);
  const uint64_t mask = (static_cast<uint64_t>(1) << bits) - 1;
  return static_cast<uint32_t>((rng() & mask) | (static_cast<uint64_t>(1) << (bits - 1)));
}

// Both forms: the one this build selects and the 32-bit digits a narrow core takes.
::testing::AssertionResult divides_exactly(uint64_t n, uint32_t d) {
  const uint32_t got = mpo_fixed::divide_64_by_32(n, d);
  const uint32_t digits = mpo_fixed::divide_64_by_32_digits(n, d);
  if (got == n / d && digits == n / d) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << n << " / " << d << ": got " << got << " and " << digits << ", want " << n / d;
}

TEST(MpoFixedLongDivision, LeadingZerosOfEveryBitPosition) {
  for (int k = 0; k < 32; ++k) {
    const uint32_t p = static_cast<uint32_t>(1) << k;
    EXPECT_EQ(mpo_fixed::leading_zeros32(p), 31 - k);
    EXPECT_EQ(mpo_fixed::leading_zeros32(p | (p - 1)), 31 - k);  // all ones below
    EXPECT_EQ(mpo_fixed::leading_zeros32_portable(p), 31 - k);
    EXPECT_EQ(mpo_fixed::leading_zeros32_portable(p | (p - 1)), 31 - k);
  }
}

TEST(MpoFixedLongDivision, LeadingZerosOfRandomWordsAgree) {
  std::mt19937 rng(0xC12u);
  for (int k = 0; k < 100000; ++k) {
    const uint32_t x = static_cast<uint32_t>(rng()) >> (rng() % 32);
    if (x == 0) continue;
    int reference = 0;
    while (((x << reference) & 0x80000000u) == 0) ++reference;
    ASSERT_EQ(mpo_fixed::leading_zeros32(x), reference) << x;
    ASSERT_EQ(mpo_fixed::leading_zeros32_portable(x), reference) << x;
  }
}

TEST(MpoFixedLongDivision, EdgesOfDivisorAndQuotient) {
  const uint32_t divisors[] = {1u, 2u, 3u, 0xFFFFu, 0x10000u, 0x10001u, 0x7FFFFFFFu, 0x80000000u,
                               0x80000001u, 0x8000FFFFu, 0x80010000u, 0xFFFF0000u, 0xFFFFFFFEu, 0xFFFFFFFFu};
  for (uint32_t d : divisors) {
    const uint64_t top = static_cast<uint64_t>(d) << 32;  // n < top keeps the quotient in 32 bits
    const uint64_t ns[] = {0u, 1u, d - 1u, d, d + 1u, top - 1u, top - d, top - d - 1u, top / 2u, top / 3u,
                           (top - 1u) & ~static_cast<uint64_t>(0xFFFFu), (top - 1u) & ~static_cast<uint64_t>(0xFFFFFFFFu)};
    for (uint64_t n : ns)
      if (n < top) {
        EXPECT_TRUE(divides_exactly(n, d));
      }
  }
}

TEST(MpoFixedLongDivision, RandomQuotientsAndRemainders) {
  std::mt19937_64 rng(0xD1A6u);
  for (int k = 0; k < 2000000; ++k) {
    const uint32_t d = random_bits32(rng);
    const uint64_t q = random_bits32(rng) >> (rng() % 2 ? 0 : rng() % 32);
    const uint64_t r = rng() % d;
    ASSERT_TRUE(divides_exactly(q * d + r, d));  // q < 2^32, r < d: q d + r < d 2^32
    // The largest remainder and a trial digit that must be corrected: d_hi small, d_lo large.
    const uint32_t hard = 0x80000000u | static_cast<uint32_t>(rng() & 0xFFFFu) | 0xFF00u;
    ASSERT_TRUE(divides_exactly(q * hard + (hard - 1u), hard));
  }
}

// ---- square_root<Qin, Qout> and isqrt64 -------------------------------------------------

// r is sqrt(v) rounded to nearest: (r - 1/2)^2 <= v < (r + 1/2)^2, i.e.
// (2r - 1)^2 <= 4v < (2r + 1)^2, exactly in integers.
::testing::AssertionResult is_rounded_sqrt(Wide v, Wide r) {
  if (r < 0) return ::testing::AssertionFailure() << "negative root";
  const Wide lo = (2 * r - 1) * (2 * r - 1);
  const Wide hi = (2 * r + 1) * (2 * r + 1);
  if (r == 0 ? (4 * v < hi) : (lo <= 4 * v && 4 * v < hi)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "r = " << static_cast<int64_t>(r) << " is not the rounded root";
}

template <int Qin, int Qout>
void check_square_root_one(int32_t a) {
  constexpr int S = 2 * Qout - Qin;
  uint16_t counter = 0;
  const int32_t r = mpo_fixed::square_root<Qin, Qout>::apply(a, &counter);
  ASSERT_EQ(counter, 0) << "square_root never overflows";
  if (a <= 0) {
    ASSERT_EQ(r, 0) << a;
    return;
  }
  ASSERT_TRUE(is_rounded_sqrt(static_cast<Wide>(a) * pow2(S), r))
      << "square_root<" << Qin << ", " << Qout << ">(" << a << ")";
}

template <int Qin, int Qout>
void check_square_root_format() {
  std::vector<int32_t> words = {0, 1, 2, 3, 4, 5, 8, 9, 15, 16, 17, kMax, kMax - 1, -1, kMin, 46340, 46341};
  for (int64_t k : {2, 3, 100, 1000, 4095, 4096, 46339, 46340}) {  // perfect squares and neighbours
    words.push_back(static_cast<int32_t>(k * k));
    words.push_back(static_cast<int32_t>(k * k - 1));
    words.push_back(static_cast<int32_t>(k * k + 1));
  }
  std::mt19937_64 rng(0x5C27u + static_cast<unsigned>(Qin * 64 + Qout));
  for (int k = 0; k < 3000; ++k) words.push_back(random_word(rng));
  for (int32_t a : words) check_square_root_one<Qin, Qout>(a);
}

// Every S = 2 Qout - Qin in 0..31 through Qin = S mod 2 (the result depends on S only).
template <int S>
struct SquareRootShifts {
  static void check() {
    SquareRootShifts<S - 1>::check();
    if (::testing::Test::HasFatalFailure()) return;
    check_square_root_format<S % 2, (S + S % 2) / 2>();
  }
};
template <>
struct SquareRootShifts<-1> {
  static void check() {}
};

TEST(MpoFixedSquareRoot, EveryShiftRoundsToNearest) { SquareRootShifts<31>::check(); }

TEST(MpoFixedSquareRoot, CommonFormatsRoundToNearest) {
  check_square_root_format<24, 24>();
  check_square_root_format<30, 30>();
  check_square_root_format<16, 16>();
  check_square_root_format<30, 15>();
  check_square_root_format<31, 31>();
  check_square_root_format<0, 0>();
}

TEST(MpoFixedSquareRoot, HandComputed) {
  uint16_t c = 0;
  // Q0: sqrt(0, 1, 2, 3, 4) = 0, 1, 1.41 -> 1, 1.73 -> 2, 2.
  const int32_t want[] = {0, 1, 1, 2, 2};
  for (int32_t v = 0; v <= 4; ++v) EXPECT_EQ((mpo_fixed::square_root<0, 0>::apply(v, &c)), want[v]) << v;
  // sqrt(INT32_MAX) = 46340.95 -> 46341; Q24 sqrt(4.0) = 2.0; Q24 sqrt(2.0) = 1.41421356 * 2^24
  // = 23726566.41 -> 23726566: 2 * 2^48 = 562949953421312 < 23726566.5^2 = 562949957878922.25.
  EXPECT_EQ((mpo_fixed::square_root<0, 0>::apply(kMax, &c)), 46341);
  EXPECT_EQ((mpo_fixed::square_root<24, 24>::apply(4 << 24, &c)), 2 << 24);
  EXPECT_EQ((mpo_fixed::square_root<24, 24>::apply(2 << 24, &c)), 23726566);
  // Q31 in and out (S = 31): sqrt(INT32_MAX * 2^31) = 2^31 * sqrt(1 - 2^-31) = 2^31 - 0.5 - tiny.
  EXPECT_EQ((mpo_fixed::square_root<31, 31>::apply(kMax, &c)), kMax);
  EXPECT_EQ((mpo_fixed::square_root<24, 24>::apply(-5, &c)), 0);
  EXPECT_EQ(c, 0);
}

::testing::AssertionResult is_floor_sqrt(int64_t v, int64_t r) {
  const Wide w = v;
  if (r >= 0 && static_cast<Wide>(r) * r <= w && w < static_cast<Wide>(r + 1) * (r + 1))
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "isqrt64(" << v << ") = " << r;
}

TEST(MpoFixedIsqrt64, FullRangeEdges) {
  EXPECT_EQ(mpo_fixed::isqrt64(0), 0);
  EXPECT_EQ(mpo_fixed::isqrt64(1), 1);
  EXPECT_EQ(mpo_fixed::isqrt64(2), 1);
  EXPECT_EQ(mpo_fixed::isqrt64(3), 1);
  EXPECT_EQ(mpo_fixed::isqrt64(4), 2);
  EXPECT_EQ(mpo_fixed::isqrt64(-1), 0);
  EXPECT_EQ(mpo_fixed::isqrt64(kMin64), 0);
  // floor(sqrt(2^63 - 1)) = 3037000499: 3037000499^2 = 9223372030926249001 <= 2^63 - 1 and
  // 3037000500^2 = 9223372037000250000 > 2^63 - 1.
  EXPECT_EQ(mpo_fixed::isqrt64(kMax64), 3037000499LL);
  EXPECT_EQ(mpo_fixed::isqrt64(9223372030926249001LL), 3037000499LL);
  EXPECT_EQ(mpo_fixed::isqrt64(9223372030926249000LL), 3037000498LL);
  EXPECT_EQ(mpo_fixed::isqrt64(static_cast<int64_t>(1) << 62), static_cast<int64_t>(1) << 31);
  EXPECT_EQ(mpo_fixed::isqrt64((static_cast<int64_t>(1) << 62) - 1), (static_cast<int64_t>(1) << 31) - 1);
  for (int k = 0; k < 63; ++k) {
    const int64_t p = static_cast<int64_t>(1) << k;
    EXPECT_TRUE(is_floor_sqrt(p, mpo_fixed::isqrt64(p)));
    EXPECT_TRUE(is_floor_sqrt(p - 1, mpo_fixed::isqrt64(p - 1)));
    EXPECT_TRUE(is_floor_sqrt(p + 1, mpo_fixed::isqrt64(p + 1)));
  }
  EXPECT_TRUE(is_floor_sqrt(kMax64 - 1, mpo_fixed::isqrt64(kMax64 - 1)));
}

TEST(MpoFixedIsqrt32, EverySquareAndItsNeighbours) {
  for (uint32_t r = 0; r < 65536u; ++r) {
    const uint32_t sq = r * r;
    ASSERT_EQ(mpo_fixed::isqrt32_from(sq, 1u << 30), r);
    if (sq > 0) {
      ASSERT_EQ(mpo_fixed::isqrt32_from(sq - 1, 1u << 30), r - 1);
    }
    ASSERT_EQ(mpo_fixed::isqrt32_from(sq + 2 * r, 1u << 30), r);  // (r + 1)^2 - 1, <= 2^32 - 1 for r <= 65535
  }
}

// The first root digit's table: every entry is the bitwise root of its byte times 2^8,
// and the corrected digit the bitwise root of every high half in [2^14, 2^16).
TEST(MpoFixedIsqrt32, TopByteTableAndHighHalfRootMatchTheBitwiseRoot) {
  for (uint32_t b = 64u; b < 256u; ++b)
    ASSERT_EQ(mpo_fixed::kTopByteRoot[b - 64u], mpo_fixed::isqrt32_from(b << 8, 1u << 30)) << b;
  for (uint32_t h = 1u << 14; h < (1u << 16); ++h) ASSERT_EQ(mpo_fixed::isqrt_high_half(h), mpo_fixed::isqrt32_from(h, 1u << 30)) << h;
}

// The normalized root isqrt64 uses: every square and its neighbours in [2^30, 2^32), and a
// stride through the rest (an exhaustive run over all 3.2e9 inputs found no error, 20 s).
TEST(MpoFixedIsqrt32, NormalizedMatchesTheBitwiseRoot) {
  for (uint32_t r = 32768u; r < 65536u; ++r) {
    const uint32_t sq = r * r;
    ASSERT_EQ(mpo_fixed::isqrt32_normalized(sq), r);
    if (sq - 1 >= (1u << 30)) {
      ASSERT_EQ(mpo_fixed::isqrt32_normalized(sq - 1), r - 1);
    }
    ASSERT_EQ(mpo_fixed::isqrt32_normalized(sq + 2 * r), r);
  }
  for (uint64_t x = 1u << 30; x <= 0xFFFFFFFFu; x += 97) {
    const uint32_t w = static_cast<uint32_t>(x);
    ASSERT_EQ(mpo_fixed::isqrt32_normalized(w), mpo_fixed::isqrt32_from(w, 1u << 30)) << w;
  }
}

TEST(MpoFixedIsqrt64, EveryEvenShiftAtTheEdgesOfItsRange) {
  // isqrt64 normalizes by an even shift; both ends of each normalized range, and squares
  // of roots near 2^k, exercise the Newton step and its one correction.
  for (int k = 1; k < 63; ++k) {
    const int64_t p = static_cast<int64_t>(1) << k;
    for (int64_t v : {p - 2, p + 2, p + p / 2, p + p / 2 + 1}) EXPECT_TRUE(is_floor_sqrt(v, mpo_fixed::isqrt64(v)));
  }
  for (int k = 0; k < 32; ++k) {
    const int64_t base = static_cast<int64_t>(1) << k;
    for (int64_t root = base - 3; root <= base + 3; ++root) {
      if (root < 1) continue;
      const int64_t sq = root * root;
      EXPECT_EQ(mpo_fixed::isqrt64(sq), root);
      EXPECT_EQ(mpo_fixed::isqrt64(sq - 1), root - 1);
      if (sq < kMax64 - 2 * root) {
        EXPECT_EQ(mpo_fixed::isqrt64(sq + 2 * root), root);
      }
    }
  }
}

TEST(MpoFixedIsqrt64, RandomValuesAndSquares) {
  std::mt19937_64 rng(0x15027u);
  for (int k = 0; k < 1000000; ++k) {
    const int bits = static_cast<int>(rng() % 64);  // 0..63 significant bits
    const int64_t v = static_cast<int64_t>(rng() & ((static_cast<uint64_t>(1) << bits) - 1));
    ASSERT_TRUE(is_floor_sqrt(v, mpo_fixed::isqrt64(v)));
    const int64_t root = static_cast<int64_t>(rng() % 3037000500ULL);  // root^2 <= INT64_MAX
    const int64_t sq = root * root;
    ASSERT_EQ(mpo_fixed::isqrt64(sq), root);
    if (sq > 0) {
      ASSERT_EQ(mpo_fixed::isqrt64(sq - 1), root - 1);
    }
    if (sq < kMax64 - 2 * root) {
      ASSERT_EQ(mpo_fixed::isqrt64(sq + 2 * root), root);  // (r + 1)^2 - 1
    }
  }
}

}  // namespace
