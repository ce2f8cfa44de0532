// The paper's forms with three gyro-bias states (issue 6; SCHEMA.md [mpo] bias). The
// state [x; b] is predicted as x(k+1) = f(x(k), w(k) - b(k)), b(k+1) = b(k), so the gain
// problem is the paper's on the augmented system: its transition is the derivative of that
// map, [[F_d, -G_d], [0, I]] (G_d = df/dw), its inputs are the gyro noise through G_d and a
// random walk on b, [[G_d, 0], [0, I]] with weights diag(Q, Q_bias I), and y measures x
// alone, H = [I 0]. The MPO's duality (eq. 38, 47-56) then gives one more gain block row,
// for b; with Np = 1 it is exactly zero (b moves x only one step later).
#pragma once

#include "model/config/config.hpp"
#include "model/core/types.hpp"

namespace mpo {

constexpr int kBiasStates = 3;

// Whether the configured paper estimator carries the bias states ([mpo] bias with kind =
// "mpo", [ekf] bias with kind = "ekf"; the vector model has its own, never these).
bool has_bias_states(const EstimatorConfig& c);
// Each bias is held within it, rad/s (the configured estimator's bias_limit_dps).
double bias_limit(const EstimatorConfig& c);
// diag(Q, Q_bias I) of the configured estimator (MPO weights or EKF noise variances).
VecX bias_augmented_weights(const EstimatorConfig& c);

MatX bias_augmented_transition(const MatX& F_d, const MatX& G_d);
MatX bias_augmented_input(const MatX& G_d);
VecX bias_augmented_weights(const Vec3& Q, double Q_bias);
// [I 0]: p x (p + 3), the measurement of the augmented state.
MatX bias_augmented_measurement(int p);

}  // namespace mpo
