// Q formats (issue 3, stage 4; DESIGN.md section 6): every live node gets an int32 word
// with n fractional bits (TI's IQn), chosen from its range with at least the configured
// headroom, and the per-operation constraints that keep every shift inside the runtime
// primitives' limits. The emitter and the bit-true model both read this one table.
#pragma once

#include <cstdint>
#include <vector>

#include "codegen/ranges/range_analysis.hpp"

namespace mpo::ir {

enum class Rounding { floor, half_up, half_even };  // mpo_fixed::floor_rounding / half_up_rounding / half_even_rounding

// The runtime's enumerator for a rounding, as emitted code names it ("mpo_fixed::...").
const char* runtime_rounding_name(Rounding rounding);

struct FixedPointOptions {
  int headroom_bits = 1;           // at least 1 (issue 3)
  Rounding rounding = Rounding::half_even;
  int max_fraction_bits = 60;
  int min_fraction_bits = -16;
};

struct NodeFormat {
  bool live = false;
  bool boolean = false;
  int n = 0;                // fractional bits of the word
  int32_t constant_word = 0;  // quantized constant (round to nearest)
  int32_t clamp_lo = 0;       // clamp bounds in this format (rounded inward)
  int32_t clamp_hi = 0;
  int accumulator_n = 0;      // dot: fractional bits of the 64-bit accumulator
  bool saturates = false;   // clamp or profiled range: may saturate, counted per signal
  int saturation_index = -1;  // its counter, when it saturates
};

struct FixedFormats {
  std::vector<NodeFormat> nodes;
  std::vector<NodeRange> ranges;
  int saturation_counters = 0;
  FixedPointOptions options;
};

// Fractional bits for a range of magnitude m with h bits of headroom: the largest n with
// m * 2^h < 2^(31 - n).
int fraction_bits_for(double magnitude, int headroom_bits, int min_bits, int max_bits);

FixedFormats choose_formats(const Graph& graph, const std::vector<NodeRange>& ranges, const FixedPointOptions& options);

}  // namespace mpo::ir
