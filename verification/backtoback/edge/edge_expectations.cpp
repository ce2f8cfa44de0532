#include "backtoback/edge/edge_expectations.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <set>
#include <stdexcept>
#include <utility>

#include "model/rotations/rotations.hpp"
#include "model/simulator/edge_scenarios.hpp"

namespace mpo::verify {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Every threshold the expectations below read, as "<table>.<key>" of edge_expectations.toml.
const std::set<std::string>& known_keys() {
  static const std::set<std::string> keys = {
      "common.quat_norm_tolerance",
      "edge_pitch_loop.quat_recovery_deg", "edge_pitch_loop.quat_recovery_within_s",
      "edge_pitch_loop.euler_max_error_deg", "edge_pitch_loop.euler_recovery_deg",
      "edge_pitch_loop.euler_recovery_within_s",
      "edge_full_scale_rate.quat_max_error_deg", "edge_full_scale_rate.euler_max_error_deg",
      "edge_full_scale_rate.quat_recovery_deg", "edge_full_scale_rate.quat_recovery_within_s",
      "edge_full_scale_rate.euler_recovery_deg", "edge_full_scale_rate.euler_recovery_within_s",
      "edge_sensor_saturation.recovery_deg", "edge_sensor_saturation.recovery_within_s",
      "edge_gps_loss.heading_error_deg", "edge_gps_loss.inclination_error_deg",
      "edge_standstill.settle_s", "edge_standstill.max_error_deg",
      "edge_magnetic_disturbance.heading_error_deg", "edge_magnetic_disturbance.recovery_deg",
      "edge_magnetic_disturbance.recovery_within_s",
      "edge_zero_accel.max_error_deg", "edge_zero_mag.max_error_deg",
  };
  return keys;
}

[[noreturn]] void bad_file(const std::string& path, const std::string& key, const std::string& what) {
  throw std::runtime_error(path + ": key '" + key + "': " + what);
}

// Attitude error of the fixed-point run against truth, per sample, in deg. Heading and
// inclination split q_err = q_fixed * conj(q_truth) as BROAD does (model/metrics): defined
// at any pitch, unlike an Euler angle difference.
struct ErrorSeries {
  std::vector<double> time, total, heading, inclination;
  double period = 0;
  double end = 0;  // time just after the last sample
};

ErrorSeries error_series(const EdgeTrace& t) {
  ErrorSeries s;
  const size_t n = t.fixed->size();
  for (size_t k = 0; k < n; ++k) {
    const Quat& q = (*t.fixed)[k];
    const Quat& truth = *t.log->samples[k].truth;
    const Quat e = quat_multiply(q, quat_conjugate(truth));
    const double w = std::abs(e(0)), z = std::abs(e(3));
    s.time.push_back(t.log->samples[k].time);
    s.total.push_back(q.allFinite() ? rotation_angle_between(q, truth) * kRadToDeg : kNaN);
    s.heading.push_back(2.0 * std::atan2(z, w) * kRadToDeg);
    s.inclination.push_back(2.0 * std::acos(std::min(1.0, std::sqrt(w * w + z * z))) * kRadToDeg);
  }
  s.period = t.log->sample_period;
  s.end = t.log->samples.back().time + s.period;
  return s;
}

// printf of up to three numbers into a string (the measured text of an expectation).
std::string format(const char* pattern, double a, double b = 0, double c = 0) {
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, pattern, a, b, c);
  return buffer;
}

// The largest value over [from, to) (NaN sticks) and the time it occurs; {NaN, -1} when
// no sample falls in the interval (a shortened log cannot show the expectation).
std::pair<double, double> worst(const ErrorSeries& s, const std::vector<double>& v, double from, double to) {
  std::pair<double, double> w{kNaN, -1.0};
  for (size_t k = 0; k < v.size(); ++k) {
    if (s.time[k] < from - 1e-9 || s.time[k] >= to - 1e-9) continue;
    if (std::isnan(v[k])) return {kNaN, s.time[k]};
    if (w.second < 0 || v[k] > w.first) w = {v[k], s.time[k]};
  }
  return w;
}

Expectation max_below(const std::string& what, const ErrorSeries& s, const std::vector<double>& v, double from,
                      double to, double bound) {
  const auto [value, at] = worst(s, v, from, to);
  const std::string measured = at < 0 ? format("no samples in [%.2f, %.2f) s", from, to)
                                      : format("max %.2f deg at %.2f s", value, at);
  return {what + " below " + format("%g", bound) + " deg", value <= bound, measured, true};
}

// Below `bound` from at most `within` s after `from` to the end of the log (and the log
// must go on that long, or recovery is not shown).
Expectation recovers(const std::string& what, const ErrorSeries& s, const std::vector<double>& v, double from,
                     double bound, double within) {
  double last_above = -1.0;  // time after `from` of the last sample not below the bound
  double after_max = -1.0;
  for (size_t k = 0; k < v.size(); ++k) {
    if (s.time[k] < from - 1e-9) continue;
    if (!(v[k] < bound)) last_above = s.time[k] - from + s.period;
    after_max = std::isnan(v[k]) || std::isnan(after_max) ? kNaN : std::max(after_max, v[k]);
  }
  const double recovered_after = std::max(0.0, last_above);
  const bool holds = !std::isnan(after_max) && recovered_after <= within && s.end - from >= within;
  return {what + " below " + format("%g", bound) + " deg within " + format("%g", within) + " s and stays below",
          holds, format("below from %.2f s after (max after %.2f deg, %.1f s of log after)", recovered_after, after_max,
                        s.end - from),
          true};
}

struct Context {
  const EdgeTrace& trace;
  const ErrorSeries& errors;
  const EdgeThresholds& thresholds;
  std::string scenario;
  EdgeWindow window;
  bool quat;
  double at(const std::string& key) const { return thresholds.at(scenario, key); }
  // The key of this form: "quat_<key>" or "euler_<key>".
  double per_form(const std::string& key) const { return at((quat ? "quat_" : "euler_") + key); }
};

Expectation finite(const Context& c) {
  double norm_error = 0.0;
  bool all = c.trace.all_finite;
  for (const auto* series : {c.trace.reference, c.trace.fixed})
    for (const Quat& q : *series) {
      all = all && q.allFinite();
      norm_error = std::isnan(norm_error) || !q.allFinite() ? kNaN : std::max(norm_error, std::abs(q.norm() - 1.0));
    }
  const double tolerance = c.thresholds.at("common", "quat_norm_tolerance");
  return {"finite: every reference value finite, every word in its format, |q| = 1 within " + format("%g", tolerance),
          all && norm_error <= tolerance,
          std::string(c.trace.all_finite ? "words in format" : "a value not finite or a word out of its format") +
              format(", max ||q| - 1| = %.3g", norm_error)};
}

Expectation no_overflow(const Context& c) {
  return {"no unexpected overflow", c.trace.unexpected_overflows == 0,
          format("%.0f unexpected overflows", c.trace.unexpected_overflows)};
}

uint64_t total(const uint64_t (&axes)[3]) { return axes[0] + axes[1] + axes[2]; }

void pitch_loop(const Context& c, std::vector<Expectation>& out) {
  const ErrorSeries& e = c.errors;
  if (!c.quat)
    out.push_back(max_below("total error throughout (Euler form, through its singularity)", e, e.total, 0.0, e.end, c.at("euler_max_error_deg")));
  out.push_back(recovers("total error after the loop", e, e.total, c.window.end, c.per_form("recovery_deg"),
                         c.per_form("recovery_within_s")));
}

void full_scale_rate(const Context& c, std::vector<Expectation>& out) {
  const ErrorSeries& e = c.errors;
  const uint64_t clipped = total(c.trace.quantized->saturations.gyro);
  out.push_back({"no gyro count saturates (the rates stay inside the range)", clipped == 0,
                 format("%.0f gyro samples clipped", static_cast<double>(clipped))});
  out.push_back(max_below("total error throughout", e, e.total, 0.0, e.end, c.per_form("max_error_deg")));
  out.push_back(recovers("total error after the last leg", e, e.total, c.window.end, c.per_form("recovery_deg"),
                         c.per_form("recovery_within_s")));
}

void sensor_saturation(const Context& c, std::vector<Expectation>& out) {
  const SaturationCounts& sat = c.trace.quantized->saturations;
  out.push_back({"gyro and accelerometer counts saturate (the scenario clips)", total(sat.gyro) > 0 && total(sat.accel) > 0,
                 format("%.0f gyro and %.0f accelerometer samples clipped", static_cast<double>(total(sat.gyro)),
                        static_cast<double>(total(sat.accel)))});
  out.push_back(recovers("total error after the spin", c.errors, c.errors.total, c.window.end, c.at("recovery_deg"),
                         c.at("recovery_within_s")));
}

void gps_loss(const Context& c, std::vector<Expectation>& out) {
  const ErrorSeries& e = c.errors;
  out.push_back(max_below("heading error during the GPS loss", e, e.heading, c.window.start, c.window.end,
                          c.at("heading_error_deg")));
  out.push_back(max_below("inclination error during the GPS loss", e, e.inclination, c.window.start, c.window.end,
                          c.at("inclination_error_deg")));
}

void standstill(const Context& c, std::vector<Expectation>& out) {
  const double settle = c.at("settle_s");
  out.push_back(max_below("total error after " + format("%g", settle) + " s at rest", c.errors, c.errors.total, settle,
                          c.errors.end, c.at("max_error_deg")));
}

void magnetic_disturbance(const Context& c, std::vector<Expectation>& out) {
  const ErrorSeries& e = c.errors;
  out.push_back(max_below("heading error during the disturbance", e, e.heading, c.window.start, c.window.end,
                          c.at("heading_error_deg")));
  out.push_back(recovers("total error after the disturbance", e, e.total, c.window.end, c.at("recovery_deg"),
                         c.at("recovery_within_s")));
}

void zero_triad(const Context& c, std::vector<Expectation>& out) {
  out.push_back(max_below("total error while the sensor reads zero", c.errors, c.errors.total, c.window.start,
                          c.errors.end, c.at("max_error_deg")));
}

void none(const Context&, std::vector<Expectation>&) {}

using Scenario = void (*)(const Context&, std::vector<Expectation>&);
Scenario scenario_checks(const std::string& name) {
  static const std::vector<std::pair<std::string, Scenario>> table = {
      {"edge_pitch_loop", pitch_loop},   {"edge_full_scale_rate", full_scale_rate},
      {"edge_sensor_saturation", sensor_saturation}, {"edge_gps_loss", gps_loss},
      {"edge_standstill", standstill},   {"edge_magnetic_disturbance", magnetic_disturbance},
      {"edge_stuck_gyro", none},         {"edge_zero_accel", zero_triad},
      {"edge_zero_mag", zero_triad},
  };
  for (const auto& [scenario, checks] : table)
    if (scenario == name) return checks;
  // edge_scenario_window has already refused an unknown name; a new scenario needs a row.
  throw std::logic_error("edge_expectations: no expectations for edge scenario '" + name + "'");
}

void validate(const std::string& scenario, const EdgeTrace& t) {
  const std::string where = "edge_expectations(" + scenario + "): ";
  if (!t.log || !t.quantized || !t.reference || !t.fixed) throw std::invalid_argument(where + "a trace pointer is null");
  const size_t n = t.log->samples.size();
  if (n == 0 || t.quantized->inputs.size() != n || t.reference->size() != n || t.fixed->size() != n)
    throw std::invalid_argument(where + "log, quantized log, reference and fixed series differ in length or are empty");
  for (const LogSample& s : t.log->samples)
    if (!s.truth) throw std::invalid_argument(where + "the log has a sample without truth");
  if (t.estimator != "mpo" && t.estimator != "ekf")
    throw std::invalid_argument(where + "estimator '" + t.estimator + "', expected mpo or ekf");
  if (t.form != "quat" && t.form != "euler") throw std::invalid_argument(where + "form '" + t.form + "', expected quat or euler");
}

}  // namespace

double EdgeThresholds::at(const std::string& scenario, const std::string& key) const {
  const auto it = values.find(scenario + "." + key);
  if (it == values.end()) throw std::runtime_error(source + ": no threshold '" + scenario + "." + key + "'");
  return it->second;
}

EdgeThresholds load_edge_thresholds(const std::string& path) {
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw std::runtime_error(path + ":" + std::to_string(e.source().begin.line) + ": " + std::string(e.description()));
  }
  EdgeThresholds t;
  t.source = path;
  for (const auto& [table_key, node] : root) {
    const std::string table(table_key.str());
    const toml::table* entries = node.as_table();
    if (!entries) bad_file(path, table, "expected a table of thresholds");
    for (const auto& [entry_key, value] : *entries) {
      const std::string key = table + "." + std::string(entry_key.str());
      if (!known_keys().count(key)) bad_file(path, key, "not a threshold the edge expectations use");
      const std::optional<double> number = value.value<double>();
      if (!number || !std::isfinite(*number) || !(*number > 0.0)) bad_file(path, key, "expected a number > 0");
      t.values[key] = *number;
    }
  }
  for (const std::string& key : known_keys())
    if (!t.values.count(key)) bad_file(path, key, "missing");
  return t;
}

const EdgeThresholds& default_edge_thresholds() {
  static const EdgeThresholds thresholds = load_edge_thresholds(MPO_EDGE_EXPECTATIONS_FILE);
  return thresholds;
}

std::vector<Expectation> edge_expectations(const std::string& scenario, const EdgeTrace& trace) {
  return edge_expectations(scenario, trace, default_edge_thresholds());
}

std::vector<Expectation> edge_expectations(const std::string& scenario, const EdgeTrace& trace,
                                           const EdgeThresholds& thresholds) {
  const EdgeWindow window = edge_scenario_window(scenario);  // throws for an unknown name
  validate(scenario, trace);
  const ErrorSeries errors = error_series(trace);
  const Context context{trace, errors, thresholds, scenario, window, trace.form == "quat"};
  std::vector<Expectation> out = {finite(context), no_overflow(context)};
  scenario_checks(scenario)(context, out);
  return out;
}

}  // namespace mpo::verify
