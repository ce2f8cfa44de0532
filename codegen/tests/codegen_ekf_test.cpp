// The EKF gain as the step graph computes it (codegen/step/ekf_gain_graph.cpp), evaluated
// in double, against the reference EkfGain::update over consecutive steps (issue 3,
// DESIGN.md 5.4), plus closed forms for the bound rule and for one hand-computable step.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <map>
#include <random>
#include <set>

#include "codegen/ir/evaluate_double.hpp"
#include "codegen/ranges/range_analysis.hpp"
#include "codegen/step/ekf_gain_graph.hpp"
#include "codegen/symbolic/kinematics_model.hpp"
#include "codegen/symbolic/to_graph.hpp"
#include "model/estimators/bias_states.hpp"
#include "model/estimators/ekf_bounds.hpp"
#include "model/estimators/ekf_gain.hpp"
#include "model/kinematics/euler_kinematics.hpp"
#include "model/kinematics/quaternion_kinematics.hpp"
#include "model/rotations/rotations.hpp"

using namespace mpo;
using namespace mpo::ir;

namespace {

const double kT = 0.02;

std::string entry(const char* name, int r, int c) { return std::string(name) + "_" + std::to_string(r) + "_" + std::to_string(c); }

NodeMatrix matrix_inputs(Graph& g, const char* name, int rows, int cols, Interval range) {
  NodeMatrix m{rows, cols, std::vector<int>(static_cast<size_t>(rows * cols))};
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) m(r, c) = g.input(entry(name, r, c), range);
  return m;
}

void bind(std::map<std::string, double>& values, const char* name, const MatX& m) {
  for (int r = 0; r < m.rows(); ++r)
    for (int c = 0; c < m.cols(); ++c) values[entry(name, r, c)] = m(r, c);
}

// The gain graph on named inputs F_r_c, G_r_c, active_j (or one shared flag) with outputs
// L_r_c: n states (channels + bias states), m channels.
struct EkfGraph {
  Graph g;
  int n = 0, m = 0;
  bool shared_flag = false;
  std::vector<double> d;  // D's diagonal: P = D M D / c
};

void build(EkfGraph& e, const EkfGraphParams& p, int m, bool shared_flag) {
  const int n = m + p.bias_states;
  e.n = n;
  e.m = m;
  e.shared_flag = shared_flag;
  for (int i = 0; i < n; ++i) e.d.push_back(ekf_state_scale(p, i));
  const NodeMatrix F = matrix_inputs(e.g, "F", n, n, {-2, 2});
  const NodeMatrix G = matrix_inputs(e.g, "G", n, static_cast<int>(p.Q.size()), {-1, 1});
  std::vector<int> active;
  for (int j = 0; j < m; ++j) active.push_back(e.g.flag_input(shared_flag ? "active" : "active" + std::to_string(j)));
  const EkfGainNodes out = ekf_gain_graph(e.g, p, F, G, active);
  for (int r = 0; r < out.L_o.rows; ++r)
    for (int c = 0; c < out.L_o.cols; ++c) e.g.output(entry("L", r, c), out.L_o(r, c));
}

// The graph's states for P = D M D / c at the scale c (D = I when d is empty).
std::map<std::string, double> P_states(const std::string& prefix, const MatX& P, double c,
                                       const std::vector<double>& d = {}) {
  std::map<std::string, double> s;
  const auto scale = [&d](int i) { return d.empty() ? 1.0 : d[static_cast<size_t>(i)]; };
  for (int i = 0; i < P.rows(); ++i)
    for (int j = i; j < P.cols(); ++j) s[ekf_M_state_name(prefix, i, j)] = c * P(i, j) / (scale(i) * scale(j));
  s[ekf_scale_state_name(prefix)] = c;
  return s;
}

MatX M_from_states(const std::string& prefix, const std::map<std::string, double>& s, int n) {
  MatX M(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = i; j < n; ++j) M(i, j) = M(j, i) = s.at(ekf_M_state_name(prefix, i, j));
  return M;
}

// The sum of a saturating dot before its saturation, in double.
double unsaturated_sum(const Node& dot, const std::vector<double>& values) {
  double sum = 0.0;
  for (size_t k = 0; k + 1 < dot.args.size(); k += 2)
    sum += (dot.name[k / 2] == '-' ? -1.0 : 1.0) * values[static_cast<size_t>(dot.args[k])] * values[static_cast<size_t>(dot.args[k + 1])];
  return sum;
}

struct StepResult {
  MatX L, P_next, M_next;
  double scale_next = 0.0;
  std::map<std::string, double> states;  // M's and c's next states
  int clamps_acting = 0;  // live clamp nodes whose argument was outside their range
};

StepResult evaluate(const EkfGraph& e, const std::string& prefix, const MatX& F_d, const MatX& G_d,
                    const std::vector<bool>& active, const std::map<std::string, double>& states) {
  std::map<std::string, double> inputs;
  bind(inputs, "F", F_d);
  bind(inputs, "G", G_d);
  for (int j = 0; j < e.m; ++j) inputs[e.shared_flag ? "active" : "active" + std::to_string(j)] = active[static_cast<size_t>(j)] ? 1.0 : 0.0;
  const DoubleResult r = evaluate_double(e.g, inputs, states);
  StepResult out;
  out.L = MatX(e.n, e.m);
  out.M_next = M_from_states(prefix, r.next_states, e.n);
  out.scale_next = r.next_states.at(ekf_scale_state_name(prefix));
  const VecX d = Eigen::Map<const VecX>(e.d.data(), e.n);
  out.P_next = d.asDiagonal() * out.M_next * d.asDiagonal() / out.scale_next;
  out.states = r.next_states;
  for (int row = 0; row < e.n; ++row)
    for (int c = 0; c < e.m; ++c) out.L(row, c) = r.outputs.at(entry("L", row, c));
  for (const int id : e.g.live_nodes()) {
    const Node& node = e.g.node(id);
    if (node.op == Op::clamp && r.values[static_cast<size_t>(id)] != r.values[static_cast<size_t>(node.args[0])]) ++out.clamps_acting;
    if (node.op == Op::dot && node.bounds.bounded() && r.values[static_cast<size_t>(id)] != unsaturated_sum(node, r.values))
      ++out.clamps_acting;
  }
  return out;
}

EstimatorConfig ekf_config(Form form) {
  EstimatorConfig c;
  c.kind = EstimatorKind::ekf;
  c.form = form;
  c.sample_rate_hz = 1.0 / kT;
  c.ekf.Q = Vec3(1e-4, 2e-4, 5e-4);
  c.ekf.R_quat = {1.6e-3, 2e-3, 1e-3, 3e-3};
  c.ekf.R_euler = {1.6e-3, 2.5e-3, 1e-2};
  c.ekf.P0_sigma = Vec3(10.0, 10.0, 30.0) * kDegToRad;
  return c;
}

double relative(const MatX& a, const MatX& ref) { return (a - ref).norm() / std::max(ref.norm(), 1e-300); }

// Which channels are active at step k: random (75 %), with an outage of every channel at
// steps 50-59 and a heading-only outage at 120-139.
std::vector<bool> active_at(int k, int n, std::mt19937& rng, bool shared) {
  std::bernoulli_distribution on(0.75);
  std::vector<bool> a(static_cast<size_t>(n));
  const bool common = on(rng);
  for (int j = 0; j < n; ++j) a[static_cast<size_t>(j)] = shared ? common : on(rng);
  if (k >= 50 && k < 60) std::fill(a.begin(), a.end(), false);
  if (!shared && k >= 120 && k < 140) a[static_cast<size_t>(n - 1)] = false;
  return a;
}

// 200 consecutive steps, states carried on both sides; returns the worst relative error.
// With bias states, on the augmented problem of model/estimators/bias_states.hpp.
void run_against_reference(Form form, bool shared_flag, bool bias = false) {
  const bool quat = form == Form::quat;
  const int m = quat ? 4 : 3, n = m + (bias ? 3 : 0);
  EstimatorConfig c = ekf_config(form);
  c.ekf.bias = bias;
  c.ekf.Q_bias = 1e-8;
  c.ekf.P0_bias_sigma = 2.0 * kDegToRad;
  const EkfGraphParams p = ekf_graph_params(c, "ekf_");
  const EkfBounds bounds = ekf_bounds(c);
  EkfGraph e;
  build(e, p, m, shared_flag);

  std::mt19937 rng(quat ? 11 : 12);
  std::uniform_real_distribution<double> angle(-1.2, 1.2), rate(-2.0, 2.0);
  Euler x{angle(rng), angle(rng), angle(rng)};
  Quat q = quat_from_euler(x);
  const Vec3 variance = p.initial_variance;
  MatX P0 = MatX::Zero(n, n);
  P0.topLeftCorner(3, 3) = variance.asDiagonal();
  if (quat) {
    const Eigen::Matrix<double, 4, 3> G = quat_input_jacobian(q);
    P0.topLeftCorner(4, 4) = G * variance.asDiagonal() * G.transpose();
  }
  for (int i = m; i < n; ++i) P0(i, i) = p.initial_bias_variance;
  EkfGain reference(P0, quat ? c.ekf.R_quat : c.ekf.R_euler, bounds.p_min, bounds.p_max);
  std::map<std::string, double> states = P_states(p.prefix, P0, ekf_initial_scale(p, quat), e.d);
  Vec3 w(rate(rng), rate(rng), rate(rng));
  double worst_L = 0.0, worst_P = 0.0;
  int skipped_steps = 0, acting = 0;
  std::set<double> scales;
  for (int k = 0; k < 200; ++k) {
    w += 0.2 * Vec3(rate(rng), rate(rng), rate(rng));
    w = w.cwiseMax(-3.0).cwiseMin(3.0);
    MatX F_d, G_d;
    if (quat) {
      const QuatTransition t = quat_transition(q, w, kT);
      F_d = t.F_d;
      G_d = t.G_d;
      q = t.next;
    } else {
      const EulerTransition t = euler_transition(x, w, kT, 85.0 * kDegToRad);
      F_d = t.F_d;
      G_d = t.G_d;
      x = t.next;
    }
    const std::vector<bool> active = active_at(k, m, rng, shared_flag);
    skipped_steps += std::count(active.begin(), active.end(), false) > 0 ? 1 : 0;
    const GainProblem problem = bias ? GainProblem{bias_augmented_transition(F_d, G_d), bias_augmented_input(G_d),
                                                   bias_augmented_weights(c), bias_augmented_measurement(m), active}
                                     : GainProblem{F_d, G_d, c.ekf.Q, MatX::Identity(m, m), active};
    const MatX L_ref = reference.update(problem);
    const StepResult r = evaluate(e, p.prefix, problem.F_d, problem.G_d, active, states);
    states = r.states;
    scales.insert(r.scale_next);
    acting += r.clamps_acting;
    for (int j = 0; j < m; ++j)
      if (!active[static_cast<size_t>(j)]) {
        EXPECT_EQ(r.L.col(j).norm(), 0.0) << "step " << k << " channel " << j;
      }
    worst_L = std::max(worst_L, L_ref.norm() == 0.0 ? r.L.norm() : relative(r.L, L_ref));
    worst_P = std::max(worst_P, relative(r.P_next, reference.P()));
  }
  EXPECT_GT(skipped_steps, 30);
  EXPECT_GT(scales.size(), 1u) << "the scale never moved: the renormalization is untested here";
  EXPECT_EQ(acting, 0) << "a theorem clamp acted: its bound is wrong";
  EXPECT_LT(worst_L, 1e-10);
  EXPECT_LT(worst_P, 1e-10);
  std::cout << "[ekf " << (quat ? "quat" : "euler") << (shared_flag ? " shared flag" : "") << (bias ? " bias" : "")
            << "] worst relative L_o "
            << worst_L << ", P " << worst_P << ", " << scales.size() << " scales\n";
}

}  // namespace

TEST(EkfGainGraph, QuaternionEqualsReferenceOver200Steps) { run_against_reference(Form::quat, false); }
TEST(EkfGainGraph, QuaternionWithOneSharedFlagEqualsReference) { run_against_reference(Form::quat, true); }
TEST(EkfGainGraph, EulerEqualsReferenceOver200Steps) { run_against_reference(Form::euler, false); }
TEST(EkfGainGraph, QuaternionWithBiasStatesEqualsReference) { run_against_reference(Form::quat, true, true); }
TEST(EkfGainGraph, EulerWithBiasStatesEqualsReference) { run_against_reference(Form::euler, false, true); }

// The bound rule (model/estimators/ekf_bounds.hpp) against hand-computed numbers
// (T = 0.02 s, Q_max = 5e-4). Euler: qbar = 4e-4 * 5e-4 = 2e-7, p_ss(r) = (qbar +
// sqrt(qbar^2 + 4 qbar r)) / 2; the largest r = 1e-2 gives 100 p_ss = 4.482147e-3, so
// p_max = 2^ceil(log2 4.482147e-3) = 2^-7 for every state; the initial variances (10 deg)^2
// = 0.0304617 and (30 deg)^2 are capped at p_max / 2. Quaternion: qbar = 5e-8, the largest
// r = 3e-3 gives 100 p_ss = 1.2272474e-3, p_max = 2^-9; the cap is 4 p_max / 2 = 2^-8.
// The scale spans ceil(log2(4 * 100)) = 9 powers of two. Floor 1e-6 * min R.
TEST(EkfGainGraph, BoundRuleFromTheConfiguration) {
  const EkfGraphParams e = ekf_graph_params(ekf_config(Form::euler), "x_");
  EXPECT_EQ(e.p_max, std::ldexp(1.0, -7));
  EXPECT_EQ(e.scale_steps, 9);
  EXPECT_EQ(e.initial_variance(0), std::ldexp(1.0, -8));
  EXPECT_EQ(e.initial_variance(2), std::ldexp(1.0, -8));
  EXPECT_DOUBLE_EQ(e.p_min[0], 1.6e-9);
  EXPECT_EQ(e.prefix, "x_");
  EXPECT_EQ(ekf_scale_declared_range(e).lo, 128.0);
  EXPECT_EQ(ekf_scale_declared_range(e).hi, 128.0 * 512.0);
  EXPECT_EQ(ekf_initial_scale(e, false), 256.0);  // the largest c with c * 2^-8 <= 1
  const EkfGraphParams q = ekf_graph_params(ekf_config(Form::quat));
  EXPECT_EQ(q.p_max, std::ldexp(1.0, -9));
  for (double v : q.p_min) EXPECT_DOUBLE_EQ(v, 1e-9);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(q.initial_variance(k), std::ldexp(1.0, -8));
  EXPECT_EQ(ekf_initial_scale(q, true), 1024.0);  // the diagonal of G S G^T is at most 2^-8 / 4

  // A P0 below the cap is kept: 0.01 deg.
  EstimatorConfig tiny = ekf_config(Form::euler);
  tiny.ekf.P0_sigma = Vec3::Constant(0.01 * kDegToRad);
  const EkfGraphParams t = ekf_graph_params(tiny);
  EXPECT_DOUBLE_EQ(t.initial_variance(0), std::pow(0.01 * kDegToRad, 2));
  EXPECT_EQ(ekf_initial_scale(t, false), 128.0 * 512.0);  // as fine as the scale goes

  // ekf.p_max_multiple = 1e5 (ekf_euler_broad's): 1e5 p_ss = 4.482147, p_max = 8; the
  // initial variances (10 deg)^2 = 0.0304617 and (30 deg)^2 = 0.2741557 are no longer
  // capped; ceil(log2(4e5)) = 19 scale steps.
  EstimatorConfig wide = ekf_config(Form::euler);
  wide.ekf.p_max_multiple = 1e5;
  const EkfGraphParams w = ekf_graph_params(wide);
  EXPECT_EQ(w.p_max, 8.0);
  EXPECT_EQ(w.scale_steps, 19);
  EXPECT_NEAR(w.initial_variance(0), 0.0304617, 1e-7);
  EXPECT_NEAR(w.initial_variance(2), 0.2741557, 1e-7);
  EXPECT_EQ(ekf_initial_scale(w, false), 2.0);  // 2 * 0.274 <= 1 < 4 * 0.274
}

// The steady state of the reference at rest and level (F_d = I, G_d = T I) is the rule's
// closed form p_ss per channel, and p_max is the next power of two above 100 max p_ss.
TEST(EkfGainGraph, SteadyStateOfTheRuleIsTheReferences) {
  EstimatorConfig c = ekf_config(Form::euler);
  c.ekf.Q = Vec3::Constant(5e-4);  // Q_x = qbar I exactly at level
  const EkfGraphParams p = ekf_graph_params(c);
  EkfGain reference(MatX::Identity(3, 3) * 1e-3, c.ekf.R_euler);
  const GainProblem rest{MatX::Identity(3, 3), kT * MatX::Identity(3, 3), c.ekf.Q, MatX::Identity(3, 3), {true, true, true}};
  for (int k = 0; k < 20000; ++k) reference.update(rest);
  const double qbar = kT * kT * 5e-4;
  double largest = 0.0;
  for (int j = 0; j < 3; ++j) {
    const double r = c.ekf.R_euler[static_cast<size_t>(j)];
    const double p_ss = 0.5 * (qbar + std::sqrt(qbar * qbar + 4.0 * qbar * r));
    EXPECT_NEAR(reference.P()(j, j) / p_ss, 1.0, 1e-9) << j;
    largest = std::max(largest, p_ss);
  }
  EXPECT_GE(p.p_max, 100.0 * largest);
  EXPECT_LT(p.p_max, 200.0 * largest);
}

// One step by hand, where the gain bound is tight: p_max = 1/2 (so c >= 2), F_d = I,
// P = diag(0.03, 0.02, 0.5) at c = 2, R_0 = P_00 and R_2 = P_22 = p_max: K_jj = P (P + R)^-1
// = 1/2, for channel 2 the bound sqrt(1 / (R_2 / p_max)) / 2 exactly; P+_jj = P_jj / 2;
// P-_jj = P+_jj + T^2 Q_j; M's largest diagonal entry 2 P-_22 = 0.5 needs no new scale.
// Channel 1 skipped: its column of L_o is 0 and P_11 gains only T^2 Q_1. Then an outage of
// channels 0 and 1 with P_11 at p_max and P_01 = 0.01, P_00 = 0.02, at the smallest scale:
// P-_11 = 0.5 + 8e-8 exceeds the bound, so row and column 1 are scaled by
// sqrt(p_max / P-_11): P_11 lands on p_max and P_01 becomes 0.01 sqrt(0.5 / (0.5 + 8e-8));
// P_00 (below its bound) gains T^2 Q_0.
namespace {

// The parameters of the two hand-computed tests: p_max = 1/2, so c in [2, 1024].
EkfGraphParams hand_params() {
  EkfGraphParams p;
  p.Q = Vec3(1e-4, 2e-4, 3e-4);
  p.p_max = 0.5;
  p.scale_steps = 9;
  p.p_min = {1e-9, 1e-9, 1e-9};
  p.R = {0.03, 0.05, 0.5};
  return p;
}

}  // namespace

TEST(EkfGainGraph, HandComputedStepAtTheGainBound) {
  const EkfGraphParams p = hand_params();
  EkfGraph e;
  build(e, p, 3, false);
  const MatX I = MatX::Identity(3, 3);
  const StepResult r =
      evaluate(e, p.prefix, I, kT * I, {true, false, true}, P_states(p.prefix, Eigen::Vector3d(0.03, 0.02, 0.5).asDiagonal(), 2.0));
  EXPECT_EQ(r.clamps_acting, 0);
  EXPECT_NEAR(r.L(0, 0), 0.5, 1e-15);
  EXPECT_NEAR(r.L(2, 2), 0.5, 1e-15);
  EXPECT_EQ(r.L.col(1).norm(), 0.0);
  EXPECT_NEAR(r.L(0, 2), 0.0, 1e-15);
  EXPECT_EQ(r.scale_next, 2.0);
  EXPECT_NEAR(r.P_next(0, 0), 0.015 + 4e-4 * 1e-4, 1e-15);
  EXPECT_NEAR(r.P_next(1, 1), 0.02 + 4e-4 * 2e-4, 1e-15);
  EXPECT_NEAR(r.P_next(2, 2), 0.25 + 4e-4 * 3e-4, 1e-15);
  EXPECT_NEAR(r.P_next(0, 1), 0.0, 1e-15);

  MatX P_outage = Eigen::Vector3d(0.02, 0.5, 0.27).asDiagonal();
  P_outage(0, 1) = P_outage(1, 0) = 0.01;
  const StepResult outage = evaluate(e, p.prefix, I, kT * I, {false, false, true}, P_states(p.prefix, P_outage, 2.0));
  EXPECT_EQ(outage.scale_next, 2.0);
  EXPECT_NEAR(outage.P_next(1, 1), 0.5, 1e-15);
  EXPECT_NEAR(outage.P_next(0, 1), 0.01 * std::sqrt(0.5 / (0.5 + 4e-4 * 2e-4)), 1e-15);
  EXPECT_NEAR(outage.P_next(0, 0), 0.02 + 4e-4 * 1e-4, 1e-15);
}

// The scale by hand (p_max = 1/2: c in [2, 1024]), every channel skipped, G_d = T I.
// F_d = 2 I from P = 0.1 I at c = 8 (M = 0.8 I): M- = 3.2 I + 8 T^2 Q, above 2, so c drops by
// 4 to 2 and P- = 0.4 I + T^2 Q. F_d = I from P = 0.01 I at c = 8: M- = 0.08 I + 8 T^2 Q, below
// 1/4, so c doubles. F_d = 2 I from diag(0.3, 0.1, 0.1) at the smallest scale: no room, so
// P-_00 = 1.2 + T^2 Q_0 is held at p_max and P-_11 = 0.4 + T^2 Q_1 is kept.
TEST(EkfGainGraph, ScaleFollowsP) {
  const EkfGraphParams p = hand_params();
  EkfGraph e;
  build(e, p, 3, false);
  const MatX I = MatX::Identity(3, 3);
  const Eigen::Vector3d TTQ = kT * kT * p.Q;
  const std::vector<bool> none{false, false, false};

  const StepResult down = evaluate(e, p.prefix, 2.0 * I, kT * I, none, P_states(p.prefix, 0.1 * I, 8.0));
  EXPECT_EQ(down.scale_next, 2.0);
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(down.P_next(j, j), 0.4 + TTQ(j), 1e-15) << j;
  EXPECT_LE(down.M_next.diagonal().maxCoeff(), 1.0);

  const StepResult up = evaluate(e, p.prefix, I, kT * I, none, P_states(p.prefix, 0.01 * I, 8.0));
  EXPECT_EQ(up.scale_next, 16.0);
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(up.P_next(j, j), 0.01 + TTQ(j), 1e-15) << j;

  const StepResult capped =
      evaluate(e, p.prefix, 2.0 * I, kT * I, none, P_states(p.prefix, Eigen::Vector3d(0.3, 0.1, 0.1).asDiagonal(), 2.0));
  EXPECT_EQ(capped.scale_next, 2.0);
  EXPECT_NEAR(capped.P_next(0, 0), 0.5, 1e-15);
  EXPECT_NEAR(capped.P_next(1, 1), 0.4 + TTQ(1), 1e-15);
  EXPECT_NEAR(capped.P_next(0, 1), 0.0, 1e-15);
}

// Range analysis bounds every live node; P's states carry their declared ranges.
TEST(EkfGainGraph, RangeAnalysisBoundsEveryNode) {
  for (Form form : {Form::quat, Form::euler}) {
    const int n = form == Form::quat ? 4 : 3;
    const EkfGraphParams p = ekf_graph_params(ekf_config(form));
    for (bool shared : {false, true}) {
      EkfGraph e;
      build(e, p, n, shared);
      std::vector<NodeRange> ranges;
      ASSERT_NO_THROW(ranges = analyse_ranges(e.g));
      std::map<std::string, int> ops;
      for (const int id : e.g.live_nodes()) {
        const Node& node = e.g.node(id);
        ++ops[to_string(node.op)];
        EXPECT_TRUE(ranges[static_cast<size_t>(id)].range.bounded()) << label_of(e.g, id);
        if (node.op == Op::state) {
          EXPECT_EQ(ranges[static_cast<size_t>(id)].source, RangeSource::declared);
        }
      }
      EXPECT_EQ(ops["state"], n * (n + 1) / 2 + 1);  // M's upper triangle and the scale
      EXPECT_EQ(e.g.state_updates().size(), static_cast<size_t>(n * (n + 1) / 2 + 1));
      std::cout << "[ekf " << (n == 4 ? "quat" : "euler") << (shared ? " shared flag" : "") << "] live nodes "
                << e.g.live_nodes().size() << ":";
      for (const auto& [op, count] : ops) std::cout << " " << op << " " << count;
      std::cout << "\n";
    }
  }
}

// With F_d and G_d from the GiNaC kinematics (as the step builds them: attitude states,
// gyro inputs at the ADIS16407's 300 deg/s), range analysis still bounds every node; the
// analysed ranges of K, L_o and the unclamped prediction are reported against P's bounds.
TEST(EkfGainGraph, RangesWithTheSymbolicKinematics) {
  const double rate = 300.0 * kDegToRad;
  for (Form form : {Form::quat, Form::euler}) {
    const bool quat = form == Form::quat;
    const symbolic::SymbolicModel model =
        quat ? symbolic::quaternion_symbolic_model(kT, rate) : symbolic::euler_symbolic_model(kT);
    const int n = static_cast<int>(model.x.size());
    Graph g;
    symbolic::SymbolNodes symbols;
    for (int i = 0; i < n; ++i) {
      const double bound = quat ? 1.0 : (i == 1 ? 85.0 * kDegToRad : kPi);
      symbols[model.x[static_cast<size_t>(i)]] = g.state("x" + std::to_string(i), Interval{-bound, bound});
    }
    for (int i = 0; i < 3; ++i) symbols[model.w[static_cast<size_t>(i)]] = g.input("w" + std::to_string(i), Interval{-rate, rate});
    symbolic::GraphConverter converter(g, symbols);
    const NodeMatrix F{n, n, converter.convert(model.F_d)};
    const NodeMatrix G{n, 3, converter.convert(model.G_d)};
    std::vector<int> active;
    // The step's flags: one for the quaternion measurement, one per Euler channel.
    for (int j = 0; j < n; ++j) active.push_back(g.flag_input(quat ? "active" : "active" + std::to_string(j)));
    const EkfGraphParams p = ekf_graph_params(ekf_config(form));
    const EkfGainNodes out = ekf_gain_graph(g, p, F, G, active);
    for (int r = 0; r < n; ++r)
      for (int c = 0; c < n; ++c) g.output(entry("L", r, c), out.L_o(r, c));
    std::vector<NodeRange> ranges;
    ASSERT_NO_THROW(ranges = analyse_ranges(g));
    double L_max = 0.0, widest = 0.0;
    for (int r = 0; r < n; ++r)
      for (int c = 0; c < n; ++c) L_max = std::max(L_max, ranges[static_cast<size_t>(out.L_o(r, c))].range.magnitude());
    for (const auto& [name, id] : g.state_updates()) {
      if (name.rfind(p.prefix, 0) != 0 || name == ekf_scale_state_name(p.prefix)) continue;
      int at = id;  // the diagonal's floor p_min is a select over the prediction
      while (g.node(at).op == Op::select) at = g.is_constant(g.node(at).args[2]) ? g.node(at).args[1] : g.node(at).args[2];
      const Node& dot = g.node(at);  // the prediction, saturated into P's declared range
      ASSERT_EQ(dot.op, Op::dot) << name;
      ASSERT_TRUE(dot.bounds.bounded()) << name;
      double reach = 0.0;
      for (size_t k = 0; k + 1 < dot.args.size(); k += 2)
        reach += ranges[static_cast<size_t>(dot.args[k])].range.magnitude() * ranges[static_cast<size_t>(dot.args[k + 1])].range.magnitude();
      widest = std::max(widest, reach / dot.bounds.magnitude());
    }
    std::cout << "[ekf " << (quat ? "quat" : "euler") << " kinematics] |L_o| <= " << L_max
              << "; unclamped prediction up to " << widest << " x its declared bound\n";
  }
}

TEST(EkfGainGraph, BadParametersAreRejected) {
  EkfGraphParams p;
  p.p_max = 0.5;
  p.p_min = {1e-9, 1e-9, 1e-9};
  p.R = {1e-3, 0.0, 1e-3};
  Graph g;
  const NodeMatrix F = matrix_inputs(g, "F", 3, 3, {-2, 2});
  const NodeMatrix G = matrix_inputs(g, "G", 3, 3, {-1, 1});
  const std::vector<int> active{g.flag_input("a0"), g.flag_input("a1"), g.flag_input("a2")};
  EXPECT_THROW(ekf_gain_graph(g, p, F, G, active), std::invalid_argument);
  p.R = {1e-3, 1e-3, 1e-3};
  p.p_min[2] = 0.5;
  EXPECT_THROW(ekf_gain_graph(g, p, F, G, active), std::invalid_argument);
  p.p_min[2] = 1e-9;
  EXPECT_THROW(ekf_gain_graph(g, p, F, G, {active[0], active[1]}), std::invalid_argument);
  p.p_max = 0.3;  // not a power of two
  EXPECT_THROW(ekf_gain_graph(g, p, F, G, active), std::invalid_argument);
}
