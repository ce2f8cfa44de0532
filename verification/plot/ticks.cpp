#include "plot/ticks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace mpo::plot {

Ticks nice_ticks(Range range, int target) {
  const double span = range.hi - range.lo;
  Ticks ticks;
  if (!(span > 0) || !std::isfinite(span)) return ticks;
  const double raw = span / std::max(2, target);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double fraction = raw / magnitude;
  ticks.step = magnitude * (fraction <= 1.5 ? 1 : fraction <= 3.5 ? 2 : fraction <= 7.5 ? 5 : 10);
  const double tolerance = ticks.step * 1e-9;
  for (double k = std::ceil((range.lo - tolerance) / ticks.step);; ++k) {
    const double value = k * ticks.step;
    if (value > range.hi + tolerance) break;
    ticks.values.push_back(std::abs(value) < tolerance ? 0.0 : value);
  }
  return ticks;
}

std::string format_tick(double value, double step) {
  char text[32];
  const double largest = std::max(std::abs(value), step);
  if (largest >= 1e6 || step < 1e-5) {
    std::snprintf(text, sizeof text, "%.3g", value);
  } else {
    const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
    std::snprintf(text, sizeof text, "%.*f", decimals, value);
  }
  std::string label = text;
  if (label.find_first_not_of("-0.") == std::string::npos && label[0] == '-') label.erase(0, 1);
  return label;
}

Range padded_range(double lo, double hi, double pad) {
  if (hi > lo) {
    const double margin = (hi - lo) * pad;
    return {lo - margin, hi + margin};
  }
  const double half = lo == 0 ? 1.0 : std::abs(lo) * 0.1;
  return {lo - half, lo + half};
}

}  // namespace mpo::plot
