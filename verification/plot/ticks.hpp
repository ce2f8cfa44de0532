// Axis ranges and "nice" ticks: steps of 1, 2 or 5 x 10^k, and their labels.
#pragma once

#include <string>
#include <vector>

namespace mpo::plot {

struct Range {
  double lo = 0, hi = 1;
};

struct Ticks {
  double step = 1;
  std::vector<double> values;  // inside the range, ascending
};

// About `target` ticks (at least 2) inside [range.lo, range.hi].
Ticks nice_ticks(Range range, int target);

// The tick's label with as many decimals as the step needs ("0.25", "-10", "1e+06").
std::string format_tick(double value, double step);

// A range that shows [lo, hi] (finite): widened by `pad` of the span each side, or around
// the value when the span is zero, so that a constant curve sits mid-panel.
Range padded_range(double lo, double hi, double pad);

}  // namespace mpo::plot
