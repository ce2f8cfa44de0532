#include "model/estimators/bias_states.hpp"

namespace mpo {

bool has_bias_states(const EstimatorConfig& c) {
  if (c.model == ObservationModel::vector) return false;
  return c.kind == EstimatorKind::mpo ? c.mpo.bias : c.ekf.bias;
}

double bias_limit(const EstimatorConfig& c) { return c.kind == EstimatorKind::mpo ? c.mpo.bias_limit : c.ekf.bias_limit; }

VecX bias_augmented_weights(const EstimatorConfig& c) {
  return c.kind == EstimatorKind::mpo ? bias_augmented_weights(c.mpo.Q, c.mpo.Q_bias)
                                      : bias_augmented_weights(c.ekf.Q, c.ekf.Q_bias);
}

MatX bias_augmented_transition(const MatX& F_d, const MatX& G_d) {
  const int n = static_cast<int>(F_d.rows());
  MatX F = MatX::Identity(n + kBiasStates, n + kBiasStates);
  F.topLeftCorner(n, n) = F_d;
  F.topRightCorner(n, kBiasStates) = -G_d;
  return F;
}

MatX bias_augmented_input(const MatX& G_d) {
  const int n = static_cast<int>(G_d.rows()), w = static_cast<int>(G_d.cols());
  MatX G = MatX::Zero(n + kBiasStates, w + kBiasStates);
  G.topLeftCorner(n, w) = G_d;
  G.bottomRightCorner(kBiasStates, kBiasStates).setIdentity();
  return G;
}

VecX bias_augmented_weights(const Vec3& Q, double Q_bias) {
  VecX q(6);
  q << Q, Vec3::Constant(Q_bias);
  return q;
}

MatX bias_augmented_measurement(int p) {
  MatX H = MatX::Zero(p, p + kBiasStates);
  H.leftCols(p).setIdentity();
  return H;
}

}  // namespace mpo
