// The stated bounds of the EKF's covariance (DESIGN.md 5.4: "clamp its diagonal to stated
// bounds"), shared by the double reference and the generated fixed point, so that both run
// the same filter and the fixed-point words of P keep their precision at steady state.
//
// With T the sample period:
//   qbar = T^2 max_k Q_k c^2, c = 1/2 (quaternion: G = T/2 Xi(q), Xi^T Xi = I) or 1 (Euler,
//     G_c = I at level): the process noise per step is at most qbar I at rest;
//   p_ss_j = (qbar + sqrt(qbar^2 + 4 qbar r_j)) / 2, the scalar steady state of the
//     Riccati recursion with F_d = I (it bounds P_ss's diagonal: Riccati is monotone in Q_x);
//   p_max = 2^ceil(log2(m max_j p_ss_j)) for every state, m = ekf.p_max_multiple (default
//     100): P may grow that far (at 100, a sensor outage of several minutes) before the clamp
//     holds it and counts. One power of two for all states because the generated step holds
//     P as M / c with a shared power-of-two scale c in [1 / p_max, 2^scale_steps / p_max]
//     (codegen/step/ekf_gain_graph.hpp), so P's clamp is M's at the smallest scale; the
//     quaternion's orthogonal F_d mixes its states anyway. The Euler form near its pitch
//     limit grows P through F_d (sec^2 theta terms) far faster than an outage: on BROAD's
//     fast rotations the unclamped P reaches 2e4 p_ss, so ekf_euler_broad sets m = 1e5;
//   scale_steps = ceil(log2(kEkfScaleHeadroom m)): c can follow P from p_max down to
//     p_max / (kEkfScaleHeadroom m), a quarter of the steady state, with M's diagonal kept
//     in (1/4, 1];
//   p_min_j = kEkfFloorFraction min_j r_j (raising P_ii by that changes the gain by at most
//     that fraction; the quaternion's norm direction has no process noise and decays there);
//   the initial variances sigma_k^2 (from P0_deg) are capped so that P0's diagonal is at most
//     p_max / kEkfInitialMargin (quaternion: the diagonal of G diag(s) G^T is at most
//     max s / 4), which leaves one bit for the growth of P through F_d and W W^T before the
//     first measurements shrink it. The cap only slows the first second of convergence from
//     an alignment that is itself a measurement (at the default m; at ekf_euler_broad's the
//     configured P0 is below it).
// With bias states ([ekf] bias, issue 6) three more states follow, in (rad/s)^2, orders of
// magnitude below the attitude's variances. The generated step holds them as D M D / c with
// D = diag(1, .., 1, d, d, d), d = bias_scale a power of two, so that M's bias block sits in
// the same range as its attitude block; their bounds are d^2 times the attitude's:
//   p_bias_ss = p_angle sqrt(q_b / r) with p_angle = sqrt(r (q + 2 sqrt(q_b r))), the
//     steady state of one axis' continuous-time Riccati equation for [angle; bias]' =
//     [[0, -1], [0, 0]] [angle; bias] + noise, y = angle + noise, with the densities
//     q = Q T (gyro), q_b = Q_bias / T (bias walk), r = r_angle T (r_angle = r, or 4 r for a
//     quaternion channel, whose unit is half an angle); only its magnitude is used;
//   d^2 = the least power of four with d^2 p_max >= max(m p_bias_ss, kEkfInitialMargin
//     P0_bias^2): the bias clamp lies m steady states out and the configured initial bias
//     variance is never capped.
#pragma once

#include <vector>

#include "model/config/config.hpp"
#include "model/core/types.hpp"

namespace mpo {

constexpr double kEkfInitialMargin = 2.0;
constexpr double kEkfFloorFraction = 1e-6;
constexpr double kEkfScaleHeadroom = 4.0;

struct EkfBounds {
  std::vector<double> p_min, p_max;  // per state (p_max: the attitude's, times d^2 for a bias)
  int scale_steps = 0;               // log2 of the generated step's scale range
  Vec3 initial_variance;             // roll, pitch, yaw: min(sigma^2, the cap)
  int bias_states = 0;               // 3 with [ekf] bias, else 0
  double bias_scale = 1.0;           // d, a power of two
  double initial_bias_variance = 0.0;  // P0_bias^2, (rad/s)^2
};

// std::invalid_argument when R has the wrong length for the form.
EkfBounds ekf_bounds(const EstimatorConfig& config);

}  // namespace mpo
