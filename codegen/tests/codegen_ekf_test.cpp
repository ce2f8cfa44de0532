// The EKF gain as the step graph computes it (codegen/step/ekf_gain_graph.cpp), evaluated
// in double, against the reference EkfGain::update over consecutive steps (issue 3,
// DESIGN.md 5.4), plus closed forms for the bound rule and for one hand-computable step.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <map>
#include <random>

#include "codegen/ir/evaluate_double.hpp"
#include "codegen/ranges/range_analysis.hpp"
#include "codegen/step/ekf_gain_graph.hpp"
#include "codegen/symbolic/kinematics_model.hpp"
#include "codegen/symbolic/to_graph.hpp"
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

// The gain graph on named inputs F_r_c, G_r_c, active_j (or one shared flag) with outputs L_r_c.
struct EkfGraph {
  Graph g;
  int n = 0;
  bool shared_flag = false;
};

void build(EkfGraph& e, const EkfGraphParams& p, int n, bool shared_flag) {
  e.n = n;
  e.shared_flag = shared_flag;
  const NodeMatrix F = matrix_inputs(e.g, "F", n, n, {-2, 2});
  const NodeMatrix G = matrix_inputs(e.g, "G", n, 3, {-1, 1});
  std::vector<int> active;
  for (int j = 0; j < n; ++j) active.push_back(e.g.flag_input(shared_flag ? "active" : "active" + std::to_string(j)));
  const EkfGainNodes out = ekf_gain_graph(e.g, p, F, G, active);
  for (int r = 0; r < out.L_o.rows; ++r)
    for (int c = 0; c < out.L_o.cols; ++c) e.g.output(entry("L", r, c), out.L_o(r, c));
}

std::map<std::string, double> P_states(const std::string& prefix, const MatX& P) {
  std::map<std::string, double> s;
  for (int i = 0; i < P.rows(); ++i)
    for (int j = i; j < P.cols(); ++j) s[ekf_P_state_name(prefix, i, j)] = P(i, j);
  return s;
}

MatX P_from_states(const std::string& prefix, const std::map<std::string, double>& s, int n) {
  MatX P(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = i; j < n; ++j) P(i, j) = P(j, i) = s.at(ekf_P_state_name(prefix, i, j));
  return P;
}

// The sum of a saturating dot before its saturation, in double.
double unsaturated_sum(const Node& dot, const std::vector<double>& values) {
  double sum = 0.0;
  for (size_t k = 0; k + 1 < dot.args.size(); k += 2)
    sum += (dot.name[k / 2] == '-' ? -1.0 : 1.0) * values[static_cast<size_t>(dot.args[k])] * values[static_cast<size_t>(dot.args[k + 1])];
  return sum;
}

struct StepResult {
  MatX L, P_next;
  int clamps_acting = 0;  // live clamp nodes whose argument was outside their range
};

StepResult evaluate(const EkfGraph& e, const std::string& prefix, const MatX& F_d, const MatX& G_d,
                    const std::vector<bool>& active, const MatX& P) {
  std::map<std::string, double> inputs;
  bind(inputs, "F", F_d);
  bind(inputs, "G", G_d);
  for (int j = 0; j < e.n; ++j) inputs[e.shared_flag ? "active" : "active" + std::to_string(j)] = active[static_cast<size_t>(j)] ? 1.0 : 0.0;
  const DoubleResult r = evaluate_double(e.g, inputs, P_states(prefix, P));
  StepResult out{MatX(e.n, e.n), P_from_states(prefix, r.next_states, e.n), 0};
  for (int row = 0; row < e.n; ++row)
    for (int c = 0; c < e.n; ++c) out.L(row, c) = r.outputs.at(entry("L", row, c));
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
void run_against_reference(Form form, bool shared_flag) {
  const bool quat = form == Form::quat;
  const int n = quat ? 4 : 3;
  const EstimatorConfig c = ekf_config(form);
  const EkfGraphParams p = ekf_graph_params(c, "ekf_");
  EkfGraph e;
  build(e, p, n, shared_flag);

  std::mt19937 rng(quat ? 11 : 12);
  std::uniform_real_distribution<double> angle(-1.2, 1.2), rate(-2.0, 2.0);
  Euler x{angle(rng), angle(rng), angle(rng)};
  Quat q = quat_from_euler(x);
  const Vec3 variance = p.initial_variance;
  MatX P0 = MatX(variance.asDiagonal());
  if (quat) {
    const Eigen::Matrix<double, 4, 3> G = quat_input_jacobian(q);
    P0 = G * variance.asDiagonal() * G.transpose();
  }
  EkfGain reference(P0, quat ? c.ekf.R_quat : c.ekf.R_euler, p.p_min, p.p_max);
  MatX P_graph = P0;
  Vec3 w(rate(rng), rate(rng), rate(rng));
  double worst_L = 0.0, worst_P = 0.0;
  int skipped_steps = 0, acting = 0;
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
    const std::vector<bool> active = active_at(k, n, rng, shared_flag);
    skipped_steps += std::count(active.begin(), active.end(), false) > 0 ? 1 : 0;
    const MatX L_ref = reference.update(GainProblem{F_d, G_d, c.ekf.Q, MatX::Identity(n, n), active});
    const StepResult r = evaluate(e, p.prefix, F_d, G_d, active, P_graph);
    P_graph = r.P_next;
    acting += r.clamps_acting;
    for (int j = 0; j < n; ++j)
      if (!active[static_cast<size_t>(j)]) {
        EXPECT_EQ(r.L.col(j).norm(), 0.0) << "step " << k << " channel " << j;
      }
    worst_L = std::max(worst_L, L_ref.norm() == 0.0 ? r.L.norm() : relative(r.L, L_ref));
    worst_P = std::max(worst_P, relative(P_graph, reference.P()));
  }
  EXPECT_GT(skipped_steps, 30);
  EXPECT_EQ(acting, 0) << "a theorem clamp acted: its bound is wrong";
  EXPECT_LT(worst_L, 1e-10);
  EXPECT_LT(worst_P, 1e-10);
  std::cout << "[ekf " << (quat ? "quat" : "euler") << (shared_flag ? " shared flag" : "") << "] worst relative L_o "
            << worst_L << ", P " << worst_P << "\n";
}

}  // namespace

TEST(EkfGainGraph, QuaternionEqualsReferenceOver200Steps) { run_against_reference(Form::quat, false); }
TEST(EkfGainGraph, QuaternionWithOneSharedFlagEqualsReference) { run_against_reference(Form::quat, true); }
TEST(EkfGainGraph, EulerEqualsReferenceOver200Steps) { run_against_reference(Form::euler, false); }

// The bound rule (model/estimators/ekf_bounds.hpp) against hand-computed numbers
// (T = 0.02 s, Q_max = 5e-4). Euler: qbar = 4e-4 * 5e-4 = 2e-7, p_ss(r) = (qbar +
// sqrt(qbar^2 + 4 qbar r)) / 2: r = 1.6e-3 gives p_max = 100 p_ss = 1.798882e-3, r = 1e-2
// gives 4.482147e-3; the initial variances (10 deg)^2 = 0.0304617 and (30 deg)^2 are
// capped at p_max / 2. Quaternion: qbar = 5e-8, the largest r = 3e-3 gives 1.2272474e-3
// for every state; the cap is 4 p_max / 2 = 2.4544948e-3. Floor 1e-6 * min R.
TEST(EkfGainGraph, BoundRuleFromTheConfiguration) {
  const EkfGraphParams e = ekf_graph_params(ekf_config(Form::euler), "x_");
  ASSERT_EQ(e.p_max.size(), 3u);
  EXPECT_NEAR(e.p_max[0], 1.798882e-3, 1e-9);
  EXPECT_NEAR(e.p_max[2], 4.482147e-3, 1e-9);
  EXPECT_NEAR(e.initial_variance(0), 1.798882e-3 / 2, 1e-9);
  EXPECT_NEAR(e.initial_variance(2), 4.482147e-3 / 2, 1e-9);
  EXPECT_DOUBLE_EQ(e.p_min[0], 1.6e-9);
  EXPECT_EQ(e.prefix, "x_");
  const EkfGraphParams q = ekf_graph_params(ekf_config(Form::quat));
  ASSERT_EQ(q.p_max.size(), 4u);
  for (double v : q.p_max) EXPECT_NEAR(v, 1.2272474e-3, 1e-9);
  for (double v : q.p_min) EXPECT_DOUBLE_EQ(v, 1e-9);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(q.initial_variance(k), 2.4544948e-3, 1e-9);

  // A P0 below the cap is kept: 0.01 deg.
  EstimatorConfig tiny = ekf_config(Form::euler);
  tiny.ekf.P0_sigma = Vec3::Constant(0.01 * kDegToRad);
  const EkfGraphParams t = ekf_graph_params(tiny);
  EXPECT_DOUBLE_EQ(t.initial_variance(0), std::pow(0.01 * kDegToRad, 2));
}

// The steady state of the rule is the reference's: at rest and level (F_d = I, G_d = T I)
// the reference's P converges to p_ss per channel, i.e. p_max / 100 when P0 is tiny.
TEST(EkfGainGraph, SteadyStateOfTheRuleIsTheReferences) {
  EstimatorConfig c = ekf_config(Form::euler);
  c.ekf.Q = Vec3::Constant(5e-4);  // Q_x = qbar I exactly at level
  c.ekf.P0_sigma = Vec3::Constant(0.01 * kDegToRad);
  const EkfGraphParams p = ekf_graph_params(c);
  EkfGain reference(MatX::Identity(3, 3) * 1e-3, c.ekf.R_euler);
  const GainProblem rest{MatX::Identity(3, 3), kT * MatX::Identity(3, 3), c.ekf.Q, MatX::Identity(3, 3), {true, true, true}};
  for (int k = 0; k < 20000; ++k) reference.update(rest);
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(reference.P()(j, j) * kEkfSteadyMultiple / p.p_max[static_cast<size_t>(j)], 1.0, 1e-9);
}

// One step by hand, where the gain bound is tight: F_d = I, P = diag(0.03, 0.02, 0.27) with
// R_0 = P_00 and R_2 = P_22 at their p_max: K_jj = P (P + R)^-1 = 1/2, the bound
// sqrt(p_max / r) / 2 exactly; P+_jj = P_jj / 2; P-_jj = P+_jj + T^2 Q_j. Channel 1 skipped:
// its column of L_o is 0 and P_11 gains only T^2 Q_1. Then an outage of channels 0 and 1
// with P_11 at its p_max and P_01 = 0.01, P_00 = 0.02: P-_11 = 0.04 + 8e-8 exceeds the bound,
// so row and column 1 are scaled by sqrt(p_max / P-_11): P_11 lands on p_max and P_01
// becomes 0.01 * sqrt(0.04 / (0.04 + 8e-8)); P_00 (below its bound) gains T^2 Q_0.
TEST(EkfGainGraph, HandComputedStepAtTheGainBound) {
  EkfGraphParams p;
  p.Q = Vec3(1e-4, 2e-4, 3e-4);
  p.p_max = {0.03, 0.04, 0.27};
  p.p_min = {1e-9, 1e-9, 1e-9};
  p.R = {0.03, 0.05, 0.27};
  EkfGraph e;
  build(e, p, 3, false);
  const MatX I = MatX::Identity(3, 3);
  const StepResult r = evaluate(e, p.prefix, I, kT * I, {true, false, true}, Eigen::Vector3d(0.03, 0.02, 0.27).asDiagonal());
  EXPECT_EQ(r.clamps_acting, 0);
  EXPECT_NEAR(r.L(0, 0), 0.5, 1e-15);
  EXPECT_NEAR(r.L(2, 2), 0.5, 1e-15);
  EXPECT_EQ(r.L.col(1).norm(), 0.0);
  EXPECT_NEAR(r.L(0, 2), 0.0, 1e-15);
  EXPECT_NEAR(r.P_next(0, 0), 0.015 + 4e-4 * 1e-4, 1e-15);
  EXPECT_NEAR(r.P_next(1, 1), 0.02 + 4e-4 * 2e-4, 1e-15);
  EXPECT_NEAR(r.P_next(2, 2), 0.135 + 4e-4 * 3e-4, 1e-15);
  EXPECT_NEAR(r.P_next(0, 1), 0.0, 1e-15);

  MatX P_outage = Eigen::Vector3d(0.02, 0.04, 0.27).asDiagonal();
  P_outage(0, 1) = P_outage(1, 0) = 0.01;
  const StepResult outage = evaluate(e, p.prefix, I, kT * I, {false, false, true}, P_outage);
  EXPECT_NEAR(outage.P_next(1, 1), 0.04, 1e-15);
  EXPECT_NEAR(outage.P_next(0, 1), 0.01 * std::sqrt(0.04 / (0.04 + 4e-4 * 2e-4)), 1e-15);
  EXPECT_NEAR(outage.P_next(0, 0), 0.02 + 4e-4 * 1e-4, 1e-15);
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
      EXPECT_EQ(ops["state"], n * (n + 1) / 2);
      EXPECT_EQ(e.g.state_updates().size(), static_cast<size_t>(n * (n + 1) / 2));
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
      if (name.rfind(p.prefix, 0) != 0) continue;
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
  p.p_max = {0.03, 0.02, 0.27};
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
}
