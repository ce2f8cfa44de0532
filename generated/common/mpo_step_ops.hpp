/* mpo_step_ops.hpp: the operations of the generated step's dataflow graph (issue 3).
 *
 * One function per graph operation, with the operands' and the result's Q formats as
 * plain int arguments. The emitted code calls them with literal formats (the compiler folds
 * the shifts once the small ones are inlined, MPO_SMALL_OP in mpo_fixed.hpp); the bit-true model calls the very same functions with the
 * formats from its table. So the integer semantics are written once, here.
 *
 * C++03, <stdint.h> only, no UB (see mpo_fixed.hpp). Format differences are bounded by the
 * generator (codegen/qformat/formats.cpp): left shifts never exceed 31 bits.
 */
#ifndef MPO_STEP_OPS_HPP
#define MPO_STEP_OPS_HPP

#include "mpo_fixed.hpp"
#include "mpo_math.hpp"

namespace mpo_step {

typedef mpo_fixed::Rounding Rounding;

/* v * 2^shift for shift >= 0 (0..31; the generator guarantees no 64-bit overflow), or
   v / 2^-shift rounded for shift < 0 (any count: beyond 62 bits only the sign is left). */
MPO_SMALL_OP int64_t shift64(int64_t v, int shift, Rounding rounding) {
  if (shift >= 0) return v * (static_cast<int64_t>(1) << (shift > 31 ? 31 : shift));
  const int s = -shift;
  if (s > 62) return (rounding == mpo_fixed::floor_rounding && v < 0) ? -1 : 0;
  if (rounding == mpo_fixed::half_even_rounding) return mpo_fixed::shift_right_half_even(v, s);
  if (rounding == mpo_fixed::half_up_rounding) {
    /* |v| < 2^62 here (a product of two words or a shifted word), so this cannot overflow. */
    return (v + (static_cast<int64_t>(1) << (s - 1))) >> s;
  }
  return v >> s;
}

/* A word a moved to a format s bits coarser (s >= 0), rounded, in 32-bit arithmetic: the
   same value as shift64(a, -s, rounding) for every int32 a and s (a word shifted right
   cannot leave its word), without the 64-bit shifts, additions and compares a 32-bit
   core spends two or more instructions on, and a 16-bit one a run-time-support call
   (issue 19). With q = floor(a / 2^s) and r = a mod 2^s (the low s bits):
   floor q; half_up q + bit s-1 of a (r >= 2^(s-1)); half_even q + 1 when r is above half,
   or exactly half and q odd: q + ((r + 2^(s-1) - 1 + (q & 1)) >> s), the sum in uint32
   (below 2^s + 2^(s-1) < 2^32). Beyond 31 bits only the sign is left: floor gives -1 or 0,
   the others 0 (|a| <= 2^31 <= 2^(s-1), a tie at a = -2^31, s = 32, going to the even 0). */
MPO_SMALL_OP int32_t shift_right32(int32_t a, int s, Rounding rounding) {
#if MPO_NATIVE_64
  return static_cast<int32_t>(shift64(a, -s, rounding));
#else
  if (s == 0) return a;
  if (s > 31) return rounding == mpo_fixed::floor_rounding ? (a < 0 ? -1 : 0) : 0;
  const int32_t q = a >> s;
  if (rounding == mpo_fixed::floor_rounding) return q;
  if (rounding == mpo_fixed::half_up_rounding) return q + ((a >> (s - 1)) & 1);
  const uint32_t low = static_cast<uint32_t>(a) & ((static_cast<uint32_t>(1) << s) - 1u);
  const uint32_t up = (low + ((static_cast<uint32_t>(1) << (s - 1)) - 1u) + static_cast<uint32_t>(q & 1)) >> s;
  return q + static_cast<int32_t>(up);
#endif
}

/* One term of a dot product (a MAC): the exact 64-bit product of IQna and IQnb words moved
   to the accumulator's IQnacc, nacc <= na + nb (a right shift, rounded; a term more than
   62 bits below the accumulator's LSB is 0). The generator chooses nacc so that the sum
   of the terms cannot overflow int64_t. With half_even the terms are aligned half up: a
   product of two words ties only when its dropped bits are exactly 10...0, and the tie
   test per term doubled the step's code on a 16-bit target; the sum's one rounding to the
   result (dot_finish) is half even. */
MPO_SMALL_OP int64_t dot_term(int32_t a, int na, int32_t b, int nb, int nacc, Rounding rounding) {
  const Rounding term = rounding == mpo_fixed::half_even_rounding ? mpo_fixed::half_up_rounding : rounding;
  return shift64(static_cast<int64_t>(a) * static_cast<int64_t>(b), nacc - (na + nb), term);
}

/* The accumulated sum (IQnacc) rounded once to IQnr, nr <= nacc, saturated and counted. */
MPO_SMALL_OP int32_t dot_finish(int64_t acc, int nacc, int nr, Rounding rounding, uint16_t* counter) {
  return mpo_fixed::saturate(shift64(acc, nr - nacc, rounding), counter);
}

/* The same, saturated into [lo, hi] (words of IQnr, lo <= hi) and counted: a clamp applied to the
   exact sum, so the sum needs no word of its own. */
MPO_SMALL_OP int32_t dot_finish_clamped(int64_t acc, int nacc, int nr, int32_t lo, int32_t hi, Rounding rounding,
                                  uint16_t* counter) {
  const int64_t v = shift64(acc, nr - nacc, rounding);
#if MPO_C28X_INTRINSICS
  /* Beyond int32 the sign picks the bound; inside, MAXL and MINL on the low word. */
  if (!mpo_c28x::fits_int32(v)) {
    mpo_fixed::count_saturation(counter);
    return mpo_c28x::is_negative(v) ? lo : hi;
  }
  const int32_t w = static_cast<int32_t>(v);
  const int32_t clamped = mpo_c28x::clamp32(w, lo, hi);
  if (clamped != w) mpo_fixed::count_saturation(counter);
  return clamped;
#else
  if (v > hi) { mpo_fixed::count_saturation(counter); return hi; }
  if (v < lo) { mpo_fixed::count_saturation(counter); return lo; }
  return static_cast<int32_t>(v);
#endif
}

/* a * 2^k for 1 <= k <= 31 when the result is known to fit its word: a 32-bit shift of the
   bits (unsigned, so that no negative value is shifted). */
MPO_SMALL_OP int32_t shift_left32_fitting(int32_t a, int k) {
  return static_cast<int32_t>(static_cast<uint32_t>(a) << k);
}

/* A word to another format: to a coarser one in 32 bits (it cannot overflow); to a finer
   one in 32 bits where the generator proved the result fits (proven_in_range), else
   through 64 bits, saturated. */
MPO_SMALL_OP int32_t to_format(int32_t a, int na, int nr, Rounding rounding, uint16_t* counter) {
#if !MPO_NATIVE_64
  if (nr <= na) return shift_right32(a, na - nr, rounding);
  if (counter == mpo_fixed::proven_in_range) return shift_left32_fitting(a, nr - na);
#endif
  return mpo_fixed::saturate(shift64(a, nr - na, rounding), counter);
}

/* a (IQna) plus or minus b (IQnb) as IQnr, rounded once: both words are aligned exactly to
   the finer format (to at most 30 bits below the coarser one, so |a|, |b| < 2^61 there)
   and the exact sum is rounded. Rounding each operand first would round twice: dropping
   one bit from each of two words ties half the time, +1/2 LSB each with half_up, a
   bias of 1/2 LSB per sum that the state integration accumulates. Only when the formats
   lie more than 30 bits apart is the finer word rounded first (by 2^-30 of the other). */
MPO_SMALL_OP int32_t sum_q(int32_t a, int na, int32_t b, int nb, bool subtract, int nr, Rounding rounding,
                     uint16_t* counter) {
  const int fine = na > nb ? na : nb;
  const int coarse = na < nb ? na : nb;
  int w = fine < coarse + 30 ? fine : coarse + 30;
  if (w < nr) w = nr; /* a finer result: both shifts are exact left shifts */
  const int64_t sa = shift64(a, w - na, rounding);
  const int64_t sb = shift64(b, w - nb, rounding);
  return mpo_fixed::saturate(shift64(subtract ? sa - sb : sa + sb, nr - w, rounding), counter);
}

MPO_SMALL_OP int32_t add_q(int32_t a, int na, int32_t b, int nb, int nr, Rounding rounding, uint16_t* counter) {
  return sum_q(a, na, b, nb, false, nr, rounding, counter);
}

MPO_SMALL_OP int32_t sub_q(int32_t a, int na, int32_t b, int nb, int nr, Rounding rounding, uint16_t* counter) {
  return sum_q(a, na, b, nb, true, nr, rounding, counter);
}

MPO_SMALL_OP int32_t neg_q(int32_t a, uint16_t* counter) { return mpo_fixed::neg(a, counter); }

/* The product of IQna and IQnb is IQ(na + nb); shifted to IQnr (shift na + nb - nr in
   [-31, 62], guaranteed by the generator). Rounded as the configuration says: half up
   under half_even (a tie is rare in a product, and half up is cheaper) was tried in issue
   19: it moved ekf_quat_bias_broad from 0.0009 to 0.012 deg (largest rotation from the
   double reference on BROAD trial 15; the floor is 0.01): its covariance products tie
   often enough for half up's bias to build up. */
MPO_SMALL_OP int32_t mul_q(int32_t a, int na, int32_t b, int nb, int nr, Rounding rounding, uint16_t* counter) {
  const int shift = nr - na - nb;
#if MPO_C28X_INTRINSICS
  if (counter == mpo_fixed::proven_in_range && mpo_c28x::iqmpy_shift(-shift))
    return mpo_c28x::product_shifted(a, b, -shift, rounding);
#endif
  const int64_t p = static_cast<int64_t>(a) * static_cast<int64_t>(b);
  if (shift > 0) {
    /* |p| <= 2^62: a left shift by `shift` stays in int64 only below 2^(62 - shift). */
    const int64_t limit = static_cast<int64_t>(1) << (62 - shift);
    if (p >= limit || p <= -limit) {
      mpo_fixed::count_overflow(counter);
      return p > 0 ? mpo_fixed::kMax : mpo_fixed::kMin;
    }
  }
  return mpo_fixed::saturate(shift64(p, shift, rounding), counter);
}

/* IQna / IQnb as IQnr, rounded to nearest (ties away from zero). The numerator is first
   brought to IQ min(na, nr + nb), so the remaining left shift nr + nb - na' is in [0, 31].
   Division by zero saturates toward the numerator's sign (0/0 gives 0) and counts. */
inline int32_t div_q(int32_t a, int na, int32_t b, int nb, int nr, Rounding rounding, uint16_t* counter) {
  const int na2 = na < nr + nb ? na : nr + nb;
  const int64_t num0 = shift64(a, na2 - na, rounding);
  const int s = nr + nb - na2;
  if (b == 0) {
    mpo_fixed::count_overflow(counter);
    return num0 > 0 ? mpo_fixed::kMax : (num0 < 0 ? mpo_fixed::kMin : 0);
  }
  return mpo_fixed::rounded_quotient(num0 * (static_cast<int64_t>(1) << (s > 31 ? 31 : s)), b, counter);
}

/* sqrt of IQna as IQnr, rounded to nearest; a <= 0 gives 0. The input is first brought to
   IQ min(na, 2 nr) so the remaining left shift 2 nr - na' is in [0, 31]. */
inline int32_t sqrt_q(int32_t a, int na, int nr, Rounding rounding, uint16_t* counter) {
  if (a <= 0) return 0;
  const int na2 = na < 2 * nr ? na : 2 * nr;
  const int64_t v0 = shift64(a, na2 - na, rounding);
  const int s = 2 * nr - na2;
  return mpo_fixed::rounded_root(v0 * (static_cast<int64_t>(1) << (s > 31 ? 31 : s)), counter);
}

/* The square root of a dot product's exact sum (IQnacc) as IQnr, rounded to nearest: the
   sum is never rounded to a 32-bit word, so a vector that is short against its interval
   keeps its bits. A sum <= 0 gives 0. The generator keeps 2 nr - nacc <= 31, and the sum
   moved to IQ(2 nr) is the square of a word, so it stays below 2^62. */
inline int32_t sqrt_finish(int64_t acc, int nacc, int nr, Rounding rounding, uint16_t* counter) {
  if (acc <= 0) return 0;
  return mpo_fixed::rounded_root(shift64(acc, 2 * nr - nacc, rounding), counter);
}

/* Clamp into [lo, hi] (words in IQnr, lo <= hi as the generator emits them): counts when it acts. */
MPO_SMALL_OP int32_t clamp_q(int32_t a, int na, int nr, int32_t lo, int32_t hi, Rounding rounding, uint16_t* counter) {
#if MPO_NATIVE_64
  const int64_t v = shift64(a, nr - na, rounding);
  if (v > hi) { mpo_fixed::count_saturation(counter); return hi; }
  if (v < lo) { mpo_fixed::count_saturation(counter); return lo; }
  return static_cast<int32_t>(v);
#else
  if (nr <= na) { /* to a coarser format: compared in 32 bits */
    const int32_t w = shift_right32(a, na - nr, rounding);
#if MPO_C28X_INTRINSICS
    const int32_t clamped = mpo_c28x::clamp32(w, lo, hi);
    if (clamped != w) mpo_fixed::count_saturation(counter);
    return clamped;
#endif
    if (w > hi) { mpo_fixed::count_saturation(counter); return hi; }
    if (w < lo) { mpo_fixed::count_saturation(counter); return lo; }
    return w;
  }
  /* To a finer format (k <= 31 bits left): the bounds are brought to a's format instead,
     so a is compared in 32 bits and shifted only once it is known to fit. a 2^k > hi
     exactly when a > floor(hi / 2^k); a 2^k < lo exactly when a <= floor((lo - 1) / 2^k),
     which is floor(lo / 2^k) - 1 when lo is a multiple of 2^k and floor(lo / 2^k) when it
     is not. With literal bounds and formats both fold to constants. */
  const int k = nr - na;
  const int32_t hi_in_a = hi >> k;
  const bool lo_on_the_grid = (static_cast<uint32_t>(lo) & ((static_cast<uint32_t>(1) << k) - 1u)) == 0u;
  const int32_t lo_in_a = (lo >> k) - (lo_on_the_grid ? 1 : 0);
  if (a > hi_in_a) { mpo_fixed::count_saturation(counter); return hi; }
  if (a <= lo_in_a) { mpo_fixed::count_saturation(counter); return lo; }
  return shift_left32_fitting(a, k);
#endif
}

/* a < b, compared in the coarser of the two formats (floor of the finer one): both words
   shifted right, so in 32 bits. */
MPO_SMALL_OP bool less_q(int32_t a, int na, int32_t b, int nb) {
  const int m = na < nb ? na : nb;
  return shift_right32(a, na - m, mpo_fixed::floor_rounding) < shift_right32(b, nb - m, mpo_fixed::floor_rounding);
}

MPO_SMALL_OP int32_t select_q(bool c, int32_t a, int na, int32_t b, int nb, int nr, Rounding rounding, uint16_t* counter) {
  return c ? to_format(a, na, nr, rounding, counter) : to_format(b, nb, nr, rounding, counter);
}

/* total plus the n saturation counters of a step (each at most 0xFFFF, n < 2^16, so the
   sum stays below 2^32): the step's Outputs::saturations. On a 64-bit core GCC and Clang
   vectorise the plain loop; a 32-bit core pays a compare and a branch per counter there
   (47 counters: about 95 of mpo_vector_broad_best's Cortex-M3 instructions per step), so
   it takes sixteen, then four, per iteration (issue 19; 3,324 -> 3,247 there). The first operand of each sum is uint32_t, so
   the sums are never done in a 16-bit int. */
MPO_SMALL_OP uint32_t counter_total(uint32_t total, const uint16_t* c, int n) {
  int i = 0;
#if !MPO_NATIVE_64
  for (; i + 16 <= n; i += 16)
    total += static_cast<uint32_t>(c[i]) + c[i + 1] + c[i + 2] + c[i + 3] + c[i + 4] + c[i + 5] + c[i + 6] + c[i + 7] +
             c[i + 8] + c[i + 9] + c[i + 10] + c[i + 11] + c[i + 12] + c[i + 13] + c[i + 14] + c[i + 15];
  for (; i + 4 <= n; i += 4) total += static_cast<uint32_t>(c[i]) + c[i + 1] + c[i + 2] + c[i + 3];
#endif
  for (; i < n; ++i) total += c[i];
  return total;
}

/* ---- Math functions (mpo_math.hpp): radians in the graph, binary angles inside. ---- */

/* The quantized polynomials of one configuration (emitted as constant tables). */
struct math_tables {
  mpo_math::polynomial sin;
  mpo_math::polynomial cos;
  mpo_math::polynomial atan;
};

/* IQna radians to a binary angle (full turn = 2^32), modular: a * K with
   K = round(2^33 / pi) = 2^34 / (2 pi), then dropping na + 2 bits. */
inline uint32_t radians_to_binary(int32_t a, int na, Rounding rounding) {
  const int64_t K = static_cast<int64_t>(2734261102LL);
  const int64_t turns = shift64(static_cast<int64_t>(a) * K, -(na + 2), rounding);
  return static_cast<uint32_t>(static_cast<uint64_t>(turns)); /* modulo 2^32: no 64-bit AND */
}

inline int32_t sin_q(int32_t a, int na, int nr, const math_tables& t, Rounding rounding, uint16_t* counter) {
  const int32_t s = mpo_math::sin_binary_angle(radians_to_binary(a, na, rounding), t.sin, t.cos, counter);
  return to_format(s, 30, nr, rounding, counter);
}

inline int32_t cos_q(int32_t a, int na, int nr, const math_tables& t, Rounding rounding, uint16_t* counter) {
  const int32_t c = mpo_math::cos_binary_angle(radians_to_binary(a, na, rounding), t.sin, t.cos, counter);
  return to_format(c, 30, nr, rounding, counter);
}

/* atan2 of y (IQny) and x (IQnx), both first brought to the coarser format, as IQnr radians. */
inline int32_t atan2_q(int32_t y, int ny, int32_t x, int nx, int nr, const math_tables& t, Rounding rounding,
                       uint16_t* counter) {
  const int m = ny < nx ? ny : nx;
  const int32_t angle = mpo_math::atan2_binary_angle(to_format(y, ny, m, rounding, counter),
                                                     to_format(x, nx, m, rounding, counter), t.atan, counter);
  return to_format(mpo_math::binary_angle_to_iq29(angle), 29, nr, rounding, counter);
}

/* asin of IQna (taken to IQ30, [-1, 1]) as IQnr radians. */
inline int32_t asin_q(int32_t a, int na, int nr, const math_tables& t, Rounding rounding, uint16_t* counter) {
  const int32_t angle = mpo_math::asin_binary_angle(to_format(a, na, 30, rounding, counter), t.atan, counter);
  return to_format(mpo_math::binary_angle_to_iq29(angle), 29, nr, rounding, counter);
}

}  // namespace mpo_step

#endif  // MPO_STEP_OPS_HPP
