#include "backtoback/back_to_back.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "backtoback/bit_exact_compare.hpp"
#include "backtoback/edge/edge_expectations.hpp"
#include "backtoback/reference_sensitivity.hpp"
#include "backtoback/run_statistics.hpp"
#include "codegen/bittrue/bit_true_estimator.hpp"
#include "model/estimators/attitude_estimator.hpp"
#include "model/metrics/error_metrics.hpp"

namespace mpo::verify {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_between(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

// The three implementations and what is recorded as they step.
class SideBySide {
 public:
  SideBySide(const PreparedConfiguration& p, const GeneratedStep& g, const RunInputs& in)
      : p_(p), generated_(g), reference_(p.config), sensitivity_(p, in.quantized->name),
        model_(p.step, p.formats, in.tables), signals_(p.step.graph, p.formats.step), differences_(p.config.form) {
    reference_.enable_spectral_radius(true);
  }

  void init(const SensorCounts& first) {
    reference_.init(first);
    sensitivity_.init(first);
    model_.init(first);
    generated_.init(first);
    mismatch_ = first_difference(generated_, p_.step, p_.formats, model_, -1, nullptr);
  }

  void step(std::size_t k, const SensorCounts& counts) {
    const Clock::time_point t0 = Clock::now();
    reference_.step(counts);
    const Clock::time_point t1 = Clock::now();
    model_.step(counts);
    const Clock::time_point t2 = Clock::now();
    if (!mismatch_.found) {
      const std::vector<int32_t> outputs = generated_.step(counts);
      const Clock::time_point t3 = Clock::now();
      seconds_[2] += seconds_between(t2, t3);
      ++generated_steps_;
      mismatch_ = first_difference(generated_, p_.step, p_.formats, model_, static_cast<long>(k), &outputs);
    }
    seconds_[0] += seconds_between(t0, t1);
    seconds_[1] += seconds_between(t1, t2);
    sensitivity_.step(counts, reference_.attitude());
    record();
  }

  RunResult finish(const QuantizedLog& q) {
    RunResult r;
    r.configuration = p_.config.name;
    r.log = q.name;
    r.samples = q.inputs.size();
    r.bit_exact = !mismatch_.found;
    if (mismatch_.found) {
      r.first_mismatch_sample = mismatch_.sample;
      r.mismatch_signal = mismatch_.signal;
      r.mismatch_message = "configuration " + p_.config.name + ", log " + q.name + ", " + mismatch_.message;
    }
    differences_.fill(r);
    r.reference_sensitivity = sensitivity_.stats();
    for (const Euler& e : reference_e_) r.reference_pitch_max_abs_deg = std::max(r.reference_pitch_max_abs_deg, std::abs(e.pitch) * kRadToDeg);
    signals_.fill(r, model_.counters());
    r.finite = reference_finite_ && r.out_of_range_signals == 0;
    fill_spectral_radius(r);
    fill_speeds(r);
    fill_accuracy(r, q);
    return r;
  }

  const std::vector<Quat>& reference_attitudes() const { return reference_q_; }
  const std::vector<Quat>& fixed_attitudes() const { return fixed_q_; }
  const std::vector<Euler>& reference_euler() const { return reference_e_; }
  const std::vector<Euler>& fixed_euler() const { return fixed_e_; }

 private:
  void record() {
    const Quat ref_q = reference_.attitude();
    const Euler ref_e = reference_.euler();
    const FixedAttitude fixed = fixed_attitude(p_, model_.state_words());
    reference_finite_ = reference_finite_ && ref_q.allFinite();
    reference_q_.push_back(ref_q);
    fixed_q_.push_back(fixed.q);
    reference_e_.push_back(ref_e);
    fixed_e_.push_back(fixed.e);
    differences_.add(fixed, ref_q, ref_e);
    signals_.add(model_.step_node_words());
    spectral_.push_back(reference_.diagnostics().spectral_radius);
  }

  void fill_spectral_radius(RunResult& r) {
    std::vector<double> v;
    for (double x : spectral_)
      if (std::isfinite(x)) v.push_back(x);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    r.spectral_radius_min = r.spectral_radius_median = r.spectral_radius_max = nan;
    if (v.empty()) return;
    std::sort(v.begin(), v.end());
    r.spectral_radius_min = v.front();
    r.spectral_radius_max = v.back();
    r.spectral_radius_median = v[v.size() / 2];
  }

  void fill_speeds(RunResult& r) const {
    const double steps[kImplementations] = {static_cast<double>(r.samples), static_cast<double>(r.samples),
                                            static_cast<double>(generated_steps_)};
    for (int i = 0; i < kImplementations; ++i) {
      r.seconds[i] = seconds_[i];
      r.samples_per_second[i] = seconds_[i] > 0 ? steps[i] / seconds_[i] : std::numeric_limits<double>::quiet_NaN();
    }
  }

  void fill_accuracy(RunResult& r, const QuantizedLog& q) const {
    const bool has_truth = std::any_of(q.truth.begin(), q.truth.end(), [](const auto& t) { return t.has_value(); });
    if (!has_truth) return;
    r.paper_reference = paper_error_table(reference_q_, q.truth);
    r.paper_fixed = paper_error_table(fixed_q_, q.truth);
    const bool has_movement = std::any_of(q.moving.begin(), q.moving.end(), [](const auto& m) { return m.has_value(); });
    if (!has_movement) return;
    r.broad_reference = broad_errors(reference_q_, q.truth, q.moving);
    r.broad_fixed = broad_errors(fixed_q_, q.truth, q.moving);
  }

  const PreparedConfiguration& p_;
  const GeneratedStep& generated_;
  AttitudeEstimator reference_;
  ReferenceSensitivity sensitivity_;
  ir::BitTrueEstimator model_;
  Mismatch mismatch_;
  SignalTracker signals_;
  DifferenceAccumulator differences_;
  std::vector<Quat> reference_q_, fixed_q_;
  std::vector<Euler> reference_e_, fixed_e_;
  std::vector<double> spectral_;
  double seconds_[kImplementations] = {0, 0, 0};
  std::size_t generated_steps_ = 0;
  bool reference_finite_ = true;
};

// An edge scenario's expected behaviour (backtoback/edge/), on the fixed-point trace.
std::vector<Expectation> expectations_of(const RunInputs& in, const PreparedConfiguration& p, const std::vector<Quat>& reference,
                                         const std::vector<Quat>& fixed, const RunResult& r) {
  if (in.log_kind != "edge") return {};
  EdgeTrace trace;
  trace.log = in.log;
  trace.quantized = in.quantized;
  trace.estimator = to_string(p.config.kind);
  trace.form = to_string(p.config.form);
  trace.reference = &reference;
  trace.fixed = &fixed;
  trace.all_finite = r.finite;
  trace.unexpected_overflows = r.unexpected_overflows;
  return edge_expectations(in.scenario, trace);
}

}  // namespace

RunResult run_back_to_back(const PreparedConfiguration& configuration, const GeneratedStep& generated, const RunInputs& inputs) {
  const QuantizedLog& q = *inputs.quantized;
  if (q.inputs.empty()) {
    RunResult r;
    r.configuration = configuration.config.name;
    r.log = q.name;
    r.mismatch_signal = "log";
    r.mismatch_message = "the log " + q.name + " has no samples";
    return r;
  }
  SideBySide run(configuration, generated, inputs);
  run.init(q.inputs.front());
  for (std::size_t k = 0; k < q.inputs.size(); ++k) {
    run.step(k, q.inputs[k]);
    if (inputs.progress && (k + 1) % 4096 == 0) inputs.progress(k + 1);
  }
  RunResult r = run.finish(q);
  r.series = decimated_series(q, run.reference_euler(), run.fixed_euler(), inputs.series_points);
  if (inputs.expectations) r.expectations = expectations_of(inputs, configuration, run.reference_attitudes(), run.fixed_attitudes(), r);

  return r;
}

}  // namespace mpo::verify
