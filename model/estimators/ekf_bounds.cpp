#include "model/estimators/ekf_bounds.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace mpo {

namespace {

// The scale d of the bias states (see the header): the least power of two with
// d^2 p_max >= max(m p_bias_ss, margin P0_bias^2).
double bias_state_scale(const EstimatorConfig& config, const std::vector<double>& R, double p_max) {
  const double T = config.sample_period();
  const double unit = config.form == Form::quat ? 4.0 : 1.0;  // angle variance per channel unit
  const double q = config.ekf.Q.maxCoeff() * T, q_b = config.ekf.Q_bias / T;
  double steady = 0.0;
  for (const double r_channel : R) {
    const double r = unit * r_channel * T;
    const double p_angle = std::sqrt(r * (q + 2.0 * std::sqrt(q_b * r)));
    steady = std::max(steady, p_angle * std::sqrt(q_b / r));
  }
  const double needed = std::max(config.ekf.p_max_multiple * steady,
                                 kEkfInitialMargin * config.ekf.P0_bias_sigma * config.ekf.P0_bias_sigma);
  return std::exp2(std::ceil(0.5 * std::log2(needed / p_max)));
}

}  // namespace

EkfBounds ekf_bounds(const EstimatorConfig& config) {
  const bool quat = config.form == Form::quat;
  const std::vector<double>& R = quat ? config.ekf.R_quat : config.ekf.R_euler;
  const int n = quat ? 4 : 3;
  if (static_cast<int>(R.size()) != n)
    throw std::invalid_argument("ekf_bounds: configuration '" + config.name + "' has " + std::to_string(R.size()) +
                                " EKF R values, expected " + std::to_string(n));
  const double T = config.sample_period();
  const double input_gain = quat ? 0.5 : 1.0;
  const double qbar = T * T * config.ekf.Q.maxCoeff() * input_gain * input_gain;
  EkfBounds b;
  double steady_max = 0.0;
  for (int j = 0; j < n; ++j) {
    const double r = R[static_cast<size_t>(j)];
    steady_max = std::max(steady_max, 0.5 * (qbar + std::sqrt(qbar * qbar + 4.0 * qbar * r)));
  }
  // One bound for every state, a power of two: the generated step keeps P = M / c with one
  // power-of-two scale c >= 1 / p_max, so that P's clamp is M's at the smallest scale.
  b.p_max.assign(static_cast<size_t>(n), std::exp2(std::ceil(std::log2(config.ekf.p_max_multiple * steady_max))));
  b.scale_steps = static_cast<int>(std::ceil(std::log2(kEkfScaleHeadroom * config.ekf.p_max_multiple)));
  b.p_min.assign(static_cast<size_t>(n), kEkfFloorFraction * *std::min_element(R.begin(), R.end()));
  const Vec3 variance = config.ekf.P0_sigma.cwiseAbs2();
  for (int k = 0; k < 3; ++k) {
    // Euler: P0 = diag(sigma^2), state k is axis k. Quaternion: diag(G S G^T) <= max S / 4.
    const double cap = (quat ? 4.0 * b.p_max[0] : b.p_max[0]) / kEkfInitialMargin;
    b.initial_variance(k) = std::min(variance(k), cap);
  }
  if (!config.ekf.bias) return b;
  b.bias_states = 3;
  b.bias_scale = bias_state_scale(config, R, b.p_max[0]);
  const double d2 = b.bias_scale * b.bias_scale;
  b.p_max.insert(b.p_max.end(), 3, d2 * b.p_max[0]);
  b.p_min.insert(b.p_min.end(), 3, d2 * b.p_min[0]);
  b.initial_bias_variance = config.ekf.P0_bias_sigma * config.ekf.P0_bias_sigma;
  return b;
}

}  // namespace mpo
