#include "backtoback/run_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "codegen/ranges/range_analysis.hpp"
#include "model/core/angles.hpp"
#include "model/rotations/rotations.hpp"

namespace mpo::verify {

namespace {

double angle_of(const Euler& e, int k) { return k == 0 ? e.roll : (k == 1 ? e.pitch : e.yaw); }

constexpr double kRangeTolerance = 1e-3;

uint32_t magnitude(int32_t w) { return w < 0 ? static_cast<uint32_t>(-(static_cast<int64_t>(w))) : static_cast<uint32_t>(w); }

}  // namespace

FixedAttitude fixed_attitude(const PreparedConfiguration& p, const std::vector<int32_t>& words) {
  return ir::fixed_attitude(p.step, p.formats, p.config.form, words);
}

void DifferenceAccumulator::add(const FixedAttitude& fixed, const Quat& reference_q, const Euler& reference_e) {
  for (int k = 0; k < 3; ++k) {
    const double d = std::abs(wrap_pi(angle_of(fixed.e, k) - angle_of(reference_e, k))) * kRadToDeg;
    max_[k] = std::max(max_[k], d);
    sum_squares_[k] += d * d;
  }
  const double rotation = rotation_angle_between(fixed.q, reference_q) * kRadToDeg;
  rotation_max_ = std::max(rotation_max_, rotation);
  rotation_sum_squares_ += rotation * rotation;
  ++count_;
}

void DifferenceAccumulator::fill(RunResult& r) const {
  const double n = static_cast<double>(count_);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int k = 0; k < 3; ++k) {
    r.angle[k].max_abs_deg = count_ ? max_[k] : nan;
    r.angle[k].rms_deg = count_ ? std::sqrt(sum_squares_[k] / n) : nan;
  }
  r.rotation_max_deg = count_ ? rotation_max_ : nan;
  r.rotation_rms_deg = count_ ? std::sqrt(rotation_sum_squares_ / n) : nan;
}

SignalTracker::SignalTracker(const ir::Graph& graph, const ir::FixedFormats& formats) : graph_(graph), formats_(formats) {
  for (int id : graph.live_nodes()) {
    const ir::NodeFormat& f = formats.nodes[static_cast<std::size_t>(id)];
    if (graph.node(id).op != ir::Op::constant && !f.boolean) tracked_.push_back(id);
  }
  max_magnitude_.assign(tracked_.size(), 0);
}

void SignalTracker::add(const std::vector<int32_t>& node_words) {
  for (std::size_t i = 0; i < tracked_.size(); ++i)
    max_magnitude_[i] = std::max(max_magnitude_[i], magnitude(node_words[static_cast<std::size_t>(tracked_[i])]));
}

void SignalTracker::fill(RunResult& r, const std::vector<uint16_t>& counters) const {
  for (std::size_t i = 0; i < tracked_.size(); ++i) {
    const int id = tracked_[i];
    const ir::NodeFormat& f = formats_.nodes[static_cast<std::size_t>(id)];
    SignalHeadroom s;
    s.name = ir::label_of(graph_, id);
    s.is_state = graph_.node(id).op == ir::Op::state;
    if (s.is_state) s.name = "state " + graph_.node(id).name;
    s.fraction_bits = f.n;
    s.format_max = std::ldexp(1.0, 31 - f.n);
    s.range_bound = formats_.ranges[static_cast<std::size_t>(id)].range.magnitude();
    s.max_abs_seen = std::ldexp(static_cast<double>(max_magnitude_[i]), -f.n);
    s.headroom_bits = s.max_abs_seen > 0 ? std::log2(s.format_max / s.max_abs_seen) : std::numeric_limits<double>::infinity();
    if (f.saturates) s.saturations = counters.at(static_cast<std::size_t>(f.saturation_index));
    // A word beyond the range analysis' bound means the analysis was wrong for this log.
    // The bound is of the exact value; the word also carries the rounding of everything
    // upstream (measured: up to about 120 LSB, 1e-6 of the bound), which the format's
    // headroom absorbs, so only an excess beyond 0.1 % of the bound counts.
    if (s.max_abs_seen > s.range_bound * (1.0 + kRangeTolerance) + std::ldexp(1.0, -f.n)) ++r.out_of_range_signals;
    r.signals.push_back(s);
  }
  for (std::size_t k = 0; k + 1 < counters.size(); ++k) r.saturations += counters[k];
  r.unexpected_overflows = counters.empty() ? 0 : counters.back();
}

AttitudeSeries decimated_series(const QuantizedLog& q, const std::vector<Euler>& reference, const std::vector<Euler>& fixed,
                                std::size_t points) {
  AttitudeSeries s;
  const std::size_t n = reference.size();
  if (n == 0 || points == 0) return s;
  const std::size_t stride = std::max<std::size_t>(1, (n + points - 1) / points);
  const bool has_truth = std::any_of(q.truth.begin(), q.truth.end(), [](const auto& t) { return t.has_value(); });
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t k = 0; k < n; k += stride) {
    s.time_s.push_back(q.time[k]);
    const Euler truth = q.truth[k] ? euler_from_quat(*q.truth[k]) : Euler{nan, nan, nan};
    for (int a = 0; a < 3; ++a) {
      s.reference[a].push_back(angle_of(reference[k], a) * kRadToDeg);
      s.fixed[a].push_back(angle_of(fixed[k], a) * kRadToDeg);
      s.fixed_minus_double[a].push_back(wrap_pi(angle_of(fixed[k], a) - angle_of(reference[k], a)) * kRadToDeg);
      if (has_truth) s.truth[a].push_back(angle_of(truth, a) * kRadToDeg);
    }
  }
  // An angle that wraps between two kept points (roll through 180 deg) would be drawn as a
  // line across the whole axis: the later point becomes a gap instead.
  for (int a = 0; a < 3; ++a)
    for (std::vector<double>* series : {&s.truth[a], &s.reference[a], &s.fixed[a]})
      for (std::size_t k = series->size(); k-- > 1;)
        if (std::abs((*series)[k] - (*series)[k - 1]) > 180.0) (*series)[k] = nan;
  return s;
}

}  // namespace mpo::verify
