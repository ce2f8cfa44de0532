#include "codegen/step/ekf_gain_graph.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "codegen/ranges/range_analysis.hpp"
#include "codegen/step/angle_nodes.hpp"
#include "model/estimators/bias_states.hpp"

namespace mpo::ir {

// ---- The P bound rule (see the header) ------------------------------------------------

EkfGraphParams ekf_graph_params(const EstimatorConfig& config, const std::string& prefix) {
  const EkfBounds bounds = ekf_bounds(config);
  EkfGraphParams p;
  p.Q = bounds.bias_states > 0 ? bias_augmented_weights(config.ekf.Q, config.ekf.Q_bias) : VecX(config.ekf.Q);
  p.R = config.form == Form::quat ? config.ekf.R_quat : config.ekf.R_euler;
  p.p_max = bounds.p_max.front();  // one power of two for every state of M
  p.scale_steps = bounds.scale_steps;
  p.initial_variance = bounds.initial_variance;
  p.bias_states = bounds.bias_states;
  p.bias_scale = bounds.bias_scale;
  p.initial_bias_variance = bounds.initial_bias_variance;
  for (size_t i = 0; i < bounds.p_min.size(); ++i) {
    const double d = ekf_state_scale(p, static_cast<int>(i));
    p.p_min.push_back(bounds.p_min[i] / (d * d));  // M's floor: the same for every state
  }
  p.prefix = prefix;
  return p;
}

int ekf_state_count(const EkfGraphParams& p) { return static_cast<int>(p.R.size()) + p.bias_states; }

double ekf_state_scale(const EkfGraphParams& p, int i) {
  return i < static_cast<int>(p.R.size()) ? 1.0 : p.bias_scale;
}

std::string ekf_M_state_name(const std::string& prefix, int i, int j) {
  if (j < i) std::swap(i, j);
  return prefix + "M_" + std::to_string(i) + "_" + std::to_string(j);
}

std::string ekf_scale_state_name(const std::string& prefix) { return prefix + "scale"; }

Interval ekf_M_declared_range(const EkfGraphParams& p, int i, int j) {
  if (i == j) return Interval{p.p_min[static_cast<size_t>(i)] / p.p_max, 1.0};
  return Interval{-1.0, 1.0};
}

Interval ekf_scale_declared_range(const EkfGraphParams& p) {
  return Interval{1.0 / p.p_max, std::ldexp(1.0 / p.p_max, p.scale_steps)};
}

double ekf_initial_scale(const EkfGraphParams& p, bool quaternion) {
  const double attitude = p.initial_variance.maxCoeff() * (quaternion ? 0.25 : 1.0);
  const double bias = p.bias_states > 0 ? p.initial_bias_variance / (p.bias_scale * p.bias_scale) : 0.0;
  const double largest = std::max(attitude, bias);
  const Interval c = ekf_scale_declared_range(p);
  return std::clamp(std::exp2(std::floor(std::log2(1.0 / largest))), c.lo, c.hi);
}

NodeMatrix ekf_initial_covariance(Graph& g, const EkfGraphParams& p, const NodeMatrix& q0) {
  const double c0 = ekf_initial_scale(p, q0.rows == 4);
  const std::vector<double> var{c0 * p.initial_variance(0), c0 * p.initial_variance(1), c0 * p.initial_variance(2)};
  const int n = ekf_state_count(p), channels = static_cast<int>(p.R.size());
  NodeMatrix M0 = constant_matrix(g, n, n, 0.0);
  if (q0.rows == 4) {
    // G = Xi(q0) / 2 (eq. 64), the rows as in model/kinematics/quaternion_kinematics.cpp.
    const int q1 = q0(0, 0), q2 = q0(1, 0), q3 = q0(2, 0), q4 = q0(3, 0);
    const int half = g.constant(0.5);
    NodeMatrix G = constant_matrix(g, 4, 3, 0.0);
    const int xi[4][3] = {{g.neg(q2), g.neg(q3), g.neg(q4)}, {q1, g.neg(q4), q3}, {q4, q1, g.neg(q2)}, {g.neg(q3), q2, q1}};
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 3; ++c) G(r, c) = g.mul(half, xi[r][c]);
    set_block(M0, 0, 0, multiply(g, scale_columns(g, G, var), transpose(G)));
  } else {
    for (int i = 0; i < 3; ++i) M0(i, i) = g.constant(var[static_cast<size_t>(i)]);
  }
  for (int i = channels; i < n; ++i) M0(i, i) = g.constant(c0 * p.initial_bias_variance / (p.bias_scale * p.bias_scale));
  for (int i = 0; i < M0.rows; ++i)
    for (int j = i; j < M0.cols; ++j) M0(i, j) = M0(j, i) = g.clamp(M0(i, j), ekf_M_declared_range(p, i, j));
  return M0;
}

namespace {

// Relative slack for bounds that are exact in real arithmetic: the fixed-point words
// round, so a value at its bound may land a few LSBs beyond it (an LSB is ~2^-30 of the
// range, far below 1e-6 of it).
constexpr double kSlack = 1e-6;
double with_slack(double bound) { return bound * (1.0 + kSlack); }

size_t at(int i) { return static_cast<size_t>(i); }

// The range of an entry of any symmetric X with 0 <= X <= M (the posterior, the Joseph
// terms): X_ii in [0, 1], |X_ij| <= sqrt(X_ii X_jj) <= 1.
Interval below_prior_range(int i, int j) {
  return i == j ? Interval{-kSlack, with_slack(1.0)} : Interval{-with_slack(1.0), with_slack(1.0)};
}

void validate(const EkfGraphParams& p, const NodeMatrix& F_d, const NodeMatrix& G_d, const std::vector<int>& active) {
  const int n = ekf_state_count(p);
  const auto fail = [](const std::string& what) { throw std::invalid_argument("ekf_gain_graph: " + what); };
  if (F_d.rows != n || F_d.cols != n || G_d.rows != n || G_d.cols != static_cast<int>(p.Q.size()))
    fail("F_d must be n x n and G_d n x w (n = channels + bias states, w = Q's size)");
  if (active.size() != p.R.size()) fail("one active flag per channel (H = [I 0])");
  if (static_cast<int>(p.p_min.size()) != n) fail("p_min needs one value per state");
  int d_exponent = 0;
  if (p.bias_states > 0 && std::frexp(p.bias_scale, &d_exponent) != 0.5) fail("bias_scale must be a power of two");
  int exponent = 0;
  if (!(std::isfinite(p.p_max) && p.p_max > 0.0 && std::frexp(p.p_max, &exponent) == 0.5))
    fail("p_max must be a positive power of two");
  if (p.scale_steps < 0 || p.scale_steps > 40) fail("scale_steps must be in [0, 40]");
  for (const double r : p.R)
    if (!(r > 0.0)) fail("measurement noise R must be positive");
  for (const double floor : p.p_min)
    if (!(floor > 0.0 && floor < p.p_max)) fail("P bounds need 0 < p_min < p_max");
}

// One step's view of P = M / c: M from its upper-triangle states (mirrored), c, and the
// measurement noise in M's units, R_j c (its least value R_j / p_max at the smallest scale).
struct ScaledCovariance {
  NodeMatrix M;
  int scale = -1;
  std::vector<int> R;
  std::vector<double> R_low;
};

ScaledCovariance read_covariance(Graph& g, const EkfGraphParams& p, int n) {
  ScaledCovariance cov{constant_matrix(g, n, n, 0.0), g.state(ekf_scale_state_name(p.prefix), ekf_scale_declared_range(p)),
                       {}, {}};
  for (int i = 0; i < n; ++i)
    for (int j = i; j < n; ++j)
      cov.M(i, j) = cov.M(j, i) = g.state(ekf_M_state_name(p.prefix, i, j), ekf_M_declared_range(p, i, j));
  for (size_t j = 0; j < p.R.size(); ++j) {
    cov.R.push_back(g.mul(g.constant(p.R[j]), cov.scale));
    cov.R_low.push_back(p.R[j] / p.p_max);
  }
  return cov;
}

int both(Graph& g, int a, int b) { return a == b ? a : g.logical_and(a, b); }

// S' = H_a M H_a^T + D, D = diag(R_j c active, 1 skipped): a skipped channel's row and
// column are the identity's, so S' >= min(1, min R_low) I and (S'^-1)'s block for it is 1.
NodeMatrix innovation_covariance(Graph& g, const ScaledCovariance& cov, const std::vector<int>& active) {
  const int m = static_cast<int>(active.size());
  NodeMatrix S = constant_matrix(g, m, m, 0.0);
  for (int i = 0; i < m; ++i) {
    S(i, i) = g.select(active[at(i)], g.add(cov.M(i, i), cov.R[at(i)]), g.constant(1.0));
    for (int j = i + 1; j < m; ++j)
      S(i, j) = S(j, i) = g.select(both(g, active[at(i)], active[at(j)]), cov.M(i, j), g.constant(0.0));
  }
  return S;
}

// Lower-triangular Cholesky factor of S'. Interval arithmetic cannot see the structure, so
// each entry is clamped to what the theorem gives (never acting in exact arithmetic):
// pivots d_j >= lambda_min(S') >= s_min (guarded at s_min / 2 against rounding) and
// d_j <= S'_jj; row i of L has squared norm S'_ii, so |L_ij| <= sqrt(S'_ii).
// The reciprocals 1 / L_jj are kept (returned) so that the factor and both substitutions
// cost n divisions, not (5 n^2 - n) / 2 (division is a library call on the C28x).
struct Factor {
  NodeMatrix L;
  std::vector<int> inverse_pivot;  // 1 / L_jj
};

Factor cholesky(Graph& g, const NodeMatrix& S, double s_min) {
  const int n = S.rows;
  const std::vector<NodeRange> ranges = current_intervals(g);
  std::vector<double> diag_hi(at(n));
  for (int j = 0; j < n; ++j) diag_hi[at(j)] = ranges[at(S(j, j))].range.hi;
  Factor f{constant_matrix(g, n, n, 0.0), std::vector<int>(at(n))};
  NodeMatrix& L = f.L;
  for (int j = 0; j < n; ++j) {
    Products squares;
    for (int k = 0; k < j; ++k) squares.emplace_back(L(j, k), L(j, k));
    const int d = minus_products(g, S(j, j), squares);
    L(j, j) = g.sqrt(g.clamp(d, Interval{0.5 * s_min, with_slack(diag_hi[at(j)])}));
    f.inverse_pivot[at(j)] = g.div(g.constant(1.0), L(j, j));
    for (int i = j + 1; i < n; ++i) {
      Products products;
      for (int k = 0; k < j; ++k) products.emplace_back(L(i, k), L(j, k));
      const int s = minus_products(g, S(i, j), products);
      const double bound = with_slack(std::sqrt(diag_hi[at(i)]));
      L(i, j) = g.clamp(g.mul(s, f.inverse_pivot[at(j)]), Interval{-bound, bound});
    }
  }
  return f;
}

// K = M H_a^T S'^-1 (= P H_a^T (H_a P H_a^T + R)^-1: the scale cancels), solved as
// K^T = L^-T (L^-1 B) with B = H_a M (row j zero when skipped). Bounds, for Y = L^-1 B:
// ||Y e_c||^2 = e_c^T M H^T S'^-1 H M e_c <= M_cc <= 1 (the posterior is PSD), so
// |Y_jc| <= 1. For K: by Cauchy-Schwarz in M's inner product,
// K_cj^2 <= M_cc e_j^T S'^-1 (S' - D) S'^-1 e_j <= M_cc / (4 D_jj), since X - X^2 <= I/4 for
// X = D^(1/2) S'^-1 D^(1/2) in (0, I]; an active channel has D_jj = R_j c >= R_low_j (a
// skipped one gives K_cj = 0 exactly), so |K_cj| <= sqrt(1 / R_low_j) / 2. When
// row c and column j share their flag node (the diagonal; every entry of the quaternion,
// whose channels share one flag) both are active or K_cj = 0, and on the active set
// K_aa = R^(1/2) X R^(-1/2) with X = A (A + I)^-1, A = R^(-1/2) P_aa R^(-1/2), 0 <= X < I,
// so |K_cj| <= sqrt(X_cc X_jj r_c / r_j) < sqrt(r_c / r_j) as well. A bias row c (not
// measured) has only the first bound, which needs nothing but M_cc <= 1.
double gain_bound(const EkfGraphParams& p, const ScaledCovariance& cov, const std::vector<int>& active, int c, int j) {
  const double bound = 0.5 * std::sqrt(1.0 / cov.R_low[at(j)]);
  const bool measured = c < static_cast<int>(active.size());
  return measured && active[at(c)] == active[at(j)] ? std::min(bound, std::sqrt(p.R[at(c)] / p.R[at(j)])) : bound;
}

NodeMatrix kalman_gain(Graph& g, const EkfGraphParams& p, const Factor& f, const ScaledCovariance& cov,
                       const std::vector<int>& active) {
  const int n = cov.M.rows, m = static_cast<int>(active.size());
  const NodeMatrix& L = f.L;
  NodeMatrix B = constant_matrix(g, m, n, 0.0);
  for (int j = 0; j < m; ++j)
    for (int c = 0; c < n; ++c) B(j, c) = g.select(active[at(j)], cov.M(j, c), g.constant(0.0));
  NodeMatrix Y = B;
  const double y_bound = with_slack(1.0);
  for (int c = 0; c < n; ++c)
    for (int j = 0; j < m; ++j) {
      Products products;
      for (int k = 0; k < j; ++k) products.emplace_back(L(j, k), Y(k, c));
      const int s = minus_products(g, B(j, c), products);
      Y(j, c) = g.clamp(g.mul(s, f.inverse_pivot[at(j)]), Interval{-y_bound, y_bound});
    }
  NodeMatrix K = constant_matrix(g, n, m, 0.0);  // K(c, j) = X(j, c)
  for (int c = 0; c < n; ++c)
    for (int j = m - 1; j >= 0; --j) {
      Products products;
      for (int k = j + 1; k < m; ++k) products.emplace_back(L(k, j), K(c, k));
      const int s = minus_products(g, Y(j, c), products);
      const double bound = with_slack(gain_bound(p, cov, active, c, j));
      K(c, j) = g.clamp(g.mul(s, f.inverse_pivot[at(j)]), Interval{-bound, bound});
    }
  return K;
}

// (A B^T)_ij for i <= j of two n x m node matrices.
int row_dot(Graph& g, const NodeMatrix& A, int i, const NodeMatrix& B, int j) {
  Products products;
  for (int k = 0; k < A.cols; ++k) products.emplace_back(A(i, k), B(j, k));
  return sum_of_products(g, products);
}

// Joseph form M+ = (I - K H_a) M (I - K H_a)^T + K (R c) K^T, with K H_a = [K 0] (K's
// skipped columns are zero; H = [I 0]). For the optimal K, (I - K)M = M - M H^T S'^-1 H M is the posterior,
// symmetric with 0 <= M+ <= M; (I - K) M (I - K)^T = M+ - K R c K^T and K R c K^T are both
// in [0, M+]: every factor is clamped to the range of a matrix between 0 and M. A is kept
// whole so the Joseph form stays symmetric PSD for a rounded K.
NodeMatrix joseph_update(Graph& g, const ScaledCovariance& cov, const NodeMatrix& K) {
  const int n = cov.M.rows;
  NodeMatrix KH = constant_matrix(g, n, n, 0.0);
  set_block(KH, 0, 0, K);
  const NodeMatrix I_K = subtract(g, identity_matrix(g, n), KH);
  NodeMatrix A = multiply(g, I_K, cov.M);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) A(i, j) = g.clamp(A(i, j), below_prior_range(i, j));
  // K R c = M+ H_a^T for the optimal K (S'^-1 R c = I - S'^-1 H M H^T on the active block),
  // so |(K R c)_ij| <= sqrt(M+_ii M+_jj) <= 1, while the intervals of K and R c (R c spans
  // the scale's 2^scale_steps) would give each product a word 15 bits coarser than its
  // value: one product rounded once into the theorem's range.
  NodeMatrix KR = K;
  const Interval unit{-with_slack(1.0), with_slack(1.0)};
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < K.cols; ++j) KR(i, j) = g.dot({DotTerm{K(i, j), cov.R[at(j)], false}}, unit);
  NodeMatrix M_plus = constant_matrix(g, n, n, 0.0);
  for (int i = 0; i < n; ++i)
    for (int j = i; j < n; ++j) {
      const Interval range = below_prior_range(i, j);
      const int joseph = g.clamp(row_dot(g, A, i, I_K, j), range);
      const int noise = g.clamp(row_dot(g, KR, i, K, j), range);
      M_plus(i, j) = M_plus(j, i) = g.clamp(g.add(joseph, noise), range);
    }
  return M_plus;
}

// The terms of M-_ij = (F_d M+ F_d^T + c W W^T)_ij with F_d = I + E, as products of a row-i
// factor and a row-j factor: M+_ij * 1, E_ik M+_jk, M+_ik E_jk, (E M+)_ik E_jk,
// (c W)_ik W_jk. E M+ + M+ E^T are exact products in the accumulator; only the second-order
// term goes through a rounded E M+, so the width of F_d's interval (the Euler F_d near the
// pitch limit spans a thousand times P's range) costs no bits of M.
struct PredictionFactors {
  NodeMatrix M, E, EM, cW;       // row-i (left) factors, row i scaled by u_i
  NodeMatrix M_right, E_right, W;  // row-j (right) factors, row j scaled by s_j
  std::vector<int> s;            // the right scale of each row (the constant 1 when unscaled)
};

std::vector<DotTerm> prediction_terms(const PredictionFactors& f, int i, int j) {
  std::vector<DotTerm> terms{DotTerm{f.M(i, j), f.s[at(j)], false}};
  for (int k = 0; k < f.M.cols; ++k) {
    terms.push_back(DotTerm{f.E(i, k), f.M_right(j, k), false});
    terms.push_back(DotTerm{f.M(i, k), f.E_right(j, k), false});
    terms.push_back(DotTerm{f.EM(i, k), f.E_right(j, k), false});
  }
  for (int k = 0; k < f.W.cols; ++k) terms.push_back(DotTerm{f.cW(i, k), f.W(j, k), false});
  return terms;
}

int any_of(Graph& g, const std::vector<int>& flags) {
  int any = flags.front();
  for (size_t k = 1; k < flags.size(); ++k) any = g.logical_or(any, flags[k]);
  return any;
}

// The power of two f that moves M- = F_d M+ F_d^T + c W W^T (its diagonal `predicted`, in
// words wide enough for their whole intervals) back into (1/4, 1] with the new scale f c:
// f = 2 when every diagonal entry is below 1/4 and c has room above; f = 2^-j for the
// largest j with some entry above 2^(j-1) and c >= 2^j / p_max. When c reaches 1 / p_max
// first, the entries still above 1 are P's above p_max, held there by the caller.
int renormalization(Graph& g, const EkfGraphParams& p, const std::vector<int>& predicted, int scale) {
  const Interval c = ekf_scale_declared_range(p);
  double hi = 0.0;
  std::vector<int> small;
  for (const int d : predicted) {
    hi = std::max(hi, current_intervals(g)[at(d)].range.hi);
    small.push_back(g.less(d, g.constant(0.25)));
  }
  int all_small = small.front();
  for (size_t k = 1; k < small.size(); ++k) all_small = g.logical_and(all_small, small[k]);
  int f = g.select(g.logical_and(all_small, g.less(scale, g.constant(c.hi))), g.constant(2.0), g.constant(1.0));
  const int steps = hi > 1.0 ? std::min(p.scale_steps, static_cast<int>(std::ceil(std::log2(hi)))) : 0;
  for (int j = 1; j <= steps; ++j) {
    std::vector<int> over;
    for (const int d : predicted) over.push_back(g.less(g.constant(std::ldexp(1.0, j - 1)), d));
    const int room = g.logical_not(g.less(scale, g.constant(std::ldexp(c.lo, j))));
    f = g.select(g.logical_and(any_of(g, over), room), g.constant(std::ldexp(1.0, -j)), f);
  }
  return f;
}

// M- renormalized by f, and held within M's declared range the way that keeps it positive
// semi-definite (the same rule as the reference, model/estimators/ekf_gain.cpp): where
// q_i = f M-_ii still exceeds 1 (only at the smallest scale, i.e. P-_ii > p_max), row and
// column i are scaled by s_i = sqrt(1 / q_i) (a congruence S M- S, so the diagonal lands on 1
// and the matrix stays PSD; an entry-wise clamp would not, and the gain's theorem bounds
// would then fail). The left factors carry u_i = f s_i, the right ones s_j; in normal
// operation s_i is exactly 1 and f a power of two, so every scaled factor is exact. Each
// entry is then one saturating dot into the declared range: the diagonal's rounding at 1
// acts there and counts (DESIGN.md 5.4); its floor p_min c is an uncounted limit (below).
// F_d and W are M's: D^-1 F D and D^-1 G Q^(1/2) (see the header).
void predict_and_store(Graph& g, const EkfGraphParams& p, const NodeMatrix& F_d, const NodeMatrix& W,
                       const NodeMatrix& M_plus, int scale) {
  const int n = F_d.rows;
  NodeMatrix E = F_d;
  for (int i = 0; i < n; ++i) E(i, i) = g.sub(F_d(i, i), g.constant(1.0));
  const NodeMatrix cW = scale_rows(g, std::vector<int>(at(n), scale), W);
  const std::vector<int> ones(at(n), g.constant(1.0));
  const PredictionFactors plain{M_plus, E, multiply(g, E, M_plus), cW, M_plus, E, W, ones};
  std::vector<int> predicted;
  for (int i = 0; i < n; ++i) predicted.push_back(g.dot(prediction_terms(plain, i, i)));
  const int f = renormalization(g, p, predicted, scale);
  const int next_scale = g.clamp(g.mul(scale, f), ekf_scale_declared_range(p));
  g.state_update(ekf_scale_state_name(p.prefix), next_scale);
  std::vector<int> s(at(n)), u(at(n));
  for (int i = 0; i < n; ++i) {
    const int q = g.mul(f, predicted[at(i)]);
    const double hi = std::max(1.0, current_intervals(g)[at(q)].range.hi);
    const int over = g.less(g.constant(1.0), q);
    s[at(i)] = g.select(over, g.sqrt(g.div(g.constant(1.0), limit_node(g, q, 1.0, hi))), g.constant(1.0));
    u[at(i)] = g.mul(f, s[at(i)]);
  }
  const PredictionFactors scaled{scale_rows(g, u, M_plus), scale_rows(g, u, E), scale_rows(g, u, plain.EM),
                                 scale_rows(g, u, cW),     scale_rows(g, s, M_plus), scale_rows(g, s, E),
                                 scale_rows(g, s, W),      s};
  for (int i = 0; i < n; ++i)
    for (int j = i; j < n; ++j) {
      if (i != j) {
        g.state_update(ekf_M_state_name(p.prefix, i, j), g.dot(prediction_terms(scaled, i, j), ekf_M_declared_range(p, i, j)));
        continue;
      }
      // The diagonal saturates (and counts) at 1; the floor p_min c is the algorithm's, as in
      // the reference (P_ii >= p_min), and uncounted: the quaternion P is G Sigma G^T of rank
      // 3, so the variance of the component along q (q1 near 1: P_11 near 0) reaches it in
      // normal operation. Below the floor, the saturating dot's own lower end (-1, the same
      // word format) never acts.
      const int upper = g.dot(prediction_terms(scaled, i, i), Interval{-1.0, 1.0});
      const int floor = g.mul(g.constant(p.p_min[at(i)]), next_scale);
      g.state_update(ekf_M_state_name(p.prefix, i, i), g.select(g.less(upper, floor), floor, upper));
    }
}

// diag(row) A diag(column) for scales that are powers of two (each product exact; entries
// whose factor is 1 are left as they are): F' = D^-1 F D, W' = D^-1 W, L_o = D (F' K').
template <typename RowScale, typename ColumnScale>
NodeMatrix rescaled(Graph& g, const NodeMatrix& a, RowScale row, ColumnScale column) {
  NodeMatrix r = a;
  for (int i = 0; i < a.rows; ++i)
    for (int j = 0; j < a.cols; ++j) {
      const double factor = row(i) * column(j);
      if (factor != 1.0) r(i, j) = g.mul(g.constant(factor), a(i, j));
    }
  return r;
}

}  // namespace

EkfGainNodes ekf_gain_graph(Graph& g, const EkfGraphParams& p, const NodeMatrix& F_d, const NodeMatrix& G_d,
                            const std::vector<int>& active) {
  validate(p, F_d, G_d, active);
  const int n = F_d.rows;
  const ScaledCovariance cov = read_covariance(g, p, n);
  const double s_min = std::min(1.0, *std::min_element(cov.R_low.begin(), cov.R_low.end()));
  const Factor factor = cholesky(g, innovation_covariance(g, cov, active), s_min);
  const NodeMatrix K = kalman_gain(g, p, factor, cov, active);  // K' = D^-1 K
  std::vector<double> root_Q;
  for (int k = 0; k < p.Q.size(); ++k) root_Q.push_back(std::sqrt(p.Q(k)));
  const auto d = [&p](int i) { return ekf_state_scale(p, i); };
  const auto inverse_d = [&p](int i) { return 1.0 / ekf_state_scale(p, i); };
  const auto one = [](int) { return 1.0; };
  const NodeMatrix F_M = rescaled(g, F_d, inverse_d, d);
  const NodeMatrix W_M = rescaled(g, scale_columns(g, G_d, root_Q), inverse_d, one);
  predict_and_store(g, p, F_M, W_M, joseph_update(g, cov, K), cov.scale);
  return EkfGainNodes{rescaled(g, multiply(g, F_M, K), d, one)};  // L_o = F K = D F' K'
}

}  // namespace mpo::ir
