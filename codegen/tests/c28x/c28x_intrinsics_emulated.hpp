/* c28x_intrinsics_emulated.hpp: host emulations of the TI C28x compiler intrinsics that
 * codegen/runtime/mpo_c28x.hpp uses (issue 19), so that its C28x path compiles and runs on
 * the host. Include it before any runtime header (or pass it with -include); it defines
 * MPO_C28X_EMULATED_INTRINSICS, which selects that path.
 *
 * Each emulation is written from the instruction's documented operation, not from the
 * portable code it replaces. `long` is 32 bits on the C28x; these take and return host
 * `long` but use only its low 32 bits, as the C28x registers would.
 *
 * Sources (what was retrievable):
 *   - Prototypes: SPRU514 section 7.6 "Using Intrinsics to Access Assembly Language
 *     Statements", Table 7-6. Only the table's first rows were retrievable here, so the
 *     prototypes of __lmax, __lmin, __IQmpy, __norm32 and __rpt_subcul were taken from two
 *     independent public declarations of the cl2000 built-ins that agree (a C2000 clang
 *     port's target defines; a static-analysis vendor's cl2000 header).
 *   - MAXL / MINL "Find the 32-bit Maximum / Minimum" (SPRU430F, Table 6-1), signed: the
 *     unsigned forms are MAXCUL / MINCUL.
 *   - __IQmpy(A, B, N): TI's IQmathLib.h maps _IQNmpy(A, B) to __IQmpy(A, B, N) for N = 1
 *     to 30; _IQmpy truncates (the library's rounding form is _IQrmpy). QMPYL "Signed 32 X
 *     32-bit Multiply (Upper Half)" and IMPYL give the two halves of the exact product.
 *   - CSB ACC "Count Sign Bits": T = the number of leading bits equal to bit 31, minus one
 *     (0..31; 0 and -1 give 31); LSLL ACC,T "Logical Shift Left by T (4:0)" (SPRU430F).
 *     __norm32 is CSB followed by LSLL, the count stored through its pointer.
 *   - SUBCUL ACC,loc32 "Subtract Conditional 32 Bits" (SPRU430F): temp = (ACC << 1) + P(31)
 *     - [loc32] in 33 bits; if temp >= 0, ACC = temp and P = (P << 1) + 1; otherwise ACC:P
 *     shifts left by one. RPT #N repeats it N + 1 times. __rpt_subcul(num, den, remainder,
 *     count) runs RPT #count || SUBCUL ACC,den with P = num and ACC = remainder, returns P
 *     and writes ACC back to remainder. TI's C2000 code generation tools 15.6.0.STS release
 *     notes ("C2000 Unsigned Integer Division Intrinsics") give the prototype with
 *     `unsigned long &remainder` and `int rpt_cnt`, returning the quotient, and say it maps
 *     to SUBCUL ACC,loc32 in a repeat; a public control application calls it as
 *     `remainder = 0; q = __rpt_subcul(dividend, divisor, remainder, 31);`.
 * UNVERIFIED, to confirm against cl2000's assembly output (cl2000 -k) before flight: that
 * __rpt_subcul READS remainder into ACC (the division of a 64-bit numerator relies on it;
 * the notes above show it written, and callers setting it first; the one-step __subcul with
 * the same reference argument would be of no use unless it read it), which neither
 * SPRU514's row text (not retrieved) nor the release notes say in words;
 * and the code cl2000 selects for __IQmpy at each shift. target/BRINGUP.md section 4 lists
 * them among the facts to check at the first build.
 */
#ifndef MPO_C28X_INTRINSICS_EMULATED_HPP
#define MPO_C28X_INTRINSICS_EMULATED_HPP

#include <stdint.h>

#define MPO_C28X_EMULATED_INTRINSICS 1

namespace c28x_emulation {

/* The 32-bit register value of a host long (its low 32 bits), and back. */
inline int32_t register32(long v) { return static_cast<int32_t>(static_cast<uint32_t>(static_cast<unsigned long>(v))); }
inline uint32_t uregister32(unsigned long v) { return static_cast<uint32_t>(v); }

}  // namespace c28x_emulation

/* MAXL ACC,loc32: ACC = loc32 when loc32 > ACC (signed). */
inline long __lmax(long dst, long src) {
  const int32_t a = c28x_emulation::register32(dst);
  const int32_t b = c28x_emulation::register32(src);
  return static_cast<long>(b > a ? b : a);
}

/* MINL ACC,loc32: ACC = loc32 when loc32 < ACC (signed). */
inline long __lmin(long dst, long src) {
  const int32_t a = c28x_emulation::register32(dst);
  const int32_t b = c28x_emulation::register32(src);
  return static_cast<long>(b < a ? b : a);
}

/* IMPYL P,XT,loc32 and QMPYL ACC,XT,loc32 give the low and high halves of the exact signed
   product; ACC:P shifted right by N (ASR64) leaves bits N..N+31 in P. */
inline long __IQmpy(long a, long b, int n) {
  const int64_t product = static_cast<int64_t>(c28x_emulation::register32(a)) *
                          static_cast<int64_t>(c28x_emulation::register32(b));
  return static_cast<long>(static_cast<int32_t>(static_cast<uint32_t>(static_cast<uint64_t>(product >> n))));
}

/* CSB ACC: T = leading bits equal to bit 31, minus one; then LSLL ACC,T. */
inline long __norm32(long src, int* shift) {
  const uint32_t acc = static_cast<uint32_t>(c28x_emulation::register32(src));
  const uint32_t sign = acc >> 31;
  int equal_bits = 1;
  while (equal_bits < 32 && ((acc >> (31 - equal_bits)) & 1u) == sign) ++equal_bits;
  *shift = equal_bits - 1;
  return static_cast<long>(static_cast<int32_t>(acc << *shift));
}

/* One SUBCUL ACC,loc32 step on ACC (acc) and P (p). */
inline void c28x_subcul_step(uint32_t& acc, uint32_t& p, uint32_t loc32) {
  const uint64_t shifted = (static_cast<uint64_t>(acc) << 1) + (p >> 31); /* 33 bits */
  if (shifted >= loc32) {
    acc = static_cast<uint32_t>(shifted - loc32);
    p = (p << 1) + 1u;
  } else {
    acc = static_cast<uint32_t>(shifted);
    p = p << 1;
  }
}

/* RPT #count || SUBCUL ACC,den with P = num and ACC = remainder. */
inline unsigned long __rpt_subcul(unsigned long num, unsigned long den, unsigned long& remainder, int count) {
  uint32_t acc = c28x_emulation::uregister32(remainder);
  uint32_t p = c28x_emulation::uregister32(num);
  for (int k = 0; k <= count; ++k) c28x_subcul_step(acc, p, c28x_emulation::uregister32(den));
  remainder = acc;
  return p;
}

#endif  // MPO_C28X_INTRINSICS_EMULATED_HPP
