#include "codegen/step/vector_step_graph.hpp"

#include <array>
#include <cmath>
#include <string>

#include "codegen/step/angle_nodes.hpp"
#include "codegen/step/measurement_graph.hpp"
#include "codegen/step/step_parts.hpp"
#include "model/core/lowpass.hpp"
#include "model/estimators/vector_gain.hpp"
#include "model/estimators/vector_observer.hpp"
#include "model/measurements/field_norm_band.hpp"
#include "model/measurements/rest_detector.hpp"

namespace mpo::ir {

namespace {

constexpr double kPi = 3.14159265358979323846;
const char* const kAxes[] = {"x", "y", "z"};

// Bounds of the body-frame triads after the mounting rotation (|C_s^b row| <= sqrt(3)).
double gyro_bound(const EstimatorConfig& c) { return c.sensor.gyro.max_count * c.sensor.gyro.lsb * 1.8; }
double accel_bound(const EstimatorConfig& c) { return c.sensor.accel.max_count * c.sensor.accel.lsb * 1.8; }
double mag_bound(const EstimatorConfig& c) { return c.sensor.mag.max_count * c.sensor.mag.lsb * 1.8; }

long samples_of(double seconds, double T) { return static_cast<long>(std::ceil(seconds / T)); }

NodeMatrix state_vector(Graph& g, const std::string& prefix, double bound) {
  NodeMatrix v = constant_matrix(g, 3, 1, 0.0);
  for (int i = 0; i < 3; ++i) v(i, 0) = g.state(prefix + kAxes[i], Interval{-bound, bound});
  return v;
}

void update_vector(Graph& g, const std::string& prefix, const NodeMatrix& v, double bound) {
  for (int i = 0; i < 3; ++i) g.state_update(prefix + kAxes[i], g.clamp(v(i, 0), Interval{-bound, bound}));
}

// y + alpha (x - y), or y when `use` is false.
NodeMatrix lowpass(Graph& g, const NodeMatrix& y, const NodeMatrix& x, double alpha, int use) {
  NodeMatrix out = y;
  const int a = g.constant(alpha);
  for (int i = 0; i < 3; ++i) out(i, 0) = g.select(use, g.add(y(i, 0), g.mul(a, g.sub(x(i, 0), y(i, 0)))), y(i, 0));
  return out;
}

NodeMatrix times(Graph& g, const NodeMatrix& C, const NodeMatrix& v, double bound) {
  NodeMatrix out = multiply(g, C, v);
  for (int& id : out.ids) id = g.clamp(id, Interval{-bound, bound});  // |C v| = |v| for a rotation
  return out;
}

// |v| limited into [lo, hi] by selects (part of the algorithm, counting nothing: the
// callers test the norm before they divide by it; hi is at or above what the analysis
// implies), so the range analysis sees the exact range.
int norm_of(Graph& g, const NodeMatrix& v, double lo, double hi) {
  return limit_node(g, g.sqrt(dot3_node(g, v, v)), lo, hi * 1.01);
}

// sin_dip (vector_observer.cpp): m_down / |m|, |m| at least 1e-3.
int sin_dip_node(Graph& g, const NodeMatrix& m, double bound) {
  return g.clamp(g.div(m(2, 0), norm_of(g, m, 1e-3, bound * std::sqrt(3.0))), Interval{-1.0, 1.0});
}

// lo2 <= sum clip(x_i)^2 <= hi2 on integer nodes (count_limits.hpp): every value is an
// integer below 2^30, so the fixed-point step and the double evaluation agree exactly.
int within_band(Graph& g, const std::array<int, 3>& x, const CountBand& band) {
  NodeMatrix v = constant_matrix(g, 3, 1, 0.0);
  for (int i = 0; i < 3; ++i) v(i, 0) = limit_node(g, x[static_cast<size_t>(i)], -band.clip, band.clip);
  const int sum = dot3_node(g, v, v);
  const int below = less_equal(g, sum, g.constant(static_cast<double>(band.hi2)));
  if (band.lo2 <= 0) return below;
  return g.logical_and(less_equal(g, g.constant(static_cast<double>(band.lo2)), sum), below);
}

// RestDetector::update (model/measurements/rest_detector.cpp) on the sensor's counts:
// returns at_rest.
int rest_detector(Graph& g, const EstimatorConfig& c, const StepInputs& in) {
  const double needed = static_cast<double>(rest_samples_needed(c));
  std::array<int, 3> change{};
  for (size_t i = 0; i < 3; ++i) {
    const std::string name = std::string("rest_accel_previous_") + kAxes[i];
    const Interval counts = g.node(in.accel_counts[i]).bounds;
    change[i] = g.sub(in.accel_counts[i], g.state(name, counts));
    g.state_update(name, in.accel_counts[i]);
  }
  const int still = g.logical_and(within_band(g, in.gyro_counts, gyro_rest_band(c)),
                                  within_band(g, change, accel_rest_band(c)));
  const int valid = g.logical_and(in.gyro_valid, in.accel_valid);
  const int count = g.state("rest_count", Interval{0.0, needed});
  const int counted = limit_node(g, g.add(count, g.constant(1.0)), 0.0, needed);
  const int next = g.select(g.logical_and(valid, still), counted, g.constant(0.0));
  g.state_update("rest_count", next);
  return less_equal(g, g.constant(needed), next);
}

// The tilt innovation (VectorObserver::tilt_innovation); updates *lowpass.
NodeMatrix tilt_innovation(Graph& g, const EstimatorConfig& c, const StepInputs& in, const NodeMatrix& C,
                           NodeMatrix* lowpass_nav, int* accel_used) {
  const VectorParams& p = c.vector;
  const double gravity = c.measurement.gravity;
  const double A = accel_bound(c);
  *accel_used = g.logical_and(in.accel_valid, within_band(g, in.accel_counts, accel_gate_band(c)));
  const NodeMatrix f_nav = times(g, C, in.accel, A * std::sqrt(3.0));
  *lowpass_nav = lowpass(g, *lowpass_nav, f_nav, lowpass_coefficient(p.accel_tau, c.sample_period()), *accel_used);
  // Each component limited to 1.5 g by selects: a limited one alone puts |v|^2 at the
  // band's upper edge or beyond, so the test and, inside the band, v are unchanged, while
  // |v|^2 gets a format from 1.5 g rather than from the sensor's full scale.
  NodeMatrix v = *lowpass_nav;
  for (int& id : v.ids) id = limit_node(g, id, -1.5 * gravity, 1.5 * gravity);
  const int n2 = dot3_node(g, v, v);
  const int usable = g.logical_and(g.less(g.constant(0.25 * gravity * gravity), n2),
                                   g.less(n2, g.constant(2.25 * gravity * gravity)));
  // inverse_norm (vector_observer.cpp): two Newton steps from 1 / g.
  int r = g.constant(1.0 / gravity);
  for (int i = 0; i < 2; ++i)
    r = g.mul(r, g.mul(g.constant(0.5), g.sub(g.constant(3.0), g.mul(n2, g.mul(r, r)))));
  NodeMatrix e = constant_matrix(g, 3, 1, 0.0);
  // u x [0 0 -1] = (-u_y, u_x, 0) with u = v r.
  e(0, 0) = g.select(usable, g.neg(g.mul(v(1, 0), r)), g.constant(0.0));
  e(1, 0) = g.select(usable, g.mul(v(0, 0), r), g.constant(0.0));
  return e;
}

// field_norm2 (model/measurements/field_norm_band.cpp) on the magnetometer's counts: an
// integer below 2^29, exact in fixed point and double alike.
int field_norm2_node(Graph& g, const StepInputs& in, const FieldNormBand& band) {
  NodeMatrix v = constant_matrix(g, 3, 1, 0.0);
  for (int i = 0; i < 3; ++i) {
    const int d = g.sub(in.mag_counts[static_cast<size_t>(i)], g.constant(double(band.offset[i])));
    v(i, 0) = limit_node(g, d, -band.clip, band.clip);
  }
  return dot3_node(g, v, v);
}

// field_norm_close: lower ref2 <= scale n2 <= upper ref2, every product an integer below 2^29.
int field_norm_close_node(Graph& g, const FieldNormBand& band, int norm2, int reference_norm2) {
  const int scaled = g.mul(g.constant(double(band.scale)), norm2);
  int close = g.constant(1.0);
  if (band.upper > 0) close = less_equal(g, scaled, g.mul(g.constant(double(band.upper)), reference_norm2));
  if (band.lower > 0)
    close = g.logical_and(close, less_equal(g, g.mul(g.constant(double(band.lower)), reference_norm2), scaled));
  return close;
}

// dip_weight (field_reference.cpp): 1 up to the gate, 2 - |d| / gate to twice it, then 0.
int dip_weight_node(Graph& g, int departure, double gate) {
  const int magnitude = g.select(g.less(departure, g.constant(0.0)), g.neg(departure), departure);
  return limit_node(g, g.sub(g.constant(2.0), g.mul(g.constant(1.0 / gate), magnitude)), 0.0, 1.0);
}

struct FieldDecision {
  int used = -1;    // the sample may correct heading
  int weight = -1;  // its dip weight
};

// FieldReference::accept (model/measurements/field_reference.cpp) when `evaluate`, else
// the states held.
FieldDecision field_accepts(Graph& g, const EstimatorConfig& c, const StepInputs& in, int evaluate, int sin_dip) {
  const VectorParams& p = c.vector;
  const FieldNormBand band = field_norm_band(c);
  const double hold = static_cast<double>(samples_of(p.mag_hold, c.sample_period()));
  const double alpha = lowpass_coefficient(p.mag_reference_tau, c.sample_period());
  const Interval norm2_range{0.0, double(band.norm2_max())};
  const int norm2 = field_norm2_node(g, in, band);
  const int set = g.flag_state("field_set");
  const int ref_norm2 = g.state("field_norm2", norm2_range);
  const int ref_dip = g.state("field_sin_dip", Interval{-1.0, 1.0});
  const int held = g.state("field_disturbed_count", Interval{0.0, hold});
  const int close = field_norm_close_node(g, band, norm2, ref_norm2);
  const int reject = g.logical_and(set, g.logical_and(g.logical_not(close), g.less(held, g.constant(hold))));
  const int reset = g.logical_and(g.logical_not(reject), g.logical_not(g.logical_and(set, close)));
  const int follow = g.logical_and(set, close);
  const int departure = g.sub(sin_dip, ref_dip);
  const int followed_dip = g.add(ref_dip, g.mul(g.constant(alpha), departure));
  const int next_norm2 = g.select(reset, norm2, ref_norm2);
  const int next_dip = g.select(reset, sin_dip, g.select(follow, followed_dip, ref_dip));
  const int next_held = g.select(reject, g.add(held, g.constant(1.0)), g.constant(0.0));
  g.state_update("field_set", g.select(evaluate, g.logical_or(set, reset), set));
  g.state_update("field_norm2", g.select(evaluate, next_norm2, ref_norm2));
  g.state_update("field_sin_dip", g.clamp(g.select(evaluate, next_dip, ref_dip), Interval{-1.0, 1.0}));
  g.state_update("field_disturbed_count", g.select(evaluate, next_held, held));
  FieldDecision d;
  d.used = g.logical_and(evaluate, g.logical_not(reject));
  d.weight = g.select(follow, dip_weight_node(g, departure, p.mag_dip_gate), g.constant(1.0));
  return d;
}

// bounded_heading (vector_observer.cpp): sign(e) min(|e|, limit, pi - |e|), continuous on
// the circle.
int bounded_heading_node(Graph& g, int e, double limit) {
  const int negative = g.less(e, g.constant(0.0));
  const int magnitude = g.select(negative, g.neg(e), e);
  const int capped = limit_node(g, magnitude, 0.0, limit);
  const int to_pi = g.sub(g.constant(kPi), magnitude);
  const int bounded = g.select(g.less(to_pi, capped), to_pi, capped);
  return g.select(negative, g.neg(bounded), bounded);
}

// The heading innovation (VectorObserver::heading_innovation), bounded and dip-weighted.
int heading_innovation(Graph& g, const EstimatorConfig& c, const StepInputs& in, const NodeMatrix& q,
                       const NodeMatrix& C, int* gps_in_use, int* heading_used) {
  const double M = mag_bound(c) * std::sqrt(3.0);
  *gps_in_use = gps_switch_node(g, c, in);
  const NodeMatrix m = times(g, C, in.mag, M);
  const int horizontal2 = g.add(g.mul(m(0, 0), m(0, 0)), g.mul(m(1, 0), m(1, 0)));
  const int has_horizontal = g.less(g.constant(0.0), horizontal2);
  const int evaluate = g.logical_and(g.logical_not(*gps_in_use), g.logical_and(in.mag_valid, has_horizontal));
  const FieldDecision field = field_accepts(g, c, in, evaluate, sin_dip_node(g, m, M));
  // One atan2 for either source (VectorObserver::heading_innovation): the yaw vector of q
  // (eq. 13) or the field's horizontal part. The yaw vector is scaled by a power of two
  // near the field's bound (atan2 does not see the scale) so that the selected words share
  // a format without losing its bits.
  const double scale = std::ldexp(1.0, static_cast<int>(std::floor(std::log2(M))) - 1);
  const int two_scale = g.constant(2.0 * scale);
  const int yaw_y = g.mul(two_scale, g.add(g.mul(q(0, 0), q(3, 0)), g.mul(q(1, 0), q(2, 0))));
  const int yaw_x = g.sub(g.constant(scale), g.mul(two_scale, g.add(g.mul(q(2, 0), q(2, 0)), g.mul(q(3, 0), q(3, 0)))));
  const int course = g.mul(in.gps_course_centideg, g.constant(kPi / 18000.0));
  const int target = g.select(*gps_in_use, course, g.constant(c.measurement.declination));
  const int angle = g.atan2(g.select(*gps_in_use, yaw_y, m(1, 0)), g.select(*gps_in_use, yaw_x, m(0, 0)));
  *heading_used = g.logical_or(*gps_in_use, field.used);
  const int e = g.select(*heading_used, wrap_pi_node(g, g.sub(target, angle)), g.constant(0.0));
  const int weight = g.select(*gps_in_use, g.constant(1.0), field.weight);
  return g.mul(weight, bounded_heading_node(g, e, c.vector.heading_limit));
}

// [1, d/2] (x) p (eq. 7's normalization follows).
NodeMatrix turned(Graph& g, const NodeMatrix& d, const NodeMatrix& p) {
  const int h = g.constant(0.5);
  const int dx = g.mul(h, d(0, 0)), dy = g.mul(h, d(1, 0)), dz = g.mul(h, d(2, 0));
  const int p0 = p(0, 0), p1 = p(1, 0), p2 = p(2, 0), p3 = p(3, 0);
  NodeMatrix q = constant_matrix(g, 4, 1, 0.0);
  q(0, 0) = minus_products(g, p0, {{dx, p1}, {dy, p2}, {dz, p3}});
  q(1, 0) = g.add(p1, sum_of_products(g, {{dx, p0}, {dy, p3}, {g.neg(dz), p2}}));
  q(2, 0) = g.add(p2, sum_of_products(g, {{dy, p0}, {dz, p1}, {g.neg(dx), p3}}));
  q(3, 0) = g.add(p3, sum_of_products(g, {{dz, p0}, {dx, p2}, {g.neg(dy), p1}}));
  return q;
}

void normalize_into_states(Graph& g, const NodeMatrix& next, const std::vector<std::string>& names) {
  // One Newton step, q (3 - |q|^2) / 2 (vector_observer.cpp, newton_normalized).
  int norm2 = g.constant(0.0);
  for (int i = 0; i < 4; ++i) norm2 = g.add(norm2, g.mul(next(i, 0), next(i, 0)));
  const int factor = g.mul(g.constant(0.5), g.sub(g.constant(3.0), limit_node(g, norm2, 0.5, 1.5)));
  for (int i = 0; i < 4; ++i) {
    const int qi = g.clamp(g.mul(g.clamp(next(i, 0), Interval{-2.0, 2.0}), factor), Interval{-1.0, 1.0});
    g.state_update(names[static_cast<size_t>(i)], qi);
    g.output(names[static_cast<size_t>(i)], qi);
  }
}

// VectorObserver::update_bias.
NodeMatrix next_bias(Graph& g, const EstimatorConfig& c, const NodeMatrix& b, const NodeMatrix& e, const NodeMatrix& C,
                     int heading_used, int at_rest, const NodeMatrix& gyro) {
  const VectorParams& p = c.vector;
  const VectorGain L = vector_gain(c);
  NodeMatrix nav = constant_matrix(g, 3, 1, 0.0);
  nav(0, 0) = g.mul(g.constant(L.tilt.bias), e(0, 0));
  nav(1, 0) = g.mul(g.constant(L.tilt.bias), e(1, 0));
  nav(2, 0) = g.select(heading_used, g.mul(g.constant(L.heading.bias), e(2, 0)), g.constant(0.0));
  const NodeMatrix by_gain = add(g, b, multiply(g, transpose(C), nav));
  const NodeMatrix by_rest = lowpass(g, b, gyro, lowpass_coefficient(p.rest_bias_tau, c.sample_period()), g.constant(1.0));
  NodeMatrix next = b;
  for (int i = 0; i < 3; ++i)
    next(i, 0) = limit_node(g, g.select(at_rest, by_rest(i, 0), by_gain(i, 0)), -p.bias_limit, p.bias_limit);
  return next;
}

}  // namespace

void vector_step(StepGraph& s, const EstimatorConfig& c) {
  Graph& g = s.graph;
  const VectorParams& p = c.vector;
  s.attitude_states = {"q1", "q2", "q3", "q4"};
  const StepInputs in = make_step_inputs(g, c);
  NodeMatrix q = constant_matrix(g, 4, 1, 0.0);
  for (int i = 0; i < 4; ++i) q(i, 0) = g.state(s.attitude_states[static_cast<size_t>(i)], Interval{-1.0, 1.0});
  const NodeMatrix b = p.bias ? state_vector(g, "bias_", p.bias_limit) : constant_matrix(g, 3, 1, 0.0);
  NodeMatrix lowpass_nav = state_vector(g, "accel_lp_", accel_bound(c) * std::sqrt(3.0));
  const NodeMatrix w = held_gyro(g, c, in);
  const int at_rest = rest_detector(g, c, in);

  const NodeMatrix C = dcm_nodes(g, q);
  int accel_used = -1, gps_in_use = -1, heading_used = -1;
  NodeMatrix e = tilt_innovation(g, c, in, C, &lowpass_nav, &accel_used);
  e(2, 0) = heading_innovation(g, c, in, q, C, &gps_in_use, &heading_used);
  const VectorGain L = vector_gain(c);
  NodeMatrix delta = constant_matrix(g, 3, 1, 0.0);
  delta(0, 0) = g.mul(g.constant(L.tilt.angle), e(0, 0));
  delta(1, 0) = g.mul(g.constant(L.tilt.angle), e(1, 0));
  delta(2, 0) = g.mul(g.constant(L.heading.angle), e(2, 0));

  const double rate_bound = gyro_bound(c) + p.bias_limit;
  NodeMatrix rate = subtract(g, w, b);
  for (int& id : rate.ids) id = g.clamp(id, Interval{-rate_bound, rate_bound});
  const Kinematics k = kinematics(g, symbolic::quaternion_symbolic_model(c.sample_period(), rate_bound), q, rate);
  if (p.bias) update_vector(g, "bias_", next_bias(g, c, b, e, C, heading_used, at_rest, in.gyro), p.bias_limit);
  normalize_into_states(g, turned(g, delta, k.f), s.attitude_states);
  update_vector(g, "accel_lp_", add(g, lowpass_nav, cross_nodes(g, delta, lowpass_nav)), accel_bound(c) * std::sqrt(3.0));

  g.output("status_gyro_held", g.logical_not(in.gyro_valid));
  g.output("status_accel_used", accel_used);
  g.output("status_heading_used", heading_used);
  g.output("status_gps_in_use", gps_in_use);
}

void build_vector_alignment(Graph& g, const EstimatorConfig& c) {
  const StepInputs in = make_step_inputs(g, c);
  // The attitude the common alignment output (q1..q4) is rebuilt here from its nodes: the
  // graph interns equal nodes, so this costs nothing twice.
  NodeMatrix q0 = constant_matrix(g, 4, 1, 0.0);
  for (int i = 0; i < 4; ++i) {
    for (const auto& out : g.outputs())
      if (out.first == "q" + std::to_string(i + 1)) q0(i, 0) = out.second;
  }
  const NodeMatrix C = dcm_nodes(g, q0);
  const double A = accel_bound(c) * std::sqrt(3.0);
  const NodeMatrix f_nav = times(g, C, in.accel, A);
  const double down[] = {0.0, 0.0, -c.measurement.gravity};
  const int zero = g.constant(0.0);
  for (int i = 0; i < 3; ++i) {
    const std::string axis = kAxes[i];
    g.output("accel_lp_" + axis, g.select(in.accel_valid, f_nav(i, 0), g.constant(down[i])));
    g.output("rest_accel_previous_" + axis, in.accel_counts[static_cast<size_t>(i)]);
    if (c.vector.bias) g.output("bias_" + axis, zero);
  }
  g.output("rest_count", zero);
  const double M = mag_bound(c) * std::sqrt(3.0);
  const NodeMatrix m = times(g, C, in.mag, M);
  const int norm2 = field_norm2_node(g, in, field_norm_band(c));
  const int has_field = g.logical_and(in.mag_valid, g.less(zero, norm2));
  g.output("field_set", has_field);
  g.output("field_norm2", g.select(has_field, norm2, zero));
  g.output("field_sin_dip", g.select(has_field, sin_dip_node(g, m, M), zero));
  g.output("field_disturbed_count", zero);
}

}  // namespace mpo::ir
