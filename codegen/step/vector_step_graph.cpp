#include "codegen/step/vector_step_graph.hpp"

#include <cmath>
#include <string>

#include "codegen/step/angle_nodes.hpp"
#include "codegen/step/measurement_graph.hpp"
#include "codegen/step/step_parts.hpp"
#include "model/core/lowpass.hpp"
#include "model/estimators/vector_gain.hpp"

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

// RestDetector::update (model/measurements/rest_detector.cpp): returns at_rest.
int rest_detector(Graph& g, const EstimatorConfig& c, const StepInputs& in, NodeMatrix* gyro_lowpass) {
  const VectorParams& p = c.vector;
  const double alpha = lowpass_coefficient(p.rest_filter_tau, c.sample_period());
  const double needed = static_cast<double>(samples_of(p.rest_time, c.sample_period()));
  const int valid = g.logical_and(in.gyro_valid, in.accel_valid);
  const NodeMatrix gyro_lp = lowpass(g, state_vector(g, "rest_gyro_lp_", gyro_bound(c)), in.gyro, alpha, valid);
  const NodeMatrix accel_lp = lowpass(g, state_vector(g, "rest_accel_lp_", accel_bound(c)), in.accel, alpha, valid);
  update_vector(g, "rest_gyro_lp_", gyro_lp, gyro_bound(c));
  update_vector(g, "rest_accel_lp_", accel_lp, accel_bound(c));
  const NodeMatrix deviation = subtract(g, in.accel, accel_lp);
  // Squared norms against squared thresholds: the same decision without a root.
  const int slow = less_equal(g, dot3_node(g, gyro_lp, gyro_lp), g.constant(p.rest_gyro * p.rest_gyro));
  const int steady = less_equal(g, dot3_node(g, deviation, deviation), g.constant(p.rest_accel * p.rest_accel));
  const int count = g.state("rest_count", Interval{0.0, needed});
  const int counted = limit_node(g, g.add(count, g.constant(1.0)), 0.0, needed);
  const int next = g.select(g.logical_and(valid, g.logical_and(slow, steady)), counted, g.constant(0.0));
  g.state_update("rest_count", next);
  *gyro_lowpass = gyro_lp;
  return less_equal(g, g.constant(needed), next);
}

// The tilt innovation (VectorObserver::tilt_innovation); updates *lowpass.
NodeMatrix tilt_innovation(Graph& g, const EstimatorConfig& c, const StepInputs& in, const NodeMatrix& C,
                           NodeMatrix* lowpass_nav, int* accel_used) {
  const VectorParams& p = c.vector;
  const double gravity = c.measurement.gravity;
  const double A = accel_bound(c);
  const int norm = norm_of(g, in.accel, 0.0, A * std::sqrt(3.0));  // only compared
  const int in_gate = g.logical_and(less_equal(g, g.constant(gravity * (1.0 - p.accel_gate)), norm),
                                    less_equal(g, norm, g.constant(gravity * (1.0 + p.accel_gate))));
  *accel_used = g.logical_and(in.accel_valid, in_gate);
  const NodeMatrix f_nav = times(g, C, in.accel, A * std::sqrt(3.0));
  *lowpass_nav = lowpass(g, *lowpass_nav, f_nav, lowpass_coefficient(p.accel_tau, c.sample_period()), *accel_used);
  const int n = norm_of(g, *lowpass_nav, 0.25 * gravity, 3.0 * A);
  const int usable = g.less(g.constant(0.5 * gravity), n);
  NodeMatrix e = constant_matrix(g, 3, 1, 0.0);
  // u x [0 0 -1] = (-u_y, u_x, 0) with u = lowpass / |lowpass|.
  e(0, 0) = g.select(usable, g.neg(g.div((*lowpass_nav)(1, 0), n)), g.constant(0.0));
  e(1, 0) = g.select(usable, g.div((*lowpass_nav)(0, 0), n), g.constant(0.0));
  return e;
}

// FieldReference::accept (model/measurements/field_reference.cpp) when `evaluate`, else
// the states held; returns whether the sample may correct heading.
int field_accepts(Graph& g, const EstimatorConfig& c, int evaluate, int norm, int sin_dip) {
  const VectorParams& p = c.vector;
  const double hold = static_cast<double>(samples_of(p.mag_hold, c.sample_period()));
  const double alpha = lowpass_coefficient(p.mag_reference_tau, c.sample_period());
  const int set = g.flag_state("field_set");
  const int ref_norm = g.state("field_norm", Interval{0.0, mag_bound(c) * std::sqrt(3.0)});
  const int ref_dip = g.state("field_sin_dip", Interval{-1.0, 1.0});
  const int held = g.state("field_disturbed_count", Interval{0.0, hold});
  const auto within = [&](int a, int b, int gate) {
    const int d = g.sub(a, b);
    return g.logical_and(less_equal(g, d, gate), less_equal(g, g.neg(gate), d));
  };
  const int close = g.logical_and(within(norm, ref_norm, g.mul(g.constant(p.mag_norm_gate), ref_norm)),
                                  within(sin_dip, ref_dip, g.constant(p.mag_dip_gate)));
  const int reject = g.logical_and(set, g.logical_and(g.logical_not(close), g.less(held, g.constant(hold))));
  const int reset = g.logical_and(g.logical_not(reject), g.logical_not(g.logical_and(set, close)));
  const int follow = g.logical_and(set, close);
  const int a = g.constant(alpha);
  const int followed_norm = g.add(ref_norm, g.mul(a, g.sub(norm, ref_norm)));
  const int followed_dip = g.add(ref_dip, g.mul(a, g.sub(sin_dip, ref_dip)));
  const int next_norm = g.select(reset, norm, g.select(follow, followed_norm, ref_norm));
  const int next_dip = g.select(reset, sin_dip, g.select(follow, followed_dip, ref_dip));
  const int next_held = g.select(reject, g.add(held, g.constant(1.0)), g.constant(0.0));
  g.state_update("field_set", g.select(evaluate, g.logical_or(set, reset), set));
  g.state_update("field_norm", g.clamp(g.select(evaluate, next_norm, ref_norm), Interval{0.0, mag_bound(c) * std::sqrt(3.0)}));
  g.state_update("field_sin_dip", g.clamp(g.select(evaluate, next_dip, ref_dip), Interval{-1.0, 1.0}));
  g.state_update("field_disturbed_count", g.select(evaluate, next_held, held));
  return g.logical_and(evaluate, g.logical_not(reject));
}

// The heading innovation (VectorObserver::heading_innovation), capped at heading_limit.
int heading_innovation(Graph& g, const EstimatorConfig& c, const StepInputs& in, const NodeMatrix& q,
                       const NodeMatrix& C, int* gps_in_use, int* heading_used) {
  const double M = mag_bound(c) * std::sqrt(3.0);
  *gps_in_use = gps_switch_node(g, c, in);
  const NodeMatrix m = times(g, C, in.mag, M);
  const int horizontal2 = g.add(g.mul(m(0, 0), m(0, 0)), g.mul(m(1, 0), m(1, 0)));
  const int has_horizontal = g.less(g.constant(0.0), horizontal2);
  const int norm = norm_of(g, m, 1e-3, M * std::sqrt(3.0));
  const int sin_dip = g.clamp(g.div(m(2, 0), norm), Interval{-1.0, 1.0});
  const int evaluate = g.logical_and(g.logical_not(*gps_in_use), g.logical_and(in.mag_valid, has_horizontal));
  const int mag_used = field_accepts(g, c, evaluate, norm, sin_dip);
  const int e_mag = g.neg(wrap_pi_node(g, g.sub(g.atan2(m(1, 0), m(0, 0)), g.constant(c.measurement.declination))));
  // Yaw of q (eq. 13) for the GPS course's error.
  const int two = g.constant(2.0);
  const int yaw_y = g.mul(two, g.add(g.mul(q(0, 0), q(3, 0)), g.mul(q(1, 0), q(2, 0))));
  const int yaw_x = g.sub(g.constant(1.0), g.mul(two, g.add(g.mul(q(2, 0), q(2, 0)), g.mul(q(3, 0), q(3, 0)))));
  const int course = g.mul(in.gps_course_centideg, g.constant(kPi / 18000.0));
  const int e_gps = wrap_pi_node(g, g.sub(course, g.atan2(yaw_y, yaw_x)));
  *heading_used = g.logical_or(*gps_in_use, mag_used);
  const int e = g.select(*gps_in_use, e_gps, g.select(mag_used, e_mag, g.constant(0.0)));
  return limit_node(g, e, -c.vector.heading_limit, c.vector.heading_limit);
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
  int norm2 = g.constant(0.0);
  for (int i = 0; i < 4; ++i) norm2 = g.add(norm2, g.mul(next(i, 0), next(i, 0)));
  const int inverse_norm = g.div(g.constant(1.0), g.sqrt(g.clamp(norm2, Interval{0.25, 4.0})));
  for (int i = 0; i < 4; ++i) {
    const int qi = g.clamp(g.mul(g.clamp(next(i, 0), Interval{-2.0, 2.0}), inverse_norm), Interval{-1.0, 1.0});
    g.state_update(names[static_cast<size_t>(i)], qi);
    g.output(names[static_cast<size_t>(i)], qi);
  }
}

// VectorObserver::update_bias.
NodeMatrix next_bias(Graph& g, const EstimatorConfig& c, const NodeMatrix& b, const NodeMatrix& e, const NodeMatrix& C,
                     int heading_used, int at_rest, const NodeMatrix& gyro_lp) {
  const VectorParams& p = c.vector;
  const VectorGain L = vector_gain(c);
  NodeMatrix nav = constant_matrix(g, 3, 1, 0.0);
  nav(0, 0) = g.mul(g.constant(L.tilt.bias), e(0, 0));
  nav(1, 0) = g.mul(g.constant(L.tilt.bias), e(1, 0));
  nav(2, 0) = g.select(heading_used, g.mul(g.constant(L.heading.bias), e(2, 0)), g.constant(0.0));
  const NodeMatrix by_gain = add(g, b, multiply(g, transpose(C), nav));
  const NodeMatrix by_rest = lowpass(g, b, gyro_lp, lowpass_coefficient(p.rest_bias_tau, c.sample_period()), g.constant(1.0));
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
  NodeMatrix gyro_lp;
  const int at_rest = rest_detector(g, c, in, &gyro_lp);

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
  if (p.bias) update_vector(g, "bias_", next_bias(g, c, b, e, C, heading_used, at_rest, gyro_lp), p.bias_limit);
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
    g.output("rest_gyro_lp_" + axis, in.gyro(i, 0));
    g.output("rest_accel_lp_" + axis, in.accel(i, 0));
    if (c.vector.bias) g.output("bias_" + axis, zero);
  }
  g.output("rest_count", zero);
  const double M = mag_bound(c) * std::sqrt(3.0);
  const NodeMatrix m = times(g, C, in.mag, M);
  const int norm2 = dot3_node(g, m, m);
  const int has_field = g.logical_and(in.mag_valid, g.less(zero, norm2));
  const int norm = g.clamp(g.sqrt(norm2), Interval{1e-3, M * std::sqrt(3.0)});
  g.output("field_set", has_field);
  g.output("field_norm", g.select(has_field, norm, zero));
  g.output("field_sin_dip", g.select(has_field, g.clamp(g.div(m(2, 0), norm), Interval{-1.0, 1.0}), zero));
  g.output("field_disturbed_count", zero);
}

}  // namespace mpo::ir
