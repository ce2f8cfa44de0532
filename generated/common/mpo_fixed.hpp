/* mpo_fixed.hpp: the fixed-point arithmetic of the generated estimators (DESIGN.md 6).
 *
 * Copied verbatim by the generator into generated/common/; the bit-true model includes
 * this same file, so emitted code and model share one definition of every operation.
 *
 * C++03, <stdint.h> only: no float/double, heap, STL, exceptions or RTTI. It never relies
 * on int being 32 bits (the C28x int is 16): every product is widened to int64_t first.
 * No undefined behaviour: no signed overflow, no left shift of a negative value, no shift
 * by the width or more (shift counts are template arguments checked at compile time).
 *
 * Words are int32_t in TI's IQn notation: n fractional bits, value = word * 2^-n.
 * Overflow policy: every operation that can overflow saturates to [INT32_MIN, INT32_MAX]
 * and increments the caller's 16-bit saturation counter (saturating itself at 0xFFFF).
 * Defining MPO_FIXED_TRAP before including this file calls mpo_fixed_trap() on overflow
 * instead (host runs that prove none happens); the user provides that function. Designed
 * saturations (count_saturation: a clamp into a proven or declared range) only count.
 */
#ifndef MPO_FIXED_HPP
#define MPO_FIXED_HPP

#include <stdint.h>

#ifdef MPO_FIXED_TRAP
void mpo_fixed_trap();
#endif

/* The small operations (a shift, a saturation, a sum, a product) are forced inline: the
   emitted step passes literal Q formats and rounding modes, and only once inlined are its
   shifts and dispatches folded to constants. Left to its heuristics, GCC keeps them out of
   line in a step of hundreds of operations (x86, mpo_vector_broad_best: 12,700
   instructions per update out of line, a third of that inline). How each compiler is told:
   - GCC and Clang: __attribute__((always_inline)).
   - TI's cl2000 does not define __GNUC__. With its GCC extensions on (the default; it
     then defines __TI_GNU_ATTRIBUTE_SUPPORT__ to 1, SPRU514 Table 2-30 "Predefined C28x
     Macro Names") it takes the same attribute, "the same effect as the FUNC_ALWAYS_INLINE
     pragma" (TI's compiler guides, "Function Attributes"). With them off (--strict_ansi)
     the pragma itself, as _Pragma so that a macro can carry it; in C++ the pragma
     "applies to the next function declared" (FUNC_ALWAYS_INLINE pragma, same guides).
   - Any other compiler: plain inline, left to its heuristics.
   codegen/tests/CMakeLists.txt preprocesses this header with each compiler's macros set
   and checks which definition it selects. A build short of code space (the 256 KB AVR
   proxy of the paper's Euler forms) defines MPO_STEP_OPS_OUT_OF_LINE: the same
   arithmetic, bit for bit, in less flash. */
#if defined(MPO_STEP_OPS_OUT_OF_LINE)
#define MPO_SMALL_OP inline
#elif defined(__GNUC__) || defined(__TI_GNU_ATTRIBUTE_SUPPORT__)
#define MPO_SMALL_OP inline __attribute__((always_inline))
#elif defined(__TI_COMPILER_VERSION__)
#define MPO_SMALL_OP _Pragma("FUNC_ALWAYS_INLINE") inline
#else
#define MPO_SMALL_OP inline
#endif

/* A core whose registers are 64 bits wide (x86-64, AArch64: LP64 or Win64 data models)
   shifts and adds int64_t in one instruction, where a 32-bit one (Cortex-M, the C28x) or
   a 16-bit one (AVR) takes two to six or a run-time-support call. The word operations of
   mpo_step_ops.hpp then keep the 64-bit form (fewer instructions there); elsewhere they
   take 32-bit forms with the same results (codegen/tests/runtime_dot_test.cpp checks both,
   the second build with MPO_FORCE_32BIT_PATHS). */
#include "mpo_c28x.hpp" /* MPO_C28X_INTRINSICS: TI's cl2000, or the host emulation of its intrinsics */

#if (defined(__LP64__) || defined(_WIN64)) && !defined(MPO_FORCE_32BIT_PATHS) && !MPO_C28X_INTRINSICS
#define MPO_NATIVE_64 1
#else
#define MPO_NATIVE_64 0
#endif

namespace mpo_fixed {

/* ---- Compile-time checks of the data model this code relies on (C++03 style). ---- */
template <bool Condition> struct static_check;
template <> struct static_check<true> { enum { ok = 1 }; };
enum {
  check_int16 = static_check<sizeof(int16_t) * 2 == sizeof(int32_t)>::ok,
  check_int64 = static_check<sizeof(int64_t) == 2 * sizeof(int32_t)>::ok,
  /* Right shift of a negative value must be arithmetic (implementation-defined in C++03;
     TI's cl2000, GCC and Clang all shift arithmetically). */
  check_arithmetic_shift = static_check<(-8 >> 1) == -4>::ok,
  check_twos_complement = static_check<(-1 & 3) == 3>::ok
};

static const int32_t kMax = 2147483647;
static const int32_t kMin = -2147483647 - 1;

/* Rounding of a right shift (of a product, a sum or a format change):
   floor: toward minus infinity, IQmath's _IQmpy;
   half_up: add half an LSB, then floor, IQmath's _IQrmpy (ties toward plus infinity);
   half_even: to nearest, ties to the even neighbour (convergent rounding). Ties are common
   where a sum of rounded words drops one or two bits, and half_up rounds every one of them
   up: a bias the state integration accumulates. half_even has none. */
enum Rounding { floor_rounding = 0, half_up_rounding = 1, half_even_rounding = 2 };

/* v / 2^s, 1 <= s <= 62, rounded to nearest with ties to even, without a branch: with
   v = Q 2^s + r (0 <= r < 2^s, the shift being arithmetic), floor((v + 2^(s-1) - 1 +
   (Q & 1)) / 2^s) is Q for r below half, Q + 1 above it, and Q + (Q & 1), the even one,
   at a tie. |v| <= 2^62, so the sum cannot overflow. (The comparison with the tie it
   replaces cost a third more instructions in the inlined x86 step.) */
MPO_SMALL_OP int64_t shift_right_half_even(int64_t v, int s) {
  /* The parity from the low word, AND-ed in 32 bits: a 64-bit AND is a run-time-support
     call on the C28x (SPRU514, "Operations Evaluated With Run-Time-Support Calls"). */
  const int64_t odd = static_cast<int64_t>(static_cast<uint32_t>(static_cast<uint64_t>(v >> s)) & 1u);
  return (v + ((static_cast<int64_t>(1) << (s - 1)) - 1) + odd) >> s;
}

/* A designed saturation (a clamp into a proven or declared range, DESIGN.md 6): counted,
   saturating at 0xFFFF, also in trap mode, where only overflows trap. */
MPO_SMALL_OP void count_saturation(uint16_t* counter) {
  if (*counter != 0xFFFFu) ++*counter;
}

MPO_SMALL_OP void count_overflow(uint16_t* counter) {
#ifdef MPO_FIXED_TRAP
  (void)counter;
  mpo_fixed_trap();
#else
  if (counter != 0 && *counter != 0xFFFFu) ++*counter;
#endif
}

/* The counter of an operation whose result the generator proved to fit its word (the
   interval analysis with at least one bit of headroom, codegen/emit/function_emitter.cpp):
   saturate() then tests nothing. The bit-true model always passes a real counter, so a
   proof that failed would show there as a counted overflow, and here as a mismatch. */
static uint16_t* const proven_in_range = 0;

/* Saturate a 64-bit value into int32_t. */
MPO_SMALL_OP int32_t saturate(int64_t v, uint16_t* counter) {
  if (counter == 0) return static_cast<int32_t>(v); /* proven in range: see proven_in_range */
#if MPO_C28X_INTRINSICS
  if (!mpo_c28x::fits_int32(v)) {
    count_overflow(counter);
    return mpo_c28x::is_negative(v) ? kMin : kMax;
  }
  return static_cast<int32_t>(v);
#endif
  if (v > static_cast<int64_t>(kMax)) { count_overflow(counter); return kMax; }
  if (v < static_cast<int64_t>(kMin)) { count_overflow(counter); return kMin; }
  return static_cast<int32_t>(v);
}

/* Arithmetic right shift of a 64-bit value by S (0 <= S <= 62) with the chosen rounding. */
template <int S, Rounding R> struct shift_right_64 {
  static int64_t apply(int64_t v) {
    enum { check = static_check<(S >= 0 && S <= 62)>::ok };
    if (S == 0) return v;
    if (R == half_even_rounding) return shift_right_half_even(v, S > 0 ? S : 1);
    if (R == half_up_rounding) {
      /* v + 2^(S-1) cannot overflow: |v| <= 2^62 for every product of two int32 words
         (INT32_MIN^2 = 2^62 exactly), and 2^62 + 2^61 < 2^63. */
      return (v + (static_cast<int64_t>(1) << (S > 0 ? S - 1 : 0))) >> S;
    }
    return v >> S;
  }
};

/* Left shift of a 64-bit value by S without shifting a negative value: multiply instead. */
template <int S> struct shift_left_64 {
  static int64_t apply(int64_t v) {
    enum { check = static_check<(S >= 0 && S <= 31)>::ok };
    return v * (static_cast<int64_t>(1) << S);
  }
};

/* Change of format by D bits: D > 0 drops D fractional bits (right shift with rounding),
   D < 0 adds -D fractional bits (left shift, saturating). */
template <int D, Rounding R> struct rescale {
  static int32_t apply(int32_t a, uint16_t* counter) {
    return saturate(shift_right_64<(D > 0 ? D : 0), R>::apply(shift_left_64<(D < 0 ? -D : 0)>::apply(a)), counter);
  }
};

inline int32_t add(int32_t a, int32_t b, uint16_t* counter) {
  return saturate(static_cast<int64_t>(a) + static_cast<int64_t>(b), counter);
}

inline int32_t sub(int32_t a, int32_t b, uint16_t* counter) {
  return saturate(static_cast<int64_t>(a) - static_cast<int64_t>(b), counter);
}

inline int32_t neg(int32_t a, uint16_t* counter) { return saturate(-static_cast<int64_t>(a), counter); }

/* Product of a (IQa) and b (IQb) shifted right by S: the result is IQ(a + b - S).
   S may be negative (the product is then shifted left, saturating). */
template <int S, Rounding R> struct multiply {
  static int32_t apply(int32_t a, int32_t b, uint16_t* counter) {
    const int64_t p = static_cast<int64_t>(a) * static_cast<int64_t>(b);
    if (S >= 0) return saturate(shift_right_64<(S >= 0 ? S : 0), R>::apply(p), counter);
    /* Left shift of a product: at most 2^62 * 2^-S; saturate before it can overflow. */
    const int64_t limit = static_cast<int64_t>(1) << (62 + (S < 0 ? S : 0));
    if (p >= limit || p <= -limit) {
      count_overflow(counter);
      return p > 0 ? kMax : kMin;
    }
    return saturate(shift_left_64<(S < 0 ? -S : 0)>::apply(p), counter);
  }
};

/* Leading zero bits of a nonzero 32-bit word, by halving (five tests, no loop on data). */
inline int leading_zeros32_portable(uint32_t x) {
  int n = 0;
  if (x <= 0x0000FFFFu) { n += 16; x <<= 16; }
  if (x <= 0x00FFFFFFu) { n += 8; x <<= 8; }
  if (x <= 0x0FFFFFFFu) { n += 4; x <<= 4; }
  if (x <= 0x3FFFFFFFu) { n += 2; x <<= 2; }
  if (x <= 0x7FFFFFFFu) n += 1;
  return n;
}

/* The same, one instruction where the compiler has a count-leading-zeros built-in of a
   32-bit type (GCC's; CLZ on the Cortex-M3, LZCNT/BSR on x86; a libgcc routine on the
   AVR): the normalisation of every division and square root (issue 19). */
inline int leading_zeros32(uint32_t x) {
#if MPO_C28X_INTRINSICS
  return mpo_c28x::leading_zeros32(x);
#elif defined(__GNUC__) && defined(__SIZEOF_INT__) && __SIZEOF_INT__ == 4
  return __builtin_clz(x);
#elif defined(__GNUC__) && defined(__SIZEOF_LONG__) && __SIZEOF_LONG__ == 4
  return __builtin_clzl(x);
#else
  return leading_zeros32_portable(x);
#endif
}

/* One base-2^16 digit of Knuth's Algorithm D (TAOCP vol. 2, 4.3.1, steps D3-D4): the
   quotient digit of (top * 2^16 + next) / d for a normalized d (bit 31 set), top < d and
   next < 2^16. The trial digit from d's high half alone is at most 2 too large (Knuth's
   Theorem B); the test against d's low half removes the excess. The only division is
   32 by 32 bits: on the C28x the RTS's u32/u32, 37 cycles (SPRACN6 Table 4), where a
   64-bit '/' costs up to 2631. The short-circuit keeps q * d_lo below 2^32. */
inline uint32_t quotient_digit(uint32_t top, uint32_t next, uint32_t d) {
  const uint32_t d_hi = d >> 16;
  const uint32_t d_lo = d & 0xFFFFu;
  uint32_t q = top / d_hi;
  uint32_t r = top - q * d_hi;
  while (q > 0xFFFFu || q * d_lo > ((r << 16) | next)) {
    --q;
    r += d_hi;
    if (r > 0xFFFFu) break; /* r * 2^16 >= 2^32 > q * d_lo: the test would pass */
  }
  return q;
}

/* floor(n / d) for d > 0 and n < d * 2^32, so that the quotient fits 32 bits: two digits
   of Algorithm D after normalizing d. Exact, with 32-bit divisions only. */
inline uint32_t divide_64_by_32_digits(uint64_t n, uint32_t d) {
  const int s = leading_zeros32(d);
  const uint32_t dn = d << s;
  const uint64_t nn = n << s; /* n < d 2^32 <= 2^(64 - s): no bit is lost */
  const uint32_t top = static_cast<uint32_t>(nn >> 32);
  const uint32_t low = static_cast<uint32_t>(nn);
  const uint32_t q1 = quotient_digit(top, low >> 16, dn);
  /* The partial remainder is below dn < 2^32, so arithmetic modulo 2^32 gives it exactly. */
  const uint32_t rest = ((top << 16) | (low >> 16)) - q1 * dn;
  const uint32_t q0 = quotient_digit(rest, low & 0xFFFFu, dn);
  return (q1 << 16) | q0;
}

/* The same quotient: on a 64-bit core one 64-bit division instruction; elsewhere the
   digits above (a 64-bit '/' there is a run-time-support routine: up to 2631 cycles on the
   C28x, SPRACN6 Table 4). */
inline uint32_t divide_64_by_32(uint64_t n, uint32_t d) {
#if MPO_C28X_INTRINSICS
  return mpo_c28x::divide_64_by_32(n, d);
#elif MPO_NATIVE_64
  return static_cast<uint32_t>(n / d);
#else
  return divide_64_by_32_digits(n, d);
#endif
}

/* num / den rounded to nearest (ties away from zero), saturated into int32_t; den != 0.
   |num| + |den| / 2 is divided as unsigned; a quotient of 2^32 or more saturates without
   dividing. */
inline int32_t rounded_quotient(int64_t num, int32_t den, uint16_t* counter) {
  const bool negative = (num < 0) != (den < 0);
  const uint64_t mag_num = num < 0 ? 0u - static_cast<uint64_t>(num) : static_cast<uint64_t>(num);
  const uint32_t mag_den = den < 0 ? 0u - static_cast<uint32_t>(den) : static_cast<uint32_t>(den);
  const uint64_t n = mag_num + mag_den / 2u;
  if ((n >> 32) >= mag_den) {
    count_overflow(counter);
    return negative ? kMin : kMax;
  }
  const int64_t q = static_cast<int64_t>(divide_64_by_32(n, mag_den));
  return saturate(negative ? -q : q, counter);
}

/* (a * 2^S) / b rounded to nearest (ties away from zero); b == 0 saturates toward the
   sign of a (0 / 0 gives 0 and counts). The result is IQ(a - b + S). 0 <= S <= 31. */
template <int S> struct divide {
  static int32_t apply(int32_t a, int32_t b, uint16_t* counter) {
    enum { check = static_check<(S >= 0 && S <= 31)>::ok };
    if (b == 0) {
      count_overflow(counter);
      return a > 0 ? kMax : (a < 0 ? kMin : 0);
    }
    return rounded_quotient(shift_left_64<S>::apply(a), b, counter);
  }
};

/* floor(n / d), d > 0: the C operator on most cores; on the C28x the SUBCUL division, where
   the operator is a run-time-support call (the square roots' Newton steps). */
inline uint32_t divide_32_by_32(uint32_t n, uint32_t d) {
#if MPO_C28X_INTRINSICS
  return mpo_c28x::divide_64_by_32(n, d);
#else
  return n / d;
#endif
}

/* floor(sqrt(x)) of a 32-bit word, one root bit per step (no division), the first step's
   bit at most `bit` (a power of 4). */
inline uint32_t isqrt32_from(uint32_t x, uint32_t bit) {
  uint32_t result = 0;
  while (bit > x) bit >>= 2;
  while (bit != 0) {
    if (x >= result + bit) {
      x -= result + bit;
      result = (result >> 1) + bit;
    } else {
      result >>= 1;
    }
    bit >>= 2;
  }
  return result;
}

/* floor(sqrt(b 2^8)) for the top byte b = 64..255 of a word >= 2^30 (kTopByteRoot[b - 64]):
   the first root digit of isqrt32_normalized without its eight bit-by-bit steps.
   codegen/tests checks every entry against isqrt32_from. */
static const uint8_t kTopByteRoot[192] = {
  128, 128, 129, 130, 131, 132, 133, 134, 135, 136, 137, 138, 139, 140, 141, 142,
  143, 144, 144, 145, 146, 147, 148, 149, 150, 150, 151, 152, 153, 154, 155, 155,
  156, 157, 158, 159, 160, 160, 161, 162, 163, 163, 164, 165, 166, 167, 167, 168,
  169, 170, 170, 171, 172, 173, 173, 174, 175, 176, 176, 177, 178, 178, 179, 180,
  181, 181, 182, 183, 183, 184, 185, 185, 186, 187, 187, 188, 189, 189, 190, 191,
  192, 192, 193, 193, 194, 195, 195, 196, 197, 197, 198, 199, 199, 200, 201, 201,
  202, 203, 203, 204, 204, 205, 206, 206, 207, 208, 208, 209, 209, 210, 211, 211,
  212, 212, 213, 214, 214, 215, 215, 216, 217, 217, 218, 218, 219, 219, 220, 221,
  221, 222, 222, 223, 224, 224, 225, 225, 226, 226, 227, 227, 228, 229, 229, 230,
  230, 231, 231, 232, 232, 233, 234, 234, 235, 235, 236, 236, 237, 237, 238, 238,
  239, 240, 240, 241, 241, 242, 242, 243, 243, 244, 244, 245, 245, 246, 246, 247,
  247, 248, 248, 249, 249, 250, 250, 251, 251, 252, 252, 253, 253, 254, 254, 255};

/* floor(sqrt(h)) for the high half h = x >> 16 in [2^14, 2^16) of a word x >= 2^30: the
   table's root t of the top byte b = h >> 8 is that root or one less, since
   sqrt(b 2^8 + 255) - sqrt(b 2^8) <= 255 / (2 sqrt(2^14)) < 1; (t + 1)^2 <= 2^16 cannot
   overflow. */
inline uint32_t isqrt_high_half(uint32_t h) {
  uint32_t t = kTopByteRoot[(h >> 8) - 64u];
  if ((t + 1u) * (t + 1u) <= h) ++t;
  return t;
}

/* floor(sqrt(x)) for x >= 2^30: the 8-bit root s of the high half (isqrt_high_half), then
   one Newton step r = s 2^8 + (x - s^2 2^16) / (2 s 2^8), never below the root and, as
   s 2^8 >= 2^15 is within 2^8 of it, less than 2^16 / 2^16 = 1 above it. Tested on every
   square and its neighbours and a stride through the range (codegen/tests); a one-off run
   over all 3.2e9 inputs found no error. */
inline uint32_t isqrt32_normalized(uint32_t x) {
  const uint32_t s = isqrt_high_half(x >> 16); /* in [2^7, 2^8) */
  const uint32_t rest = x - ((s * s) << 16);                                 /* in [0, (2s + 1) 2^16) */
  const uint32_t r = (s << 8) + divide_32_by_32(rest >> 9, s);
  uint32_t root = r > 0xFFFFu ? 0xFFFFu : r;
  if (root * root > x) --root;
  return root;
}

/* floor(sqrt(v)) of a non-negative 64-bit value (v <= 0 gives 0). v is shifted left by an
   even count until one of its top two bits is set; the root s of its high word (16 bits,
   isqrt32_normalized) then gives the 32-bit root with one Newton step, r = s 2^16 + (v - s^2 2^32) / (2 s 2^16),
   whose only division is 32 by 32 bits. That step is never below the root and, as
   s 2^16 >= 2^31 is within 2^16 of it, exceeds it by less than 2^32 / 2^32 = 1: one
   comparison of r^2 finishes it. */
inline int64_t isqrt64(int64_t v) {
  if (v <= 0) return 0;
  const uint64_t u = static_cast<uint64_t>(v);
  const uint32_t high = static_cast<uint32_t>(u >> 32);
  const int zeros = high != 0 ? leading_zeros32(high) : 32 + leading_zeros32(static_cast<uint32_t>(u));
  const int shift = zeros - zeros % 2;
  const uint64_t un = u << shift;
  const uint32_t s = isqrt32_normalized(static_cast<uint32_t>(un >> 32)); /* in [2^15, 2^16) */
  const uint64_t rest = un - (static_cast<uint64_t>(s * s) << 32); /* in [0, (2s + 1) 2^32) */
  const uint32_t step = divide_32_by_32(static_cast<uint32_t>(rest >> 17), s); /* floor(rest / (2 s 2^16)) */
  const uint64_t r = (static_cast<uint64_t>(s) << 16) + step;
  uint32_t root = r > 0xFFFFFFFFu ? 0xFFFFFFFFu : static_cast<uint32_t>(r);
  if (static_cast<uint64_t>(root) * root > un) --root;
  return static_cast<int64_t>(root >> (shift / 2));
}

/* sqrt(v) of a non-negative 64-bit value rounded to nearest and saturated into int32_t:
   r^2 + r < v means sqrt(v) > r + 1/2. */
inline int32_t rounded_root(int64_t v, uint16_t* counter) {
  int64_t r = isqrt64(v);
  if (v - r * r > r) ++r;
  return saturate(r, counter);
}

/* Square root of a (IQ Qin) as IQ Qout, rounded to nearest; a <= 0 gives 0 (like _IQsqrt).
   Needs 2 Qout - Qin in [0, 31] so that a * 2^(2 Qout - Qin) fits 64 bits. */
template <int Qin, int Qout> struct square_root {
  static int32_t apply(int32_t a, uint16_t* counter) {
    enum { S = 2 * Qout - Qin, check = static_check<(S >= 0 && S <= 31)>::ok };
    if (a <= 0) return 0;
    return rounded_root(shift_left_64<(S >= 0 ? S : 0)>::apply(a), counter);
  }
};

/* Select without branches on data the analysis cannot see: c ? a : b. */
inline int32_t select(bool c, int32_t a, int32_t b) { return c ? a : b; }

}  // namespace mpo_fixed

#endif  // MPO_FIXED_HPP
