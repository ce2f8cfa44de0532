#include "codegen/step/mpo_gain_graph.hpp"

#include <algorithm>
#include <cmath>

#include "codegen/ranges/range_analysis.hpp"

namespace mpo::ir {

namespace {

// Boxes of the grid over which rhs and M are bounded (subdivided_intervals): 8 cuts of
// each of the 5 states and rates of the Euler form, 4 of the 7 of the quaternion form.
constexpr int kSubdivisionBoxes = 32768;

// Slack for bounds that are exact in real arithmetic: the fixed-point words round, so a
// value at its bound may land a few LSBs beyond it.
double with_slack(double bound) { return bound * (1.0 + 1e-6) + 1e-9; }
Interval widened(const Interval& x) {
  return Interval{x.lo - (std::abs(x.lo) * 1e-6 + 1e-9), x.hi + (std::abs(x.hi) * 1e-6 + 1e-9)};
}

// Lower-triangular Cholesky factor of the symmetric M = I + (PSD). Interval arithmetic
// cannot see the structure and would lose every bit to the dependency problem, so each
// entry is clamped to what the theorem gives (the clamps never act in exact arithmetic):
//   pivots d_j >= lambda_min(M) >= 1, and d_j <= M_jj;
//   row i of L has squared norm M_ii, so |L_ij| <= sqrt(M_ii).
// 1 / L_jj, one node per pivot (hash-consed): the factor and both substitutions multiply by
// it, so they cost n divisions instead of one per entry (a 64-bit division is a library
// call of about a thousand cycles on the C28x, codegen/cost/).
int reciprocal(Graph& g, int pivot) { return g.div(g.constant(1.0), pivot); }

NodeMatrix cholesky(Graph& g, const NodeMatrix& M) {
  const int n = M.rows;
  const std::vector<NodeRange> ranges = current_intervals(g);
  std::vector<double> diag_hi(static_cast<size_t>(n));
  for (int j = 0; j < n; ++j) diag_hi[static_cast<size_t>(j)] = std::max(1.0, ranges[static_cast<size_t>(M(j, j))].range.hi);
  NodeMatrix L = constant_matrix(g, n, n, 0.0);
  for (int j = 0; j < n; ++j) {
    Products squares;
    for (int k = 0; k < j; ++k) squares.emplace_back(L(j, k), L(j, k));
    const int d = minus_products(g, M(j, j), squares);
    // The guard sits at 1/2: a pivot exactly at 1 (a direction no measurement reaches)
    // may round a few LSBs below it.
    L(j, j) = g.sqrt(g.clamp(d, Interval{0.5, with_slack(diag_hi[static_cast<size_t>(j)])}));
    for (int i = j + 1; i < n; ++i) {
      Products products;
      for (int k = 0; k < j; ++k) products.emplace_back(L(i, k), L(j, k));
      const int s = minus_products(g, M(i, j), products);
      const double bound = with_slack(std::sqrt(diag_hi[static_cast<size_t>(i)]));
      L(i, j) = g.clamp(g.mul(s, reciprocal(g, L(j, j))), Interval{-bound, bound});
    }
  }
  return L;
}

// Forward substitution Y = L^-1 B, column by column. Since L L^T = M >= I, ||L^-1|| <= 1:
// every column of Y is no longer than the same column of B, so each entry is clamped to
// that column's bound (given, or from the intervals of B).
NodeMatrix forward_solve(Graph& g, const NodeMatrix& L, const NodeMatrix& B, const std::vector<double>& column_bound) {
  const int n = L.rows;
  NodeMatrix Y = B;
  for (int c = 0; c < B.cols; ++c) {
    const Interval bound{-column_bound[static_cast<size_t>(c)], column_bound[static_cast<size_t>(c)]};
    for (int i = 0; i < n; ++i) {
      Products products;
      for (int k = 0; k < i; ++k) products.emplace_back(L(i, k), Y(k, c));
      const int s = minus_products(g, B(i, c), products);
      Y(i, c) = g.clamp(g.mul(s, reciprocal(g, L(i, i))), bound);
    }
  }
  return Y;
}

// The Euclidean norm bound of each column of B from its entries' intervals.
std::vector<double> column_norm_bounds(Graph& g, const NodeMatrix& B) {
  const std::vector<NodeRange> ranges = current_intervals(g);
  std::vector<double> bound(static_cast<size_t>(B.cols), 0.0);
  for (int c = 0; c < B.cols; ++c) {
    double sum = 0.0;
    for (int i = 0; i < B.rows; ++i) sum += std::pow(ranges[static_cast<size_t>(B(i, c))].range.magnitude(), 2);
    bound[static_cast<size_t>(c)] = with_slack(std::sqrt(sum));
  }
  return bound;
}

// Interval propagation over a grid of boxes (subdivided_intervals) bounds rhs and the
// diagonal of M far better than one interval over the whole domain (they are polynomials
// in F_d and G_d, whose entries share the same few states and rates). Those bounds are
// as rigorous as plain intervals, so they become clamps that never act; the off-diagonal
// entries of the positive definite M follow: |M_ij| <= sqrt(M_ii M_jj).
void bound_by_subdivision(Graph& g, NodeMatrix& M, NodeMatrix& rhs, std::vector<double>& rhs_norm) {
  // Each column's squared norm as a node of its own (dead: nothing reads it, so it is
  // never emitted): over the boxes it is bounded much better than the sum of its entries'
  // separate bounds, whose maxima lie in different boxes.
  std::vector<int> targets(rhs.ids), column_norm2;
  for (int c = 0; c < rhs.cols; ++c) {
    int sum = g.constant(0.0);
    for (int i = 0; i < rhs.rows; ++i) sum = g.add(sum, g.mul(rhs(i, c), rhs(i, c)));
    column_norm2.push_back(sum);
    targets.push_back(sum);
  }
  for (int i = 0; i < M.rows; ++i) targets.push_back(M(i, i));
  const std::vector<Interval> sub = subdivided_intervals(g, targets, kSubdivisionBoxes);
  rhs_norm.clear();
  for (const int sum : column_norm2) rhs_norm.push_back(with_slack(std::sqrt(std::max(0.0, sub[static_cast<size_t>(sum)].hi))));
  const auto at = [&](int id) { return sub[static_cast<size_t>(id)]; };
  for (int& id : rhs.ids) id = g.clamp(id, widened(at(id)));
  std::vector<double> diag_hi(static_cast<size_t>(M.rows));
  for (int i = 0; i < M.rows; ++i) diag_hi[static_cast<size_t>(i)] = with_slack(at(M(i, i)).hi);
  for (int r = 0; r < M.rows; ++r)
    for (int c = 0; c <= r; ++c) {
      if (r == c) {
        M(r, r) = g.clamp(M(r, r), Interval{0.5, diag_hi[static_cast<size_t>(r)]});  // M_ii >= 1
      } else {
        const double b = std::sqrt(diag_hi[static_cast<size_t>(r)] * diag_hi[static_cast<size_t>(c)]);
        M(r, c) = g.clamp(M(r, c), Interval{-b, b});
      }
    }
  for (int r = 0; r < M.rows; ++r)
    for (int c = r + 1; c < M.cols; ++c) M(r, c) = M(c, r);
}

std::vector<double> elementwise_min(std::vector<double> a, const std::vector<double>& b) {
  for (size_t i = 0; i < a.size(); ++i) a[i] = std::min(a[i], b[i]);
  return a;
}

NodeMatrix clamp_entries(Graph& g, const NodeMatrix& A, const std::vector<double>& row_bound,
                         const std::vector<double>& col_factor) {
  NodeMatrix C = A;
  for (int r = 0; r < A.rows; ++r)
    for (int c = 0; c < A.cols; ++c) {
      const double b = with_slack(row_bound[static_cast<size_t>(r)] * col_factor[static_cast<size_t>(c)]);
      C(r, c) = g.clamp(A(r, c), Interval{-b, b});
    }
  return C;
}

}  // namespace

NodeMatrix mpo_reduced_gain(Graph& g, const MpoGain& gain, const VecX& Q, const GainGraphInput& in) {
  const int n = in.F_d.rows;
  const int p = gain.channels();
  const int Np = gain.Np();
  const NodeMatrix& F = in.F_d;
  const NodeMatrix Ft = transpose(F);
  std::vector<double> sqrt_Q(static_cast<size_t>(Q.size()));
  for (int i = 0; i < Q.size(); ++i) sqrt_Q[static_cast<size_t>(i)] = std::sqrt(Q(i));
  const NodeMatrix W = scale_columns(g, in.G_d, sqrt_Q);
  const NodeMatrix Wt = transpose(W);
  // H_active = diag(active) with H = I.
  NodeMatrix H = constant_matrix(g, p, n, 0.0);
  for (int j = 0; j < p; ++j) H(j, j) = g.select(in.active[static_cast<size_t>(j)], g.constant(1.0), g.constant(0.0));
  const NodeMatrix Ht = transpose(H);

  const auto index = [Np](int m, int k) { return static_cast<size_t>(m * (Np + 1) + k); };
  std::vector<NodeMatrix> V(static_cast<size_t>((Np + 1) * (Np + 1)), constant_matrix(g, p, n, 0.0));
  for (int m = 0; m < Np; ++m)
    for (int k = 0; k < Np; ++k) {
      NodeMatrix C_H = H;
      const VecX& c = gain.inner_product(m, k);
      for (int j = 0; j < p; ++j)
        for (int col = 0; col < n; ++col) C_H(j, col) = g.mul(g.constant(c(j)), H(j, col));
      V[index(m, k + 1)] = add(g, multiply(g, V[index(m, k)], F), C_H);
    }
  std::vector<NodeMatrix> S(V.size(), constant_matrix(g, n, n, 0.0));
  for (int m = 0; m < Np; ++m)
    for (int k = 1; k <= Np; ++k)
      S[index(m + 1, k)] = add(g, multiply(g, Ft, S[index(m, k)]), multiply(g, Ht, V[index(m, k)]));

  const int w = W.cols;
  NodeMatrix M = identity_matrix(g, w * Np);
  NodeMatrix rhs = constant_matrix(g, w * Np, n, 0.0);
  NodeMatrix Ft_power = identity_matrix(g, n);
  for (int m = 1; m <= Np; ++m) {
    Ft_power = multiply(g, Ft_power, Ft);
    set_block(rhs, (m - 1) * w, 0, multiply(g, Wt, Ft_power));
    for (int k = 1; k <= Np; ++k) {
      const NodeMatrix blockMk = add(g, block(M, (m - 1) * w, (k - 1) * w, w, w), multiply(g, multiply(g, Wt, S[index(m, k)]), W));
      set_block(M, (m - 1) * w, (k - 1) * w, blockMk);
    }
  }
  // M is symmetric in exact arithmetic; use its lower triangle only (one rounding path).
  for (int r = 0; r < M.rows; ++r)
    for (int c = r + 1; c < M.cols; ++c) M(r, c) = M(c, r);
  // Write B = R_L^-1/2 Phi^T Wbar, so M = I + B^T B, and l_j^T for row j of L(0)^T R_L^-1/2
  // (disjoint supports, |l_j|^2 = L_j(0)^T L_j(0) / r_j, the constant inner product (0, 0)).
  // The gain is K_d = l^T B M^-1 Wbar^T Fbar = P M^-1 rhs with P = l^T B = [V(0, m) W]_m.
  // With M = L L^T it is computed as Ptil Y, Ptil = P L^-T and Y = L^-1 rhs, because every
  // factor then has a bound that is a theorem (interval arithmetic cannot see them):
  //   |P(j, i)| <= |l_j| |B e_i| = |l_j| sqrt(M_ii - 1);
  //   C = B L^-T has C^T C = L^-1 (M - I) L^-T = I - M^-1, so ||C|| <= 1 and every entry of
  //   row j of Ptil = l_j^T C is at most |l_j|;
  //   columns of Y are no longer than those of rhs (||L^-1|| <= 1);
  //   ||B M^-1|| = max sigma / (1 + sigma^2) <= 1/2, so |K_d(j, c)| <= |l_j| |rhs e_c| / 2.
  // (The back substitution X = L^-T Y and the product P X need none of these and lose
  // every bit to the dependency problem.)
  std::vector<double> rhs_norm;
  bound_by_subdivision(g, M, rhs, rhs_norm);
  const NodeMatrix L = cholesky(g, M);
  const std::vector<NodeRange> ranges = current_intervals(g);
  std::vector<double> l_norm(static_cast<size_t>(p)), sqrt_excess(static_cast<size_t>(M.rows));
  for (int j = 0; j < p; ++j) l_norm[static_cast<size_t>(j)] = std::sqrt(gain.inner_product(0, 0)(j));
  for (int i = 0; i < M.rows; ++i)
    sqrt_excess[static_cast<size_t>(i)] = std::sqrt(std::max(0.0, ranges[static_cast<size_t>(M(i, i))].range.hi - 1.0));
  NodeMatrix P = constant_matrix(g, p, w * Np, 0.0);
  for (int m = 1; m <= Np; ++m) set_block(P, 0, (m - 1) * w, multiply(g, V[index(0, m)], W));
  P = clamp_entries(g, P, l_norm, sqrt_excess);
  std::vector<double> l_norm_slack(l_norm);
  for (double& b : l_norm_slack) b = with_slack(b);
  const NodeMatrix Ptil = transpose(forward_solve(g, L, transpose(P), l_norm_slack));
  rhs_norm = elementwise_min(rhs_norm, column_norm_bounds(g, rhs));
  const NodeMatrix Y = forward_solve(g, L, rhs, rhs_norm);
  std::vector<double> half_rhs_norm(rhs_norm);
  for (double& b : half_rhs_norm) b *= 0.5;
  const NodeMatrix K_d = clamp_entries(g, multiply(g, Ptil, Y), l_norm, half_rhs_norm);
  return transpose(K_d);
}

}  // namespace mpo::ir
