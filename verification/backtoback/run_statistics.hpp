// What a back-to-back run accumulates sample by sample: fixed minus double per angle, each
// signal's largest word against its Q format, and the decimated series for the figures.
#pragma once

#include <cstdint>
#include <vector>

#include "backtoback/configuration_catalog.hpp"
#include "backtoback/verify_result.hpp"
#include "codegen/bittrue/fixed_attitude.hpp"
#include "codegen/qformat/formats.hpp"
#include "model/core/types.hpp"
#include "model/log/quantize.hpp"

namespace mpo::verify {

// The bit-true model's attitude (codegen/bittrue/fixed_attitude.hpp) of a prepared configuration.
using ir::FixedAttitude;
FixedAttitude fixed_attitude(const PreparedConfiguration& p, const std::vector<int32_t>& state_words);

// Max and RMS of fixed minus double per angle (wrapped to (-pi, pi]) and as a rotation.
class DifferenceAccumulator {
 public:
  explicit DifferenceAccumulator(Form form) : form_(form) {}
  void add(const FixedAttitude& fixed, const Quat& reference_q, const Euler& reference_e);
  void fill(RunResult& r) const;

 private:
  Form form_;
  double max_[3] = {0, 0, 0}, sum_squares_[3] = {0, 0, 0};
  double rotation_max_ = 0, rotation_sum_squares_ = 0;
  std::size_t count_ = 0;
};

// The largest |word| of every live signal of the step over the log, against its Q format
// and the range analysis' bound.
class SignalTracker {
 public:
  SignalTracker(const ir::Graph& graph, const ir::FixedFormats& formats);
  void add(const std::vector<int32_t>& node_words);
  // counters: the bit-true model's, per saturating signal then unexpected overflows.
  void fill(RunResult& r, const std::vector<uint16_t>& counters) const;

 private:
  const ir::Graph& graph_;
  const ir::FixedFormats& formats_;
  std::vector<int> tracked_;           // live, non-constant, non-boolean node ids
  std::vector<uint32_t> max_magnitude_;  // per tracked node
};

// At most `points` samples of the reference, the fixed point, truth and their difference,
// evenly spaced, in degrees.
AttitudeSeries decimated_series(const QuantizedLog& q, const std::vector<Euler>& reference, const std::vector<Euler>& fixed,
                                std::size_t points);

}  // namespace mpo::verify
