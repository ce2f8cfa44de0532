// The dot-product primitives of codegen/runtime/mpo_step_ops.hpp (one term per MAC, one
// rounding at the end) against an exact __int128 computation written here: the sum of the
// exact products scaled to the result format with the same rounding rule, saturated.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "codegen/runtime/mpo_step_ops.hpp"
#include "codegen/tests/exact_reference.hpp"

namespace {

using exact::scale_exact;
using exact::Wide;
using mpo_fixed::Rounding;

struct Term {
  int32_t a, b;
  int na, nb;
  bool minus;
};

// The runtime's two-stage rounding: each term to IQnacc, the sum to IQnr.
Wide two_stage_exact(const std::vector<Term>& terms, int nacc, int nr, Rounding r) {
  Wide acc = 0;
  for (const Term& t : terms) {
    const int s = t.na + t.nb - nacc;
    // Terms are aligned half up when the sum rounds half even (mpo_step::dot_term).
    const Rounding term_rounding = r == mpo_fixed::half_even_rounding ? mpo_fixed::half_up_rounding : r;
    const Wide term = s > 62 ? (r == mpo_fixed::floor_rounding && static_cast<Wide>(t.a) * t.b < 0 ? -1 : 0)
                             : scale_exact(static_cast<Wide>(t.a) * t.b, s, term_rounding);
    acc += t.minus ? -term : term;
  }
  return scale_exact(acc, nacc - nr, r);
}

int32_t runtime_dot(const std::vector<Term>& terms, int nacc, int nr, Rounding r, uint16_t* counter) {
  int64_t acc = 0;
  for (const Term& t : terms) {
    const int64_t term = mpo_step::dot_term(t.a, t.na, t.b, t.nb, nacc, r);
    acc = t.minus ? acc - term : acc + term;
  }
  return mpo_step::dot_finish(acc, nacc, nr, r, counter);
}



TEST(RuntimeDot, RandomTermsMatchTheExactTwoStageRounding) {
  std::mt19937 rng(5);
  std::uniform_int_distribution<int32_t> word(INT32_MIN, INT32_MAX);
  std::uniform_int_distribution<int> format(0, 40), count(2, 9), coin(0, 1);
  int compared = 0, saturated = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    std::vector<Term> terms(static_cast<size_t>(count(rng)));
    int finest = 1000;
    for (Term& t : terms) {
      t = Term{word(rng), word(rng), format(rng), format(rng), coin(rng) == 1};
      finest = std::min(finest, t.na + t.nb);
    }
    // As the generator: the accumulator 2 bits below the products' 2^62 reach and 4 more
    // for up to 9 terms, so the 64-bit sum cannot overflow.
    const int nacc = finest - 6 - std::uniform_int_distribution<int>(0, 30)(rng);
    const int nr = nacc - std::uniform_int_distribution<int>(0, 40)(rng);
    for (Rounding r : {mpo_fixed::floor_rounding, mpo_fixed::half_up_rounding, mpo_fixed::half_even_rounding}) {
      uint16_t counter = 0;
      const int32_t got = runtime_dot(terms, nacc, nr, r, &counter);
      const Wide want = two_stage_exact(terms, nacc, nr, r);
      if (want > INT32_MAX || want < INT32_MIN) {
        ++saturated;
        EXPECT_EQ(got, want > 0 ? INT32_MAX : INT32_MIN);
        EXPECT_EQ(counter, 1u);
      } else {
        ASSERT_EQ(got, static_cast<int32_t>(want)) << "trial " << trial;
        EXPECT_EQ(counter, 0u);
      }
      ++compared;
    }
  }
  EXPECT_GT(saturated, 100);  // both branches exercised
  EXPECT_GT(compared - saturated, 10000);
}

// As the generator emits a dot whose final shift drops many bits (formats.hpp
// kRareTieBits): the terms aligned by floor, some shifted left (an accumulator finer than
// their product) and some right, the sum rounded half up or half even; against the exact
// two-stage value.
TEST(RuntimeDot, FloorAlignedTermsShiftedBothWaysMatchTheExactTwoStageRounding) {
  std::mt19937 rng(19);
  std::uniform_int_distribution<int32_t> word(-(1 << 28), 1 << 28);
  std::uniform_int_distribution<int> format(0, 40), count(2, 9), coin(0, 1), left(0, 6), drop(16, 40);
  int left_terms = 0, right_terms = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    std::vector<Term> terms(static_cast<size_t>(count(rng)));
    for (Term& t : terms) t = Term{word(rng), word(rng), format(rng), format(rng), coin(rng) == 1};
    // Products below 2^56, shifted left by at most 6: every term and the sum stay below 2^62.
    const int nacc = terms[0].na + terms[0].nb + left(rng) - 3;
    const int nr = nacc - drop(rng);
    for (Rounding finish : {mpo_fixed::half_up_rounding, mpo_fixed::half_even_rounding}) {
      int64_t acc = 0;
      Wide exact = 0;
      for (const Term& t : terms) {
        const int shift = nacc - t.na - t.nb;
        if (shift > 6 || shift < -62) continue;  // outside what the generator emits
        (shift > 0 ? left_terms : right_terms) += 1;
        const int64_t term = mpo_step::dot_term(t.a, t.na, t.b, t.nb, nacc, mpo_fixed::floor_rounding);
        acc = t.minus ? acc - term : acc + term;
        const Wide want = scale_exact(static_cast<Wide>(t.a) * t.b, -shift, mpo_fixed::floor_rounding);
        exact += t.minus ? -want : want;
      }
      uint16_t counter = 0;
      const Wide want = scale_exact(exact, nacc - nr, finish);
      if (want > INT32_MAX || want < INT32_MIN) continue;
      ASSERT_EQ(mpo_step::dot_finish(acc, nacc, nr, finish, &counter), static_cast<int32_t>(want)) << "trial " << trial;
      EXPECT_EQ(counter, 0u);
    }
  }
  EXPECT_GT(left_terms, 10000);
  EXPECT_GT(right_terms, 10000);
}

// By hand: 0.5 * 0.25 + 0.75 * 0.5 - 0.125 * 1 = 0.375 in IQ29 words, accumulated in IQ58.
TEST(RuntimeDot, HandComputedSum) {
  const int32_t half = 1 << 28, quarter = 1 << 27, three_quarters = 3 << 27, eighth = 1 << 26, one = 1 << 29;
  std::vector<Term> terms{{half, quarter, 29, 29, false}, {three_quarters, half, 29, 29, false}, {eighth, one, 29, 29, true}};
  uint16_t counter = 0;
  EXPECT_EQ(runtime_dot(terms, 58, 29, mpo_fixed::half_up_rounding, &counter), 3 << 26);
  EXPECT_EQ(counter, 0u);
}

// Ties: 3 LSBs of IQ1 accumulated, 1.5 in IQ0 rounds half up to 2 and floors to 1; -1.5 to
// -1 and -2.
TEST(RuntimeDot, TiesRoundAsTheModeSays) {
  uint16_t counter = 0;
  EXPECT_EQ(mpo_step::dot_finish(3, 1, 0, mpo_fixed::half_up_rounding, &counter), 2);
  EXPECT_EQ(mpo_step::dot_finish(3, 1, 0, mpo_fixed::floor_rounding, &counter), 1);
  EXPECT_EQ(mpo_step::dot_finish(-3, 1, 0, mpo_fixed::half_up_rounding, &counter), -1);
  EXPECT_EQ(mpo_step::dot_finish(-3, 1, 0, mpo_fixed::floor_rounding, &counter), -2);
  EXPECT_EQ(counter, 0u);
}

TEST(RuntimeDot, ClampedFinishSaturatesIntoItsBoundsAndCounts) {
  uint16_t counter = 0;
  // 10.0 in IQ40 into IQ20 clamped to [-4, 4]: 4 << 20, counted once.
  const int64_t ten = static_cast<int64_t>(10) << 40;
  EXPECT_EQ(mpo_step::dot_finish_clamped(ten, 40, 20, -(4 << 20), 4 << 20, mpo_fixed::half_up_rounding, &counter), 4 << 20);
  EXPECT_EQ(counter, 1u);
  EXPECT_EQ(mpo_step::dot_finish_clamped(-ten, 40, 20, -(4 << 20), 4 << 20, mpo_fixed::half_up_rounding, &counter), -(4 << 20));
  EXPECT_EQ(counter, 2u);
  // Inside: unchanged and not counted (3.5).
  const int64_t inside = static_cast<int64_t>(7) << 39;
  EXPECT_EQ(mpo_step::dot_finish_clamped(inside, 40, 20, -(4 << 20), 4 << 20, mpo_fixed::floor_rounding, &counter), 7 << 19);
  EXPECT_EQ(counter, 2u);
}

// ---- add_q / sub_q: one rounding of the exact sum -----------------------------------------

// a 2^-na +- b 2^-nb as IQnr, rounded once from the exact value, saturated.
Wide sum_exact(int32_t a, int na, int32_t b, int nb, bool subtract, int nr, Rounding r) {
  const int fine = std::max(na, nb);
  const Wide sa = static_cast<Wide>(a) * (static_cast<Wide>(1) << (fine - na));
  const Wide sb = static_cast<Wide>(b) * (static_cast<Wide>(1) << (fine - nb));
  return scale_exact(subtract ? sa - sb : sa + sb, fine - nr, r);
}

TEST(RuntimeSum, RandomWordsAndFormatsRoundOnceFromTheExactSum) {
  std::mt19937 rng(11);
  std::uniform_int_distribution<int32_t> word(INT32_MIN, INT32_MAX);
  std::uniform_int_distribution<int> format(-8, 40), apart(0, 30), coin(0, 1), drop(-3, 31);
  int ties = 0;
  for (int trial = 0; trial < 200000; ++trial) {
    // Formats at most 30 bits apart (beyond, the finer word is rounded first, documented);
    // the result at most 31 bits finer than either operand (the generator's limit).
    const int na = format(rng);
    const int nb = na + (coin(rng) ? apart(rng) : -apart(rng));
    const int nr = std::min(na, nb) + std::min(31, drop(rng));
    // Small words too, so that exact ties (a sum on the half-LSB grid) are frequent.
    const int32_t a = coin(rng) ? word(rng) : word(rng) % 64, b = coin(rng) ? word(rng) : word(rng) % 64;
    const bool subtract = coin(rng) == 1;
    for (Rounding r : {mpo_fixed::floor_rounding, mpo_fixed::half_up_rounding, mpo_fixed::half_even_rounding}) {
      uint16_t counter = 0;
      const int32_t got = subtract ? mpo_step::sub_q(a, na, b, nb, nr, r, &counter) : mpo_step::add_q(a, na, b, nb, nr, r, &counter);
      const Wide want = sum_exact(a, na, b, nb, subtract, nr, r);
      if (want > INT32_MAX || want < INT32_MIN) {
        ASSERT_EQ(got, want > 0 ? INT32_MAX : INT32_MIN);
        ASSERT_EQ(counter, 1u);
      } else {
        ASSERT_EQ(got, static_cast<int32_t>(want)) << a << "@" << na << (subtract ? " - " : " + ") << b << "@" << nb << " -> IQ" << nr;
        ASSERT_EQ(counter, 0u);
      }
    }
    const int fine = std::max(na, nb);
    if (fine > nr) {
      const Wide s = sum_exact(a, na, b, nb, subtract, fine, mpo_fixed::floor_rounding);
      if (s % (static_cast<Wide>(1) << (fine - nr)) == (static_cast<Wide>(1) << (fine - nr - 1))) ++ties;
    }
  }
  EXPECT_GT(ties, 1000);  // the tie rule is exercised
}

// The case the single rounding is for: 1 + 1 in IQ1 as IQ0 is 1 (1.0), where rounding each
// word first (0.5 -> 1 with half up) gave 2; half even keeps 0.5 + 0.5 exact as well.
TEST(RuntimeSum, TwoHalvesAreOneNotTwo) {
  uint16_t c = 0;
  EXPECT_EQ(mpo_step::add_q(1, 1, 1, 1, 0, mpo_fixed::half_up_rounding, &c), 1);
  EXPECT_EQ(mpo_step::add_q(1, 1, 1, 1, 0, mpo_fixed::half_even_rounding, &c), 1);
  EXPECT_EQ(mpo_step::add_q(1, 1, 2, 1, 0, mpo_fixed::half_even_rounding, &c), 2);  // 1.5 -> 2
  EXPECT_EQ(mpo_step::sub_q(5, 1, 0, 1, 0, mpo_fixed::half_even_rounding, &c), 2);  // 2.5 -> 2
  EXPECT_EQ(c, 0u);
}

// ---- sqrt_finish: the rounded root of an exact sum ----------------------------------------

TEST(RuntimeNorm, RootOfTheExactSumRoundedToNearest) {
  std::mt19937_64 rng(13);
  for (int trial = 0; trial < 200000; ++trial) {
    const int nr = static_cast<int>(rng() % 40) - 4;
    const int nacc = 2 * nr - static_cast<int>(rng() % 40) + 8;  // 2 nr - nacc <= 8 here, and well below
    const int bits = static_cast<int>(rng() % 61);
    const int64_t acc = static_cast<int64_t>(rng() & ((static_cast<uint64_t>(1) << bits) - 1));
    if (2 * nr - nacc > 31) continue;
    const Wide v = scale_exact(acc, nacc - 2 * nr, mpo_fixed::half_even_rounding);  // the sum in IQ(2 nr)
    if (v >= (static_cast<Wide>(1) << 62)) continue;  // beyond the generator's range for the root's word
    uint16_t counter = 0;
    const int32_t r = mpo_step::sqrt_finish(acc, nacc, nr, mpo_fixed::half_even_rounding, &counter);
    const Wide w = r;
    // r rounds sqrt(v): (2r - 1)^2 <= 4v < (2r + 1)^2 (r = 0: 4v < 1).
    ASSERT_TRUE(r == 0 ? 4 * v < 1 : ((2 * w - 1) * (2 * w - 1) <= 4 * v && 4 * v < (2 * w + 1) * (2 * w + 1)))
        << "sqrt_finish(" << acc << ", " << nacc << ", " << nr << ") = " << r;
    ASSERT_EQ(counter, 0u);
  }
  uint16_t counter = 0;
  EXPECT_EQ(mpo_step::sqrt_finish(-5, 10, 5, mpo_fixed::half_even_rounding, &counter), 0);  // a negative sum
  // sqrt(2) as IQ30 from 2.0 in IQ60: 1518500249.99 -> 1518500250.
  EXPECT_EQ(mpo_step::sqrt_finish(static_cast<int64_t>(2) << 60, 60, 30, mpo_fixed::half_even_rounding, &counter), 1518500250);
  EXPECT_EQ(counter, 0u);
}

// ---- Issue 19: the 32-bit paths equal the exact value the 64-bit ones compute ----

const Rounding kRoundings[] = {mpo_fixed::floor_rounding, mpo_fixed::half_up_rounding, mpo_fixed::half_even_rounding};

int32_t exact_shift_right(int32_t a, int s, Rounding r) { return static_cast<int32_t>(scale_exact(a, s, r)); }

// Every 16-bit word at every shift up to 17 (past its width), for every rounding.
TEST(RuntimeShift32, ExhaustiveOverSixteenBitWords) {
  for (Rounding r : kRoundings)
    for (int s = 0; s <= 17; ++s)
      for (int32_t a = -32768; a <= 32767; ++a) {
        const int32_t got = mpo_step::shift_right32(a, s, r);
        if (got != exact_shift_right(a, s, r)) {
          ADD_FAILURE() << "a " << a << " s " << s << " rounding " << r << ": " << got;
          return;
        }
      }
}

// The edges of every shift: the word's extremes, every tie and its neighbours, and random
// words, s from 0 to 40 (beyond 31 only the sign is left).
TEST(RuntimeShift32, EdgesTiesAndRandomWordsAtEveryShift) {
  std::mt19937_64 rng(19);
  for (Rounding r : kRoundings)
    for (int s = 0; s <= 40; ++s) {
      std::vector<int32_t> words = {INT32_MIN, INT32_MIN + 1, -1, 0, 1, INT32_MAX - 1, INT32_MAX};
      for (int k = 1; k <= 31 && k <= s + 1; ++k) {
        const int64_t p = static_cast<int64_t>(1) << (k - 1);  // 2^(k-1): a tie at s = k
        for (int64_t d : {-1, 0, 1})
          for (int64_t sign : {-1, 1}) {
            const int64_t v = sign * (p + d);
            if (v >= INT32_MIN && v <= INT32_MAX) words.push_back(static_cast<int32_t>(v));
            const int64_t v3 = sign * (3 * p + d);  // 1.5 LSB: a tie with an odd floor
            if (v3 >= INT32_MIN && v3 <= INT32_MAX) words.push_back(static_cast<int32_t>(v3));
          }
      }
      for (int k = 0; k < 2000; ++k) words.push_back(static_cast<int32_t>(static_cast<uint32_t>(rng())));
      for (int32_t a : words)
        ASSERT_EQ(mpo_step::shift_right32(a, s, r), exact_shift_right(a, s, r)) << "a " << a << " s " << s << " r " << r;
    }
}

// to_format, clamp_q and less_q, now in 32 bits where the format gets coarser, against the
// exact value: a format change is the rounded word saturated; a clamp bounds it; less
// compares floors.
TEST(RuntimeShift32, FormatChangeClampAndLessMatchExactValues) {
  std::mt19937_64 rng(1919);
  for (int k = 0; k < 200000; ++k) {
    const int32_t a = static_cast<int32_t>(static_cast<uint32_t>(rng()));
    const int32_t b = static_cast<int32_t>(static_cast<uint32_t>(rng())) >> static_cast<int>(rng() % 31);
    const int na = static_cast<int>(rng() % 40), nb = static_cast<int>(rng() % 40);
    int nr = static_cast<int>(rng() % 40);
    if (nr > na + 31) nr = na + 31;  // the generator keeps left shifts within 31 bits
    const Rounding r = kRoundings[rng() % 3];
    const Wide v = scale_exact(a, na - nr, r);
    const int32_t expected = v > INT32_MAX ? INT32_MAX : (v < INT32_MIN ? INT32_MIN : static_cast<int32_t>(v));
    uint16_t counter = 0;
    ASSERT_EQ(mpo_step::to_format(a, na, nr, r, &counter), expected) << a << " " << na << " -> " << nr;
    ASSERT_EQ(counter, expected == v ? 0u : 1u);
    const int32_t lo = -(INT32_MAX >> static_cast<int>(rng() % 31)), hi = INT32_MAX >> static_cast<int>(rng() % 31);
    const int32_t clamped = v > hi ? hi : (v < lo ? lo : static_cast<int32_t>(v));
    counter = 0;
    ASSERT_EQ(mpo_step::clamp_q(a, na, nr, lo, hi, r, &counter), clamped);
    ASSERT_EQ(counter, clamped == v ? 0u : 1u);
    const int m = na < nb ? na : nb;
    const bool less = scale_exact(a, na - m, mpo_fixed::floor_rounding) < scale_exact(b, nb - m, mpo_fixed::floor_rounding);
    ASSERT_EQ(mpo_step::less_q(a, na, b, nb), less) << a << " " << na << " " << b << " " << nb;
  }
}

// A clamp into a finer format compares the word against bounds brought to its format: at
// every left shift, bounds on and off the 2^k grid (INT32_MIN, INT32_MAX among them) and
// the words next to each bound's image.
TEST(RuntimeShift32, ClampIntoAFinerFormatAtItsBounds) {
  for (int k = 1; k <= 31; ++k) {
    const int64_t g = static_cast<int64_t>(1) << k;
    const std::vector<int64_t> bounds = {INT32_MIN, INT32_MIN + 1, -3 * g, -3 * g + 1, -1, 0, 1, 3 * g - 1, 3 * g,
                                         INT32_MAX - 1, INT32_MAX};
    for (int64_t lo64 : bounds)
      for (int64_t hi64 : bounds) {
        if (lo64 > hi64 || lo64 < INT32_MIN || hi64 > INT32_MAX) continue;
        const int32_t lo = static_cast<int32_t>(lo64), hi = static_cast<int32_t>(hi64);
        for (int64_t centre : {lo64 >> k, hi64 >> k, static_cast<int64_t>(0), static_cast<int64_t>(INT32_MIN),
                               static_cast<int64_t>(INT32_MAX)})
          for (int64_t d = -2; d <= 2; ++d) {
            const int64_t a64 = centre + d;
            if (a64 < INT32_MIN || a64 > INT32_MAX) continue;
            const int32_t a = static_cast<int32_t>(a64);
            const Wide v = static_cast<Wide>(a) * g;
            const int32_t expected = v > hi ? hi : (v < lo ? lo : static_cast<int32_t>(v));
            uint16_t counter = 0;
            ASSERT_EQ(mpo_step::clamp_q(a, 0, k, lo, hi, mpo_fixed::half_even_rounding, &counter), expected)
                << "a " << a << " k " << k << " lo " << lo << " hi " << hi;
            ASSERT_EQ(counter, expected == v ? 0u : 1u);
          }
      }
  }
}

}  // namespace
