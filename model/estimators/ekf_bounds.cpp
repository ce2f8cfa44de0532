#include "model/estimators/ekf_bounds.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace mpo {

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
  return b;
}

}  // namespace mpo
