// The constant gain of the vector observation model (issue 6, config.hpp VectorParams).
// Each navigation axis is one decoupled channel with the model
//   [angle; bias](k+1) = F [angle; bias](k) + G [gyro noise; bias walk],  y = angle,
//   F = [[1, -T], [0, 1]],  G = diag(T, T)   (without bias states: F = 1, G = T),
// the same for every attitude (the error is a rotation in the navigation frame), so the
// gain is computed once, by the MPO's duality and Laguerre machinery (DESIGN.md 5.3) or as
// the EKF's steady state (the discrete Riccati equation), and the generator can emit it as
// constants. With Np = 1 the MPO's bias gain is exactly zero: the bias reaches the angle
// only after one step, beyond a one-step horizon.
#pragma once

#include "model/config/config.hpp"

namespace mpo {

struct ChannelGain {
  double angle = 0.0;  // L_o(0): rotation per unit innovation
  double bias = 0.0;   // L_o(1): bias (rad/s) per unit innovation (0 without bias states)
};

struct VectorGain {
  ChannelGain tilt;     // nav x and y (north, east)
  ChannelGain heading;  // nav z (down)
};

// The per-axis model of one channel (n = 2 with bias states, else 1).
struct ChannelModel {
  MatX F, G_d;
  Vec3 Q;  // gyro noise, bias walk, unused
};
ChannelModel channel_model(const VectorParams& p, double T);

// The MPO gain of one channel (reduced form, DESIGN.md 5.3; equal to the literal form).
ChannelGain mpo_channel_gain(const ChannelModel& model, const VectorChannel& channel, int Np);
// The EKF's steady-state predicted covariance P of one channel: the stabilizing solution of
// P = F P F^T + W W^T - F P H^T (H P H^T + R)^-1 H P F^T (by doubling); std::runtime_error
// if it does not converge.
MatX ekf_steady_covariance(const ChannelModel& model, double R);
// Its predictor gain L = F P H^T (H P H^T + R)^-1.
ChannelGain ekf_channel_gain(const ChannelModel& model, double R);

VectorGain vector_gain(const EstimatorConfig& config);

// DESIGN.md 5.6 for the vector model: the spectral radius of each channel's closed loop
// F - L H, constant because the gain is; the larger of tilt and heading (below 1: stable).
double vector_spectral_radius(const EstimatorConfig& config, const VectorGain& gain);

}  // namespace mpo
