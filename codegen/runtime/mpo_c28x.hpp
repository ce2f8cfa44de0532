/* mpo_c28x.hpp: the hot operations of the generated step in TMS320C28x instructions (issue 19).
 *
 * Copied verbatim by the generator into generated/common/ and included by mpo_fixed.hpp. On
 * TI's cl2000, which defines __TMS320C28XX__, each function below replaces a portable form
 * that the C28x would run as a run-time-support call (SPRU514 "Operations Evaluated With
 * Run-Time-Support Calls": 64-bit compare, bitwise logic, multiply and divide) or as a loop.
 * Each returns the same word as the portable form for every input the portable form accepts;
 * the callers in mpo_fixed.hpp and mpo_step_ops.hpp choose it only under MPO_C28X_INTRINSICS.
 *
 * The intrinsics are compiler built-ins: cl2000 needs no declaration. Nothing here can be
 * compiled by cl2000 on this project's machines, so codegen/tests/c28x/
 * c28x_intrinsics_emulated.hpp gives each intrinsic a host emulation written from its
 * documentation and defines MPO_C28X_EMULATED_INTRINSICS; the runtime's exact-reference tests
 * and the generated steps are then built on the host through this path and must equal the
 * bit-true model word for word (codegen/tests/CMakeLists.txt, verification/cross).
 *
 * Intrinsics used, with what this code relies on (the emulation's header cites the sources):
 *   __lmax(a, b), __lmin(a, b)   MAXL / MINL: the signed 32-bit maximum / minimum.
 *   __IQmpy(a, b, n)             bits n..n+31 of the signed 64-bit product a * b, that is
 *                                floor(a * b / 2^n) when it fits 32 bits; n a constant in
 *                                1..30, the range TI's IQmathLib.h passes (_IQ1mpy to _IQ30mpy).
 *   __norm32(x, &t)              CSB ACC then LSLL ACC,T: t = the count of leading bits equal
 *                                to the sign bit, minus one (0..31).
 *   __rpt_subcul(p, d, acc, 31)  RPT #31 || SUBCUL ACC,d with ACC = acc and P = p: 32 steps of
 *                                restoring division of ACC:P by d; returns P, the quotient,
 *                                and leaves the remainder in acc.
 * `long` is 32 bits on the C28x (SPRU514 "Data Types"); every argument and result is passed
 * through int32_t / uint32_t, so the same code is right where `long` is wider (the host).
 *
 * C++03, <stdint.h> only, no UB (see mpo_fixed.hpp).
 */
#ifndef MPO_C28X_HPP
#define MPO_C28X_HPP

#include <stdint.h>

/* MPO_C28X_PORTABLE keeps cl2000 on the portable forms (the same words; target/BRINGUP.md). */
#if (defined(__TMS320C28XX__) && !defined(MPO_C28X_PORTABLE)) || defined(MPO_C28X_EMULATED_INTRINSICS)
#define MPO_C28X_INTRINSICS 1
#else
#define MPO_C28X_INTRINSICS 0
#endif

#if MPO_C28X_INTRINSICS

namespace mpo_c28x {

/* Does the 64-bit value v fit an int32_t? Its high word must be the sign extension of its low
   word: two 32-bit words compared, where `v > INT32_MAX || v < INT32_MIN` takes two calls of
   the run-time-support 64-bit compare. */
inline bool fits_int32(int64_t v) {
  const int32_t high = static_cast<int32_t>(v >> 32);
  const int32_t low = static_cast<int32_t>(static_cast<uint32_t>(static_cast<uint64_t>(v))); /* modulo 2^32, no AND */
  return high == (low >> 31);
}

/* The sign of a 64-bit value from its high word alone. */
inline bool is_negative(int64_t v) { return static_cast<int32_t>(v >> 32) < 0; }

/* a clamped into [lo, hi] (lo <= hi) with MAXL and MINL, no branch. */
inline int32_t clamp32(int32_t a, int32_t lo, int32_t hi) {
  return static_cast<int32_t>(__lmin(__lmax(static_cast<long>(a), static_cast<long>(lo)), static_cast<long>(hi)));
}

/* Leading zero bits of a nonzero word: CSB's count of redundant sign bits is one less than
   the leading zeros of a positive word; a word with bit 31 set has none. */
inline int leading_zeros32(uint32_t x) {
  if (x >= 0x80000000u) return 0;
  int redundant_sign_bits = 0;
  (void)__norm32(static_cast<long>(static_cast<int32_t>(x)), &redundant_sign_bits);
  return redundant_sign_bits + 1;
}

/* floor(n / d) for d > 0 and n < d 2^32: the C28x's restoring division, one SUBCUL per
   quotient bit (RPT #31 || SUBCUL, SPRU430 "SUBCUL ACC,loc32"), about 35 cycles where the
   portable two Knuth digits call the run-time-support u32 / u32 twice. The partial
   remainder starts as the high word, below d, as every SUBCUL step requires; a 32-bit
   numerator has the high word 0. */
inline uint32_t divide_64_by_32(uint64_t n, uint32_t d) {
  unsigned long remainder = static_cast<uint32_t>(n >> 32);
  const unsigned long quotient =
      __rpt_subcul(static_cast<unsigned long>(static_cast<uint32_t>(n)), static_cast<unsigned long>(d),
                   remainder, 31);
  return static_cast<uint32_t>(quotient);
}

/* The IQmpy shifts: __IQmpy takes 1..30 (IQmathLib.h's _IQ1mpy to _IQ30mpy). */
inline bool iqmpy_shift(int s) { return s >= 1 && s <= 30; }

/* __IQmpy(a, b, s) for 1 <= s <= 30 with a literal shift in every call: the intrinsic
   selects its code by the value of the shift, so it is never given a variable. With a
   literal s (the emitted step's formats) the switch folds to one case. */
#define MPO_C28X_IQMPY_CASE(n) \
  case n:                      \
    return static_cast<int32_t>(__IQmpy(static_cast<long>(a), static_cast<long>(b), n));
inline int32_t iqmpy(int32_t a, int32_t b, int s) {
  switch (s) {
    MPO_C28X_IQMPY_CASE(1) MPO_C28X_IQMPY_CASE(2) MPO_C28X_IQMPY_CASE(3) MPO_C28X_IQMPY_CASE(4)
    MPO_C28X_IQMPY_CASE(5) MPO_C28X_IQMPY_CASE(6) MPO_C28X_IQMPY_CASE(7) MPO_C28X_IQMPY_CASE(8)
    MPO_C28X_IQMPY_CASE(9) MPO_C28X_IQMPY_CASE(10) MPO_C28X_IQMPY_CASE(11) MPO_C28X_IQMPY_CASE(12)
    MPO_C28X_IQMPY_CASE(13) MPO_C28X_IQMPY_CASE(14) MPO_C28X_IQMPY_CASE(15) MPO_C28X_IQMPY_CASE(16)
    MPO_C28X_IQMPY_CASE(17) MPO_C28X_IQMPY_CASE(18) MPO_C28X_IQMPY_CASE(19) MPO_C28X_IQMPY_CASE(20)
    MPO_C28X_IQMPY_CASE(21) MPO_C28X_IQMPY_CASE(22) MPO_C28X_IQMPY_CASE(23) MPO_C28X_IQMPY_CASE(24)
    MPO_C28X_IQMPY_CASE(25) MPO_C28X_IQMPY_CASE(26) MPO_C28X_IQMPY_CASE(27) MPO_C28X_IQMPY_CASE(28)
    MPO_C28X_IQMPY_CASE(29) MPO_C28X_IQMPY_CASE(30)
    default:
      return 0; /* not reached: callers test iqmpy_shift first */
  }
}
#undef MPO_C28X_IQMPY_CASE

/* The product of a and b moved s bits right (1 <= s <= 30) with the given rounding
   (0 floor, 1 half up, 2 half even: mpo_fixed::Rounding), for a result the generator proved
   to fit its word: floor from __IQmpy (QMPYL and IMPYL, one 64-bit shift), and the rounding
   from the product's low word, which a 32-bit multiply gives modulo 2^32. Half up adds the
   dropped bit s - 1; half even adds it only when a lower bit is set or the floor is odd. */
inline int32_t product_shifted(int32_t a, int32_t b, int s, int rounding) {
  const int32_t q = iqmpy(a, b, s);
  if (rounding == 0) return q;
  const uint32_t low = static_cast<uint32_t>(a) * static_cast<uint32_t>(b);
  const uint32_t half_bit = (low >> (s - 1)) & 1u;
  if (rounding == 1) return q + static_cast<int32_t>(half_bit);
  const uint32_t below_half = low & ((static_cast<uint32_t>(1) << (s - 1)) - 1u);
  const uint32_t odd = static_cast<uint32_t>(q) & 1u;
  return q + static_cast<int32_t>(half_bit & ((below_half != 0u ? 1u : 0u) | odd));
}

}  // namespace mpo_c28x

#endif  // MPO_C28X_INTRINSICS

#endif  // MPO_C28X_HPP
