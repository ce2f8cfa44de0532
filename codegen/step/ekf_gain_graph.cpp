#include "codegen/step/ekf_gain_graph.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "codegen/ranges/range_analysis.hpp"
#include "codegen/step/angle_nodes.hpp"

namespace mpo::ir {

// ---- The P bound rule (see the header) ------------------------------------------------

EkfGraphParams ekf_graph_params(const EstimatorConfig& config, const std::string& prefix) {
  const EkfBounds bounds = ekf_bounds(config);
  EkfGraphParams p;
  p.Q = config.ekf.Q;
  p.R = config.form == Form::quat ? config.ekf.R_quat : config.ekf.R_euler;
  p.p_min = bounds.p_min;
  p.p_max = bounds.p_max;
  p.initial_variance = bounds.initial_variance;
  p.prefix = prefix;
  return p;
}

std::string ekf_P_state_name(const std::string& prefix, int i, int j) {
  if (j < i) std::swap(i, j);
  return prefix + "P_" + std::to_string(i) + "_" + std::to_string(j);
}

Interval ekf_P_declared_range(const EkfGraphParams& p, int i, int j) {
  const auto at = [](int k) { return static_cast<size_t>(k); };
  if (i == j) return Interval{p.p_min[at(i)], p.p_max[at(i)]};
  const double b = std::sqrt(p.p_max[at(i)] * p.p_max[at(j)]);
  return Interval{-b, b};
}

NodeMatrix ekf_initial_covariance(Graph& g, const EkfGraphParams& p, const NodeMatrix& q0) {
  const std::vector<double> var{p.initial_variance(0), p.initial_variance(1), p.initial_variance(2)};
  NodeMatrix P0;
  if (q0.rows == 4) {
    // G = Xi(q0) / 2 (eq. 64), the rows as in model/kinematics/quaternion_kinematics.cpp.
    const int q1 = q0(0, 0), q2 = q0(1, 0), q3 = q0(2, 0), q4 = q0(3, 0);
    const int half = g.constant(0.5);
    NodeMatrix G = constant_matrix(g, 4, 3, 0.0);
    const int xi[4][3] = {{g.neg(q2), g.neg(q3), g.neg(q4)}, {q1, g.neg(q4), q3}, {q4, q1, g.neg(q2)}, {g.neg(q3), q2, q1}};
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 3; ++c) G(r, c) = g.mul(half, xi[r][c]);
    P0 = multiply(g, scale_columns(g, G, var), transpose(G));
  } else {
    P0 = constant_matrix(g, 3, 3, 0.0);
    for (int i = 0; i < 3; ++i) P0(i, i) = g.constant(var[static_cast<size_t>(i)]);
  }
  for (int i = 0; i < P0.rows; ++i)
    for (int j = i; j < P0.cols; ++j) P0(i, j) = P0(j, i) = g.clamp(P0(i, j), ekf_P_declared_range(p, i, j));
  return P0;
}

namespace {

// Relative slack for bounds that are exact in real arithmetic: the fixed-point words
// round, so a value at its bound may land a few LSBs beyond it (an LSB is ~2^-30 of the
// range, far below 1e-6 of it).
constexpr double kSlack = 1e-6;
double with_slack(double bound) { return bound * (1.0 + kSlack); }

size_t at(int i) { return static_cast<size_t>(i); }

Interval declared_range(const EkfGraphParams& p, int i, int j) { return ekf_P_declared_range(p, i, j); }

// The range of an entry of any symmetric M with 0 <= M <= P (the posterior, the Joseph
// terms): M_ii in [0, p_max_i], |M_ij| <= sqrt(M_ii M_jj) <= sqrt(p_max_i p_max_j).
Interval below_prior_range(const EkfGraphParams& p, int i, int j) {
  const double b = std::sqrt(p.p_max[at(i)] * p.p_max[at(j)]);
  return i == j ? Interval{-kSlack * b, with_slack(b)} : Interval{-with_slack(b), with_slack(b)};
}

void validate(const EkfGraphParams& p, const NodeMatrix& F_d, const NodeMatrix& G_d, const std::vector<int>& active) {
  const int n = F_d.rows;
  const auto fail = [](const std::string& what) { throw std::invalid_argument("ekf_gain_graph: " + what); };
  if (F_d.cols != n || G_d.rows != n || G_d.cols != 3) fail("F_d must be n x n and G_d n x 3");
  if (static_cast<int>(active.size()) != n) fail("one active flag per channel (H = I, p = n)");
  if (static_cast<int>(p.R.size()) != n || static_cast<int>(p.p_min.size()) != n || static_cast<int>(p.p_max.size()) != n)
    fail("R, p_min and p_max need one value per channel");
  for (int j = 0; j < n; ++j) {
    if (!(p.R[at(j)] > 0.0)) fail("measurement noise R must be positive");
    if (!(p.p_min[at(j)] > 0.0 && p.p_min[at(j)] < p.p_max[at(j)] && std::isfinite(p.p_max[at(j)])))
      fail("P bounds need 0 < p_min < p_max");
  }
}

// P from its upper-triangle states, mirrored.
NodeMatrix read_P(Graph& g, const EkfGraphParams& p, int n) {
  NodeMatrix P = constant_matrix(g, n, n, 0.0);
  for (int i = 0; i < n; ++i)
    for (int j = i; j < n; ++j) P(i, j) = P(j, i) = g.state(ekf_P_state_name(p.prefix, i, j), declared_range(p, i, j));
  return P;
}

int both(Graph& g, int a, int b) { return a == b ? a : g.logical_and(a, b); }

// S' = H_a P H_a^T + D, D = diag(r_j active, 1 skipped): a skipped channel's row and column
// are the identity's, so S' >= min(1, min r) I and (S'^-1)'s block for it is 1.
NodeMatrix innovation_covariance(Graph& g, const EkfGraphParams& p, const NodeMatrix& P, const std::vector<int>& active) {
  const int n = P.rows;
  NodeMatrix S = constant_matrix(g, n, n, 0.0);
  for (int i = 0; i < n; ++i) {
    S(i, i) = g.select(active[at(i)], g.add(P(i, i), g.constant(p.R[at(i)])), g.constant(1.0));
    for (int j = i + 1; j < n; ++j) S(i, j) = S(j, i) = g.select(both(g, active[at(i)], active[at(j)]), P(i, j), g.constant(0.0));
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

// K = P H_a^T S'^-1, solved as K^T = L^-T (L^-1 B) with B = H_a P (row j zero when skipped).
// Bounds, for Y = L^-1 B: ||Y e_c||^2 = e_c^T P H^T S'^-1 H P e_c <= P_cc (the posterior is
// PSD), so |Y_jc| <= sqrt(p_max_c). For K: by Cauchy-Schwarz in P's inner product,
// K_cj^2 <= P_cc e_j^T S'^-1 (S' - D) S'^-1 e_j <= P_cc / (4 D_jj), since X - X^2 <= I/4 for
// X = D^(1/2) S'^-1 D^(1/2) in (0, I]; so |K_cj| <= sqrt(p_max_c / min(r_j, 1)) / 2. When
// row c and column j share their flag node (the diagonal; every entry of the quaternion,
// whose channels share one flag) both are active or K_cj = 0, and on the active set
// K_aa = R^(1/2) M R^(-1/2) with M = A (A + I)^-1, A = R^(-1/2) P_aa R^(-1/2), 0 <= M < I,
// so |K_cj| <= sqrt(M_cc M_jj r_c / r_j) < sqrt(r_c / r_j) as well.
double gain_bound(const EkfGraphParams& p, const std::vector<int>& active, int c, int j) {
  const double bound = 0.5 * std::sqrt(p.p_max[at(c)] / std::min(p.R[at(j)], 1.0));
  return active[at(c)] == active[at(j)] ? std::min(bound, std::sqrt(p.R[at(c)] / p.R[at(j)])) : bound;
}

NodeMatrix kalman_gain(Graph& g, const EkfGraphParams& p, const Factor& f, const NodeMatrix& P,
                       const std::vector<int>& active) {
  const int n = P.rows;
  const NodeMatrix& L = f.L;
  NodeMatrix B = constant_matrix(g, n, n, 0.0);
  for (int j = 0; j < n; ++j)
    for (int c = 0; c < n; ++c) B(j, c) = g.select(active[at(j)], P(j, c), g.constant(0.0));
  NodeMatrix Y = B;
  for (int c = 0; c < n; ++c) {
    const double bound = with_slack(std::sqrt(p.p_max[at(c)]));
    for (int j = 0; j < n; ++j) {
      Products products;
      for (int k = 0; k < j; ++k) products.emplace_back(L(j, k), Y(k, c));
      const int s = minus_products(g, B(j, c), products);
      Y(j, c) = g.clamp(g.mul(s, f.inverse_pivot[at(j)]), Interval{-bound, bound});
    }
  }
  NodeMatrix K = constant_matrix(g, n, n, 0.0);  // K(c, j) = X(j, c)
  for (int c = 0; c < n; ++c)
    for (int j = n - 1; j >= 0; --j) {
      Products products;
      for (int k = j + 1; k < n; ++k) products.emplace_back(L(k, j), K(c, k));
      const int s = minus_products(g, Y(j, c), products);
      const double bound = with_slack(gain_bound(p, active, c, j));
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

// Joseph form P+ = (I - K H_a) P (I - K H_a)^T + K R K^T, with K H_a = K (K's skipped
// columns are zero). For the optimal K, (I - K)P = P - P H^T S'^-1 H P is the posterior,
// symmetric with 0 <= P+ <= P; (I - K) P (I - K)^T = P+ - K R K^T and K R K^T are both in
// [0, P+]: every factor is clamped to the range of a matrix between 0 and P. A is kept
// whole so the Joseph form stays symmetric PSD for a rounded K.
NodeMatrix joseph_update(Graph& g, const EkfGraphParams& p, const NodeMatrix& P, const NodeMatrix& K) {
  const int n = P.rows;
  const NodeMatrix I_K = subtract(g, identity_matrix(g, n), K);
  NodeMatrix A = multiply(g, I_K, P);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) A(i, j) = g.clamp(A(i, j), below_prior_range(p, i, j));
  const NodeMatrix KR = scale_columns(g, K, p.R);
  NodeMatrix P_plus = constant_matrix(g, n, n, 0.0);
  for (int i = 0; i < n; ++i)
    for (int j = i; j < n; ++j) {
      const Interval range = below_prior_range(p, i, j);
      const int joseph = g.clamp(row_dot(g, A, i, I_K, j), range);
      const int noise = g.clamp(row_dot(g, KR, i, K, j), range);
      P_plus(i, j) = P_plus(j, i) = g.clamp(g.add(joseph, noise), range);
    }
  return P_plus;
}

// The terms of P-_ij = (F_d P+ F_d^T + W W^T)_ij with F_d = I + E, as products of a row-i
// factor and a row-j factor: P+_ij * 1, E_ik P+_jk, P+_ik E_jk, (E P+)_ik E_jk, W_ik W_jk.
// E P+ + P+ E^T are exact products in the accumulator; only the second-order term goes
// through a rounded E P+, so the width of F_d's interval (the Euler F_d near the pitch limit
// spans a thousand times P's range) costs no bits of P.
struct PredictionFactors {
  NodeMatrix P, E, EP, W;  // each row i optionally scaled by s_i
  std::vector<int> s;      // the scale of each row (the constant 1 when unscaled)
};

std::vector<DotTerm> prediction_terms(const PredictionFactors& f, int i, int j) {
  std::vector<DotTerm> terms{DotTerm{f.P(i, j), f.s[at(j)], false}};
  for (int k = 0; k < f.P.cols; ++k) {
    terms.push_back(DotTerm{f.E(i, k), f.P(j, k), false});
    terms.push_back(DotTerm{f.P(i, k), f.E(j, k), false});
    terms.push_back(DotTerm{f.EP(i, k), f.E(j, k), false});
  }
  for (int k = 0; k < f.W.cols; ++k) terms.push_back(DotTerm{f.W(i, k), f.W(j, k), false});
  return terms;
}

NodeMatrix scaled_rows(Graph& g, const NodeMatrix& m, const std::vector<int>& s) {
  NodeMatrix r = m;
  for (int i = 0; i < m.rows; ++i)
    for (int k = 0; k < m.cols; ++k) r(i, k) = g.mul(s[at(i)], m(i, k));
  return r;
}

// P- = F_d P+ F_d^T + W W^T held within P's declared range the way that keeps it positive
// semi-definite (the same rule as the reference, model/estimators/ekf_gain.cpp): where the
// predicted P-_ii exceeds p_max_i, row and column i are scaled by s_i = sqrt(p_max_i / P-_ii)
// (a congruence S P- S, so the diagonal lands on p_max and the matrix stays PSD; an
// entry-wise clamp would not, and the gain's theorem bounds would then fail). In normal
// operation s_i is exactly 1 and every scaled factor equals its unscaled word. Each entry is
// then one saturating dot into the declared range: the diagonal's rounding at p_max acts
// there and counts (DESIGN.md 5.4); its floor p_min is an uncounted limit (see below).
void predict_and_store(Graph& g, const EkfGraphParams& p, const NodeMatrix& F_d, const NodeMatrix& G_d,
                       const NodeMatrix& P_plus) {
  const int n = F_d.rows;
  NodeMatrix E = F_d;
  for (int i = 0; i < n; ++i) E(i, i) = g.sub(F_d(i, i), g.constant(1.0));
  const NodeMatrix W = scale_columns(g, G_d, {std::sqrt(p.Q(0)), std::sqrt(p.Q(1)), std::sqrt(p.Q(2))});
  const PredictionFactors plain{P_plus, E, multiply(g, E, P_plus), W, std::vector<int>(at(n), g.constant(1.0))};
  std::vector<int> s(at(n));
  for (int i = 0; i < n; ++i) {
    // The unsaturated predicted variance, in a word wide enough for its whole interval: it
    // only decides whether and how much to scale.
    const int predicted = g.dot(prediction_terms(plain, i, i));
    const double hi = std::max(p.p_max[at(i)], current_intervals(g)[at(predicted)].range.hi);
    const int over = g.less(g.constant(p.p_max[at(i)]), predicted);
    const int ratio = g.div(g.constant(p.p_max[at(i)]), limit_node(g, predicted, p.p_max[at(i)], hi));
    s[at(i)] = g.select(over, g.sqrt(ratio), g.constant(1.0));
  }
  const PredictionFactors scaled{scaled_rows(g, P_plus, s), scaled_rows(g, E, s), scaled_rows(g, plain.EP, s),
                                 scaled_rows(g, W, s), s};
  for (int i = 0; i < n; ++i)
    for (int j = i; j < n; ++j) {
      if (i != j) {
        g.state_update(ekf_P_state_name(p.prefix, i, j), g.dot(prediction_terms(scaled, i, j), declared_range(p, i, j)));
        continue;
      }
      // The diagonal saturates (and counts) at p_max; the floor p_min is the algorithm's, as
      // in the reference, and uncounted: the quaternion P is G Sigma G^T of rank 3, so the
      // variance of the component along q (q1 near 1: P_11 near 0) reaches it in normal
      // operation. Below the floor, the saturating dot's own lower end (-p_max, the same
      // word format) never acts.
      const double p_max = p.p_max[at(i)];
      const int upper = g.dot(prediction_terms(scaled, i, i), Interval{-p_max, p_max});
      g.state_update(ekf_P_state_name(p.prefix, i, i), limit_node(g, upper, p.p_min[at(i)], p_max));
    }
}

}  // namespace

EkfGainNodes ekf_gain_graph(Graph& g, const EkfGraphParams& p, const NodeMatrix& F_d, const NodeMatrix& G_d,
                            const std::vector<int>& active) {
  validate(p, F_d, G_d, active);
  const int n = F_d.rows;
  const NodeMatrix P = read_P(g, p, n);
  const double s_min = std::min(1.0, *std::min_element(p.R.begin(), p.R.end()));
  const Factor factor = cholesky(g, innovation_covariance(g, p, P, active), s_min);
  const NodeMatrix K = kalman_gain(g, p, factor, P, active);
  predict_and_store(g, p, F_d, G_d, joseph_update(g, p, P, K));
  return EkfGainNodes{multiply(g, F_d, K)};
}

}  // namespace mpo::ir
