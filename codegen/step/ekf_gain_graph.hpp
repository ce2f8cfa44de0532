// The EKF gain in the dataflow graph (DESIGN.md 5.4, issue 3 stage 3): the reference's
// predictor form (model/estimators/ekf_gain.cpp) with H = I.
//
// P is held as P = M / c: M symmetric (upper triangle states), c one power-of-two scale
// state in [1 / p_max, 2^scale_steps / p_max] (model/estimators/ekf_bounds.hpp). After each
// prediction c moves by powers of two so that M's largest diagonal entry stays in (1/4, 1]:
// P keeps 30 significant bits whether it sits at its steady state or has grown 2e4 times
// above it (the Euler form near its pitch limit), where one fixed format for P would have to
// trade those bits for range. Every operation is homogeneous in P and R (K = M (M + R c)^-1
// is P (P + R)^-1), so the scale is invisible in exact arithmetic and the reference needs
// none; P's clamp at p_max is M's at 1 when c = 1 / p_max. Every intermediate is bounded by a
// theorem so intervals stay tight (the clamps that never act in exact arithmetic).
//
// With bias states ([ekf] bias, issue 6) the state is [x; b], measured by H = [I 0], and
// P = D M D / c with D = diag(1, .., 1, d, d, d), d = ekf_bounds' bias_scale, a power of two:
// the graph runs the same filter on M with F' = D^-1 F D and W' = D^-1 W (exact scalings
// by powers of two), K = D K' and L_o = D F' K'. Every bound below holds for M as it is.
#pragma once

#include <string>
#include <vector>

#include "codegen/step/node_matrix.hpp"
#include "model/config/config.hpp"
#include "model/core/types.hpp"
#include "model/estimators/ekf_bounds.hpp"

namespace mpo::ir {

struct EkfGraphParams {
  VecX Q = Vec3::Constant(1e-4);  // noise per input column, W = G_d Q^(1/2): the gyro's
                                  // (rad/s)^2, then the bias walk's with bias states
  std::vector<double> R;          // measurement noise per channel (p values), each > 0
  std::vector<double> p_min;      // (D^-1 P D^-1)_ii's floor per state (n = p + bias_states)
  double p_max = 1.0;             // (D^-1 P D^-1)_ii's clamp, every state: a power of two
  int scale_steps = 0;            // c in [1 / p_max, 2^scale_steps / p_max]
  Vec3 initial_variance = Vec3::Zero();  // P0's roll, pitch, yaw variances (capped)
  int bias_states = 0;            // 3 with [ekf] bias: states p .. p + 2, unmeasured
  double bias_scale = 1.0;        // d, a power of two
  double initial_bias_variance = 0.0;  // P0's bias variances, (rad/s)^2
  std::string prefix = "ekf_";    // M's states are "<prefix>M_i_j", i <= j; c is "<prefix>scale"
};

// P's bounds from model/estimators/ekf_bounds.hpp (the reference clamps the same way).
EkfGraphParams ekf_graph_params(const EstimatorConfig& config, const std::string& prefix = "ekf_");

// n = channels + bias states, and d_i: 1 for a measured state, bias_scale for a bias.
int ekf_state_count(const EkfGraphParams& p);
double ekf_state_scale(const EkfGraphParams& p, int i);

// "<prefix>M_i_j" with i <= j (the arguments in either order), and "<prefix>scale".
std::string ekf_M_state_name(const std::string& prefix, int i, int j);
std::string ekf_scale_state_name(const std::string& prefix);

// The declared range of M_ij: [p_min_i / p_max, 1] on the diagonal (P_ii >= p_min at the
// smallest scale), Cauchy-Schwarz |M_ij| <= 1 off it; of c: [1 / p_max, 2^scale_steps / p_max].
Interval ekf_M_declared_range(const EkfGraphParams& p, int i, int j);
Interval ekf_scale_declared_range(const EkfGraphParams& p);

// The scale c0 of P0: the largest power of two in c's range with c0 max_i P0_ii <= 1
// (quaternion: P0_ii <= max s / 4, see ekf_initial_covariance).
double ekf_initial_scale(const EkfGraphParams& p, bool quaternion);

// M0 = c0 D^-1 P0 D^-1 at the aligned attitude (DESIGN.md 5.4, as
// AttitudeEstimator::make_ekf): Euler P0 = diag(s); quaternion G(q0) diag(s) G(q0)^T with G
// of eq. 64; s = p.initial_variance; bias states diag(initial_bias_variance), uncorrelated.
// Each entry is clamped into its declared range (a quaternion diagonal entry can be below
// the floor). q0: 4 x 1 nodes (quaternion) or empty (Euler). Returns n x n, symmetric.
NodeMatrix ekf_initial_covariance(Graph& g, const EkfGraphParams& p, const NodeMatrix& q0);

struct EkfGainNodes {
  NodeMatrix L_o;  // n x p, F_d K, zero columns for skipped channels
};

// One EKF gain step: reads M's and c's states, writes their updates (state_update),
// returns L_o.
// F_d: n x n, G_d: n x Q.size(), active: p boolean nodes (H = [I 0], p = R.size(),
// n = p + bias_states). A skipped channel's row and column of S are replaced by the
// identity, so the Cholesky stays defined and that column of K is exactly zero (as the
// reference, which drops the channel).
EkfGainNodes ekf_gain_graph(Graph& g, const EkfGraphParams& p, const NodeMatrix& F_d, const NodeMatrix& G_d,
                            const std::vector<int>& active);

}  // namespace mpo::ir
