/* primitives_program.hpp: one C++03 program that runs every primitive of
 * codegen/runtime/mpo_fixed.hpp over a fixed list of inputs (DESIGN.md 6, cross-target proxies).
 *
 * The same source is built for the host, for AVR (16-bit int, run under simavr) and for
 * Cortex-M (soft float, symbols checked). Each group of results (one template instance over
 * all inputs) is reduced to a line "MPO <group> <param> <fnv1a> <count> <saturations>;" so
 * that the host and the AVR outputs can be compared with diff. A 16-bit int product or a
 * shift that depends on int width anywhere in the header changes some digest.
 *
 * Every literal carries an L suffix: on AVR an unsuffixed 0x8000 is an unsigned int and
 * -0x8000 would be +32768, the very trap these proxies exist to catch.
 */
#ifndef MPO_CROSS_PRIMITIVES_PROGRAM_HPP
#define MPO_CROSS_PRIMITIVES_PROGRAM_HPP

#include <stdint.h>

#include "codegen/runtime/mpo_fixed.hpp"

namespace mpo_cross {

static const int32_t kWords[] = {
    0L,           1L,           -1L,         2L,          -3L,         7L,
    32767L,       -32768L,      32768L,      65535L,      65536L,      -65537L,
    46341L,       -46340L,      3355443L,    5033164L,    8388608L,    -8388608L,
    305419896L,   -19088743L,   1073741824L, -1073741824L, 2147483646L, 2147483647L,
    -2147483647L, -2147483647L - 1L};
static const int kWordCount = static_cast<int>(sizeof(kWords) / sizeof(kWords[0]));

static const int64_t kWides[] = {
    0LL, 1LL, -1LL, 2LL, 3LL, 4LL, 5LL, 15LL, 16LL, 17LL, 2147483647LL, 2147483648LL,
    -2147483648LL, -2147483649LL, 4294967295LL, 4294967296LL, 1099511627776LL, -1099511627776LL,
    4611686018427387903LL, 4611686018427387904LL, 9223372030926249001LL, 9223372030926249000LL,
    9223372036854775807LL, -9223372036854775807LL - 1LL, 81985529216486895LL};
static const int kWideCount = static_cast<int>(sizeof(kWides) / sizeof(kWides[0]));

/* FNV-1a over the little-endian octets of each word, written octet by octet (DESIGN.md 6). */
struct Digest {
  uint32_t hash;
  uint16_t count;
  uint16_t saturations;
};

inline void digest_start(Digest& d) {
  d.hash = 2166136261UL;
  d.count = 0;
  d.saturations = 0;
}

inline void digest_word(Digest& d, int32_t word) {
  const uint32_t u = static_cast<uint32_t>(word);
  for (int octet = 0; octet < 4; ++octet) {
    d.hash ^= (u >> (8 * octet)) & 0xFFUL;
    d.hash *= 16777619UL;
  }
  d.count = static_cast<uint16_t>(d.count + 1U);
}

inline void digest_wide(Digest& d, int64_t wide) {
  const uint64_t u = static_cast<uint64_t>(wide);
  digest_word(d, static_cast<int32_t>(static_cast<uint32_t>(u & 0xFFFFFFFFULL)));
  digest_word(d, static_cast<int32_t>(static_cast<uint32_t>(u >> 32)));
}

/* "MPO <group> <+param> <hash> <count> <saturations>;" in hex, into buf (at least 48 chars). */
inline char hex_digit(uint32_t nibble) {
  static const char digits[] = "0123456789abcdef";
  return digits[nibble & 0xFUL];
}

inline int put_hex(char* buf, int at, uint32_t value, int digits) {
  for (int i = digits - 1; i >= 0; --i) buf[at++] = hex_digit(value >> (4 * i));
  return at;
}

inline int format_line(char* buf, const char* group, int param, const Digest& d) {
  int at = 0;
  const char* prefix = "MPO ";
  while (*prefix != 0) buf[at++] = *prefix++;
  while (*group != 0) buf[at++] = *group++;
  buf[at++] = ' ';
  buf[at++] = param < 0 ? '-' : '+';
  at = put_hex(buf, at, static_cast<uint32_t>(param < 0 ? -param : param), 2);
  buf[at++] = ' ';
  at = put_hex(buf, at, d.hash, 8);
  buf[at++] = ' ';
  at = put_hex(buf, at, d.count, 4);
  buf[at++] = ' ';
  at = put_hex(buf, at, d.saturations, 4);
  buf[at++] = ';';
  buf[at] = 0;
  return at;
}

/* ---- One group per template instance; Out::emit(group, param, digest) reports it. ---- */

template <int S, mpo_fixed::Rounding R, class Out> void run_multiply_one(const char* group) {
  Digest d;
  digest_start(d);
  for (int i = 0; i < kWordCount; ++i)
    for (int j = 0; j < kWordCount; ++j)
      digest_word(d, mpo_fixed::multiply<S, R>::apply(kWords[i], kWords[j], &d.saturations));
  Out::emit(group, S, d);
}

/* S from Last down to First (template recursion, C++03). */
template <int First, int Last, class Out> struct run_multiply {
  static void all() {
    run_multiply<First, Last - 1, Out>::all();
    run_multiply_one<Last, mpo_fixed::floor_rounding, Out>("mul_floor");
    run_multiply_one<Last, mpo_fixed::half_up_rounding, Out>("mul_half_up");
    run_multiply_one<Last, mpo_fixed::half_even_rounding, Out>("mul_half_even");
  }
};
template <int First, class Out> struct run_multiply<First, First, Out> {
  static void all() {
    run_multiply_one<First, mpo_fixed::floor_rounding, Out>("mul_floor");
    run_multiply_one<First, mpo_fixed::half_up_rounding, Out>("mul_half_up");
    run_multiply_one<First, mpo_fixed::half_even_rounding, Out>("mul_half_even");
  }
};

template <int D, mpo_fixed::Rounding R, class Out> void run_rescale_one(const char* group) {
  Digest d;
  digest_start(d);
  for (int i = 0; i < kWordCount; ++i)
    digest_word(d, mpo_fixed::rescale<D, R>::apply(kWords[i], &d.saturations));
  Out::emit(group, D, d);
}

template <int First, int Last, class Out> struct run_rescale {
  static void all() {
    run_rescale<First, Last - 1, Out>::all();
    run_rescale_one<Last, mpo_fixed::floor_rounding, Out>("rescale_floor");
    run_rescale_one<Last, mpo_fixed::half_up_rounding, Out>("rescale_half_up");
    run_rescale_one<Last, mpo_fixed::half_even_rounding, Out>("rescale_half_even");
  }
};
template <int First, class Out> struct run_rescale<First, First, Out> {
  static void all() {
    run_rescale_one<First, mpo_fixed::floor_rounding, Out>("rescale_floor");
    run_rescale_one<First, mpo_fixed::half_up_rounding, Out>("rescale_half_up");
    run_rescale_one<First, mpo_fixed::half_even_rounding, Out>("rescale_half_even");
  }
};

template <int S, class Out> void run_divide_one() {
  Digest d;
  digest_start(d);
  for (int i = 0; i < kWordCount; ++i)
    for (int j = 0; j < kWordCount; ++j)
      digest_word(d, mpo_fixed::divide<S>::apply(kWords[i], kWords[j], &d.saturations));
  Out::emit("divide", S, d);
}

template <int Last, class Out> struct run_divide {
  static void all() {
    run_divide<Last - 1, Out>::all();
    run_divide_one<Last, Out>();
  }
};
template <class Out> struct run_divide<0, Out> {
  static void all() { run_divide_one<0, Out>(); }
};

/* square_root<Qin, Qout> depends on S = 2 Qout - Qin only; Qin = S mod 2 reaches every S. */
template <int S, class Out> void run_square_root_one() {
  Digest d;
  digest_start(d);
  for (int i = 0; i < kWordCount; ++i)
    digest_word(d, mpo_fixed::square_root<S % 2, (S + S % 2) / 2>::apply(kWords[i], &d.saturations));
  Out::emit("square_root", S, d);
}

template <int Last, class Out> struct run_square_root {
  static void all() {
    run_square_root<Last - 1, Out>::all();
    run_square_root_one<Last, Out>();
  }
};
template <class Out> struct run_square_root<0, Out> {
  static void all() { run_square_root_one<0, Out>(); }
};

template <class Out> void run_word_ops() {
  Digest d;
  digest_start(d);
  for (int i = 0; i < kWordCount; ++i)
    for (int j = 0; j < kWordCount; ++j) digest_word(d, mpo_fixed::add(kWords[i], kWords[j], &d.saturations));
  Out::emit("add", 0, d);

  digest_start(d);
  for (int i = 0; i < kWordCount; ++i)
    for (int j = 0; j < kWordCount; ++j) digest_word(d, mpo_fixed::sub(kWords[i], kWords[j], &d.saturations));
  Out::emit("sub", 0, d);

  digest_start(d);
  for (int i = 0; i < kWordCount; ++i) digest_word(d, mpo_fixed::neg(kWords[i], &d.saturations));
  Out::emit("neg", 0, d);

  digest_start(d);
  for (int i = 0; i < kWordCount; ++i)
    for (int j = 0; j < kWordCount; ++j)
      digest_word(d, mpo_fixed::select(kWords[i] < kWords[j], kWords[i], kWords[j]));
  Out::emit("select", 0, d);
}

template <class Out> void run_wide_ops() {
  Digest d;
  digest_start(d);
  for (int i = 0; i < kWideCount; ++i) digest_word(d, mpo_fixed::saturate(kWides[i], &d.saturations));
  Out::emit("saturate", 0, d);

  digest_start(d);
  for (int i = 0; i < kWideCount; ++i) digest_wide(d, mpo_fixed::isqrt64(kWides[i]));
  Out::emit("isqrt64", 0, d);

  /* The counter saturates at 0xFFFF. */
  digest_start(d);
  d.saturations = 0xFFFEU;
  for (int i = 0; i < 3; ++i) digest_word(d, mpo_fixed::add(kWords[23], kWords[23], &d.saturations));
  Out::emit("counter_cap", 0, d);
}

template <class Out> void run_all() {
  run_word_ops<Out>();
  run_wide_ops<Out>();
  run_multiply<-31, 62, Out>::all();
  run_rescale<-31, 31, Out>::all();
  run_divide<31, Out>::all();
  run_square_root<31, Out>::all();
  Digest done;
  digest_start(done);
  Out::emit("end", 0, done);
}

}  // namespace mpo_cross

#endif  // MPO_CROSS_PRIMITIVES_PROGRAM_HPP
