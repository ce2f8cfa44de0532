#include "codegen/step/measurement_graph.hpp"

#include <algorithm>
#include <cmath>

#include "codegen/ranges/range_analysis.hpp"

#include "codegen/step/angle_nodes.hpp"
#include "model/measurements/heading_source.hpp"

namespace mpo::ir {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kKnot = 1852.0 / 3600.0;
// A bound that is exact in real arithmetic, widened by the rounding of the words (as
// with_slack in mpo_gain_graph.cpp): the clamp never acts.
constexpr double kUnitSlack = 1.0 + 1e-6;

int square(Graph& g, int x) { return g.mul(x, x); }

// One exact sum (a dot), so that the root of a norm is taken from it unrounded (Graph::sqrt).
int dot3(Graph& g, const NodeMatrix& a, const NodeMatrix& b) {
  return g.dot({DotTerm{a(0, 0), b(0, 0), false}, DotTerm{a(1, 0), b(1, 0), false}, DotTerm{a(2, 0), b(2, 0), false}});
}

NodeMatrix cross(Graph& g, const NodeMatrix& a, const NodeMatrix& b) {
  NodeMatrix c = constant_matrix(g, 3, 1, 0.0);
  c(0, 0) = g.sub(g.mul(a(1, 0), b(2, 0)), g.mul(a(2, 0), b(1, 0)));
  c(1, 0) = g.sub(g.mul(a(2, 0), b(0, 0)), g.mul(a(0, 0), b(2, 0)));
  c(2, 0) = g.sub(g.mul(a(0, 0), b(1, 0)), g.mul(a(1, 0), b(0, 0)));
  return c;
}

// v / |v| with |v| clamped away from 0 (a zero vector saturates and counts).
// The upper end is at least the interval of |v| itself, so it never acts, and the range
// analysis knows each quotient is in [-1, 1] (a component over the norm it is part of).
NodeMatrix normalized(Graph& g, const NodeMatrix& v, double min_norm, double max_norm) {
  const int norm2 = dot3(g, v, v);
  const double norm2_hi = current_intervals(g)[static_cast<size_t>(norm2)].range.hi;
  const int norm = g.clamp(g.sqrt(norm2), Interval{min_norm, std::max(max_norm, std::sqrt(norm2_hi) * kUnitSlack)});
  NodeMatrix u = v;
  // No clamp on the quotients: the range analysis bounds each by 1 (a component over the
  // norm it is part of), and a clamp at exactly 1 would count the rounding of a vector
  // along an axis as a saturation.
  for (int i = 0; i < 3; ++i) u(i, 0) = g.div(v(i, 0), norm);
  return u;
}

// C_b^n of eq. 10.
NodeMatrix dcm_of_quaternion(Graph& g, const NodeMatrix& q) {
  const int q1 = q(0, 0), q2 = q(1, 0), q3 = q(2, 0), q4 = q(3, 0);
  const int two = g.constant(2.0);
  NodeMatrix c = constant_matrix(g, 3, 3, 0.0);
  c(0, 0) = g.sub(g.add(square(g, q1), square(g, q2)), g.add(square(g, q3), square(g, q4)));
  c(0, 1) = g.mul(two, g.sub(g.mul(q2, q3), g.mul(q1, q4)));
  c(0, 2) = g.mul(two, g.add(g.mul(q2, q4), g.mul(q1, q3)));
  c(1, 0) = g.mul(two, g.add(g.mul(q2, q3), g.mul(q1, q4)));
  c(1, 1) = g.sub(g.add(square(g, q1), square(g, q3)), g.add(square(g, q2), square(g, q4)));
  c(1, 2) = g.mul(two, g.sub(g.mul(q3, q4), g.mul(q1, q2)));
  c(2, 0) = g.mul(two, g.sub(g.mul(q2, q4), g.mul(q1, q3)));
  c(2, 1) = g.mul(two, g.add(g.mul(q3, q4), g.mul(q1, q2)));
  c(2, 2) = g.sub(g.add(square(g, q1), square(g, q4)), g.add(square(g, q2), square(g, q3)));
  // q is a unit quaternion (eq. 7 normalizes every state; the measurement's q from angles
  // is unit by construction), so C is a rotation and every entry is in [-1, 1]; interval
  // arithmetic gives up to [-2, 2] (sums of four products) and loses a bit downstream.
  for (int& id : c.ids) id = g.clamp(id, Interval{-kUnitSlack, kUnitSlack});
  return c;
}

// Eq. 18: the gravity part f - [w]x V_b with V_b = C_n^b V^n from GPS speed and course.
NodeMatrix centripetal_compensated(Graph& g, const EstimatorConfig& config, const StepInputs& in, const NodeMatrix& q, int use) {
  const int speed = g.mul(in.gps_speed_centiknots, g.constant(0.01 * kKnot));
  const int course = g.mul(in.gps_course_centideg, g.constant(kPi / 18000.0));
  NodeMatrix v_n = constant_matrix(g, 3, 1, 0.0);
  v_n(0, 0) = g.mul(speed, g.cos(course));
  v_n(1, 0) = g.mul(speed, g.sin(course));
  // C_n^b is a rotation: |V_b| = |V^n| = speed, so each component is within the largest
  // speed; and |w x V_b| <= |w| |V_b| with |w| = |C_s^b counts| lsb <= sqrt(3) full scale.
  const double speed_max = 100000.0 * 0.01 * kKnot * kUnitSlack;
  const double rate_norm_max = std::sqrt(3.0) * config.sensor.gyro.max_count * config.sensor.gyro.lsb * kUnitSlack;
  NodeMatrix v_b = multiply(g, transpose(dcm_of_quaternion(g, q)), v_n);
  for (int& id : v_b.ids) id = g.clamp(id, Interval{-speed_max, speed_max});
  NodeMatrix w_x_v = cross(g, in.gyro, v_b);
  for (int& id : w_x_v.ids) id = g.clamp(id, Interval{-rate_norm_max * speed_max, rate_norm_max * speed_max});
  NodeMatrix f = in.accel;
  for (int i = 0; i < 3; ++i) f(i, 0) = g.select(use, g.sub(in.accel(i, 0), w_x_v(i, 0)), in.accel(i, 0));
  return f;
}

// The GPS-course switch of step contract item 4 on the integer fix, with its hysteresis
// state "gps_engaged" (model/measurements/heading_source.cpp).
int gps_switch(Graph& g, const EstimatorConfig& config, const StepInputs& in) {
  const GpsSwitchThresholds t = gps_switch_thresholds(config.gps, config.sample_rate_hz);
  const int engaged = g.flag_state("gps_engaged");
  const int fresh = less_equal(g, in.gps_age_samples, g.constant(t.max_age_samples));
  const int usable = g.logical_and(in.gps_valid, fresh);
  const int threshold = g.select(engaged, g.constant(t.keep_centiknots), g.constant(t.on_centiknots));
  const int fast = less_equal(g, threshold, in.gps_speed_centiknots);
  const int next = g.logical_and(usable, fast);
  g.state_update("gps_engaged", next);
  return next;
}

// TRIAD near +-90 deg pitch (DESIGN.md 5.6): C_b^n rows north, east, down in the body;
// then the declination about NED z; then the quaternion of the DCM by its largest pivot
// (eq. 11 with Shepperd's choice), selected without dividing by any small pivot.
NodeMatrix triad_quaternion(Graph& g, const EstimatorConfig& config, const NodeMatrix& f, const NodeMatrix& m) {
  NodeMatrix minus_f = f;
  for (int i = 0; i < 3; ++i) minus_f(i, 0) = g.neg(f(i, 0));
  const double accel_max = config.sensor.accel.max_count * config.sensor.accel.lsb * std::sqrt(3.0);
  const double mag_max = config.sensor.mag.max_count * config.sensor.mag.lsb * std::sqrt(3.0);
  const NodeMatrix down = normalized(g, minus_f, 1e-3, accel_max);
  const NodeMatrix east = normalized(g, cross(g, down, m), 1e-6, mag_max);
  const NodeMatrix north = cross(g, east, down);
  const double cd = std::cos(config.measurement.declination), sd = std::sin(config.measurement.declination);
  NodeMatrix c = constant_matrix(g, 3, 3, 0.0);  // Rz(decl) * [north; east; down]
  for (int j = 0; j < 3; ++j) {
    c(0, j) = g.sub(g.mul(g.constant(cd), north(j, 0)), g.mul(g.constant(sd), east(j, 0)));
    c(1, j) = g.add(g.mul(g.constant(sd), north(j, 0)), g.mul(g.constant(cd), east(j, 0)));
    c(2, j) = down(j, 0);
  }
  const int one = g.constant(1.0);
  const int p1 = g.add(one, g.add(g.add(c(0, 0), c(1, 1)), c(2, 2)));
  const int p2 = g.add(one, g.sub(g.sub(c(0, 0), c(1, 1)), c(2, 2)));
  const int p3 = g.add(one, g.sub(g.sub(c(1, 1), c(0, 0)), c(2, 2)));
  const int p4 = g.add(one, g.sub(g.sub(c(2, 2), c(0, 0)), c(1, 1)));
  const int is1 = g.logical_and(g.logical_and(less_equal(g, p2, p1), less_equal(g, p3, p1)), less_equal(g, p4, p1));
  const int is2 = g.logical_and(g.logical_not(is1), g.logical_and(less_equal(g, p3, p2), less_equal(g, p4, p2)));
  const int is3 = g.logical_and(g.logical_not(g.logical_or(is1, is2)), less_equal(g, p4, p3));
  const int pivot = g.select(is1, p1, g.select(is2, p2, g.select(is3, p3, p4)));
  // The largest pivot is >= 1 (the four sum to 4), so 4 q_big >= 2.
  // The guard sits at 1/2 (as the Cholesky pivots'): a pivot exactly 1 may round below it.
  const int q_big = g.mul(g.constant(0.5), g.sqrt(g.clamp(pivot, Interval{0.5, 4.0 * kUnitSlack})));
  const int four_q = g.mul(g.constant(4.0), q_big);
  const int inverse = g.div(one, four_q);  // one division for the six quotients
  const auto over = [&](int x) { return g.clamp(g.mul(x, inverse), Interval{-kUnitSlack, kUnitSlack}); };
  const int a32 = over(g.sub(c(2, 1), c(1, 2))), a13 = over(g.sub(c(0, 2), c(2, 0))), a21 = over(g.sub(c(1, 0), c(0, 1)));
  const int s12 = over(g.add(c(0, 1), c(1, 0))), s13 = over(g.add(c(0, 2), c(2, 0))), s23 = over(g.add(c(1, 2), c(2, 1)));
  NodeMatrix q = constant_matrix(g, 4, 1, 0.0);
  q(0, 0) = g.select(is1, q_big, g.select(is2, a32, g.select(is3, a13, a21)));
  q(1, 0) = g.select(is1, a32, g.select(is2, q_big, g.select(is3, s12, s13)));
  q(2, 0) = g.select(is1, a13, g.select(is2, s12, g.select(is3, q_big, s23)));
  q(3, 0) = g.select(is1, a21, g.select(is2, s13, g.select(is3, s23, q_big)));
  return q;
}

}  // namespace

int dot3_node(Graph& g, const NodeMatrix& a, const NodeMatrix& b) { return dot3(g, a, b); }
NodeMatrix cross_nodes(Graph& g, const NodeMatrix& a, const NodeMatrix& b) { return cross(g, a, b); }
NodeMatrix dcm_nodes(Graph& g, const NodeMatrix& q) { return dcm_of_quaternion(g, q); }
int gps_switch_node(Graph& g, const EstimatorConfig& config, const StepInputs& in) { return gps_switch(g, config, in); }

std::array<int, 3> euler_of_quaternion(Graph& g, const NodeMatrix& q) {
  const NodeMatrix c = dcm_of_quaternion(g, q);
  const int pitch = g.asin(g.clamp(g.neg(c(2, 0)), Interval{-1.0, 1.0}));
  return {g.atan2(c(2, 1), c(2, 2)), pitch, g.atan2(c(1, 0), c(0, 0))};
}

NodeMatrix quaternion_of_euler(Graph& g, int roll, int pitch, int yaw) {
  const int half = g.constant(0.5);
  const int hr = g.mul(half, roll), hp = g.mul(half, pitch), hy = g.mul(half, yaw);
  const int cf = g.cos(hr), sf = g.sin(hr), ct = g.cos(hp), st = g.sin(hp), cp = g.cos(hy), sp = g.sin(hy);
  const auto triple = [&](int a, int b, int c) { return g.mul(g.mul(a, b), c); };
  NodeMatrix q = constant_matrix(g, 4, 1, 0.0);
  q(0, 0) = g.add(triple(cf, ct, cp), triple(sf, st, sp));
  q(1, 0) = g.sub(triple(sf, ct, cp), triple(cf, st, sp));
  q(2, 0) = g.add(triple(cf, st, cp), triple(sf, ct, sp));
  q(3, 0) = g.sub(triple(cf, ct, sp), triple(sf, st, cp));  // DESIGN.md 5.1: minus
  // A unit quaternion: each component in [-1, 1] (the sums of two products reach +-2 as
  // intervals).
  for (int& id : q.ids) id = g.clamp(id, Interval{-kUnitSlack, kUnitSlack});
  return q;
}

AccelAngles accel_angles(Graph& g, const MeasurementParams& mp, const NodeMatrix& f) {
  // Every use of the accelerometer's angles is gated on | |f| / g - 1 | <= gate, so f
  // matters only inside the gate. Saturating each component at A, a little beyond the
  // gate's upper end, changes nothing there (all |f_i| <= |f| <= g (1 + gate) < A) and
  // keeps the gate's decision (a component beyond A puts both |f| and the saturated norm
  // at A or above, outside the gate), while the angles' formats follow A instead of the
  // full scale (with eq. 18, |w x V_b| reaches thousands of m/s^2). A select, not a clamp:
  // it is part of the computation and counts nothing.
  const double A = 1.25 * mp.gravity * (1.0 + mp.accel_gate);
  AccelAngles a;
  a.f_gate = f;
  for (int i = 0; i < 3; ++i) {
    const int x = f(i, 0);
    const int below = g.select(g.less(g.constant(A), x), g.constant(A), x);
    a.f_gate(i, 0) = g.select(g.less(below, g.constant(-A)), g.constant(-A), below);
  }
  const double norm_max = A * std::sqrt(3.0) * 1.01;
  a.norm = g.clamp(g.sqrt(dot3(g, a.f_gate, a.f_gate)), Interval{1e-3, norm_max});
  a.roll = g.atan2(g.neg(a.f_gate(1, 0)), g.neg(a.f_gate(2, 0)));
  // f_0 / |f| is within [-1, 1] (the range analysis sees it); asin saturates a rounding
  // excess itself (mpo_math::asin_binary_angle), so no counting clamp here.
  a.pitch = g.asin(g.div(a.f_gate(0, 0), a.norm));
  a.in_gate = g.logical_and(less_equal(g, g.constant(mp.gravity * (1.0 - mp.accel_gate)), a.norm),
                            less_equal(g, a.norm, g.constant(mp.gravity * (1.0 + mp.accel_gate))));
  return a;
}

MagneticHeading magnetic_heading_node(Graph& g, const MeasurementParams& mp, int roll, int pitch, const NodeMatrix& mag) {
  // Eq. 76 (tilt compensation), 75-77, the swing correction eq. 81 and the declination.
  const int cf = g.cos(roll), sf = g.sin(roll), ct = g.cos(pitch), st = g.sin(pitch);
  const int mx = mag(0, 0), my = mag(1, 0), mz = mag(2, 0);
  const int mhx = g.add(g.add(g.mul(ct, mx), g.mul(g.mul(st, sf), my)), g.mul(g.mul(cf, st), mz));
  const int mhy = g.sub(g.mul(cf, my), g.mul(sf, mz));
  const int psi_hat = wrap_two_pi_node(g, g.neg(g.atan2(mhy, mhx)));
  const std::vector<double>& k = mp.swing;
  int psi = g.add(psi_hat, g.constant(k[0] + mp.declination));
  const int two_psi = g.mul(g.constant(2.0), psi_hat);
  psi = g.add(psi, g.add(g.mul(g.constant(k[1]), g.sin(psi_hat)), g.mul(g.constant(k[2]), g.cos(psi_hat))));
  psi = g.add(psi, g.add(g.mul(g.constant(k[3]), g.sin(two_psi)), g.mul(g.constant(k[4]), g.cos(two_psi))));
  MagneticHeading h;
  h.psi = wrap_two_pi_node(g, psi);
  h.field_vanishes = g.logical_and(equal(g, mhx, g.constant(0.0)), equal(g, mhy, g.constant(0.0)));
  return h;
}

MeasurementNodes build_measurement(Graph& g, const EstimatorConfig& config, const StepInputs& in, const NodeMatrix& q) {
  const MeasurementParams& mp = config.measurement;
  MeasurementNodes y;
  const std::array<int, 3> est = euler_of_quaternion(g, q);
  y.gps_in_use = gps_switch(g, config, in);

  // Item 2 (with eq. 18 first when configured): accelerometer roll and pitch, gated.
  const NodeMatrix f = mp.centripetal
                           ? centripetal_compensated(g, config, in, q, g.logical_and(y.gps_in_use, in.gyro_valid))
                           : in.accel;
  const AccelAngles acc = accel_angles(g, mp, f);
  const int roll_acc = acc.roll, pitch_acc = acc.pitch;
  y.accel_used = g.logical_and(in.accel_valid, acc.in_gate);
  const int steep = g.logical_or(g.less(g.constant(mp.pitch_limit), pitch_acc), g.less(pitch_acc, g.constant(-mp.pitch_limit)));
  const int singular = g.logical_and(y.accel_used, steep);
  const int roll = g.select(y.accel_used, roll_acc, est[0]);
  const int pitch = g.select(y.accel_used, pitch_acc, est[1]);

  // Items 3-4: GPS course (true), else the tilt-compensated magnetic heading.
  const MagneticHeading heading = magnetic_heading_node(g, mp, roll, pitch, in.mag);
  const int psi_mag = heading.psi;
  const int mag_used = g.logical_and(g.logical_and(in.mag_valid, g.logical_not(singular)), g.logical_not(heading.field_vanishes));
  const int psi_gps = g.mul(in.gps_course_centideg, g.constant(kPi / 18000.0));
  y.heading_used = g.logical_or(y.gps_in_use, mag_used);
  const int psi = g.select(y.gps_in_use, psi_gps, psi_mag);

  // Item 5, Euler form: roll skipped near the singularity, pitch kept.
  y.euler_active = {g.logical_and(y.accel_used, g.logical_not(singular)), y.accel_used, y.heading_used};
  y.euler = constant_matrix(g, 3, 1, 0.0);
  y.euler(0, 0) = g.select(y.euler_active[0], roll_acc, g.constant(0.0));
  y.euler(1, 0) = g.select(y.euler_active[1], pitch_acc, g.constant(0.0));
  y.euler(2, 0) = g.select(y.euler_active[2], wrap_pi_node(g, psi), g.constant(0.0));

  // Item 5, quaternion form, with the TRIAD rebuild near +-90 deg (5.6) and the sign rule.
  const NodeMatrix from_angles = quaternion_of_euler(g, roll, pitch, g.select(y.heading_used, psi, est[2]));
  const NodeMatrix from_vectors = triad_quaternion(g, config, acc.f_gate, in.mag);  // used only when singular: in the gate
  NodeMatrix yq = constant_matrix(g, 4, 1, 0.0);
  for (int i = 0; i < 4; ++i) yq(i, 0) = g.select(singular, from_vectors(i, 0), from_angles(i, 0));
  y.quat_active = g.select(singular, in.mag_valid, g.logical_or(y.accel_used, y.heading_used));
  int dot = g.constant(0.0);
  for (int i = 0; i < 4; ++i) dot = g.add(dot, g.mul(yq(i, 0), q(i, 0)));
  const int flip = g.less(dot, g.constant(0.0));
  y.quat = constant_matrix(g, 4, 1, 0.0);
  for (int i = 0; i < 4; ++i) {
    const int signed_q = g.select(flip, g.neg(yq(i, 0)), yq(i, 0));
    y.quat(i, 0) = g.select(y.quat_active, signed_q, i == 0 ? g.constant(1.0) : g.constant(0.0));
  }
  return y;
}

}  // namespace mpo::ir
