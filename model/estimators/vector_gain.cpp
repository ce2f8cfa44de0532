#include "model/estimators/vector_gain.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Eigenvalues>

#include "model/estimators/mpo_gain.hpp"

namespace mpo {

ChannelModel channel_model(const VectorParams& p, double T) {
  ChannelModel m;
  if (p.bias) {
    m.F = MatX::Identity(2, 2);
    m.F(0, 1) = -T;  // the estimated bias is subtracted from the gyro
    m.G_d = MatX::Zero(2, 3);
    m.G_d(0, 0) = T;
    m.G_d(1, 1) = T;
    m.Q = Vec3(p.Q_gyro, p.Q_bias, 0.0);
  } else {
    m.F = MatX::Identity(1, 1);
    m.G_d = MatX::Zero(1, 3);
    m.G_d(0, 0) = T;
    m.Q = Vec3(p.Q_gyro, 0.0, 0.0);
  }
  return m;
}

namespace {

ChannelGain from_column(const MatX& L) {
  ChannelGain g;
  g.angle = L(0, 0);
  if (L.rows() > 1) g.bias = L(1, 0);
  return g;
}

GainProblem channel_problem(const ChannelModel& model) {
  const int n = static_cast<int>(model.F.rows());
  MatX H = MatX::Zero(1, n);
  H(0, 0) = 1.0;
  return GainProblem{model.F, model.G_d, model.Q, H, {true}};
}

}  // namespace

ChannelGain mpo_channel_gain(const ChannelModel& model, const VectorChannel& channel, int Np) {
  const MpoGain gain({LaguerreNetwork(channel.a, channel.N)}, {channel.R}, Np);
  return from_column(gain.reduced(channel_problem(model)));
}

// The predictor Riccati equation P = F P F^T + Qx - F P H^T (H P H^T + R)^-1 H P F^T is the
// control one X = Q + A^T X (I + G X)^-1 A of the dual system, A = F^T, G = H^T R^-1 H,
// Q = Qx. The structure-preserving doubling algorithm (Chu, Fan, Lin 2005) squares the
// closed loop each iteration, so it converges quadratically even where the bias pole sits
// at 1 - 1e-6 (plain iteration of the recursion would need millions of steps there).
MatX ekf_steady_covariance(const ChannelModel& model, double R) {
  const GainProblem problem = channel_problem(model);
  const MatX& F = model.F;
  const MatX& H = problem.H;
  const MatX W = problem.W();
  const int n = static_cast<int>(F.rows());
  const MatX I = MatX::Identity(n, n);
  MatX A = F.transpose();
  MatX G = H.transpose() * H / R;
  MatX X = W * W.transpose();
  for (int iteration = 0; iteration < 200; ++iteration) {
    const MatX inverse = (I + G * X).inverse();
    const MatX A_next = A * inverse * A;
    const MatX G_next = G + A * inverse * G * A.transpose();
    const MatX X_next = X + A.transpose() * X * inverse * A;
    const double change = (X_next - X).norm();
    A = A_next;
    G = 0.5 * (G_next + G_next.transpose());
    X = 0.5 * (X_next + X_next.transpose());
    if (change <= 1e-14 * X.norm()) return X;
  }
  throw std::runtime_error("ekf_channel_gain: the doubling iteration did not converge (R or Q not positive?)");
}

ChannelGain ekf_channel_gain(const ChannelModel& model, double R) {
  const MatX P = ekf_steady_covariance(model, R);
  return from_column(model.F * P.col(0) / (P(0, 0) + R));  // L = F P H^T (H P H^T + R)^-1, H = [1 0]
}

VectorGain vector_gain(const EstimatorConfig& config) {
  const VectorParams& p = config.vector;
  const ChannelModel model = channel_model(p, config.sample_period());
  if (config.kind == EstimatorKind::ekf)
    return VectorGain{ekf_channel_gain(model, p.tilt.R), ekf_channel_gain(model, p.heading.R)};
  return VectorGain{mpo_channel_gain(model, p.tilt, p.Np), mpo_channel_gain(model, p.heading, p.Np)};
}

}  // namespace mpo

namespace mpo {

double vector_spectral_radius(const EstimatorConfig& config, const VectorGain& gain) {
  const ChannelModel model = channel_model(config.vector, config.sample_period());
  double radius = 0.0;
  for (const ChannelGain& g : {gain.tilt, gain.heading}) {
    MatX closed = model.F;
    closed(0, 0) -= g.angle;
    if (closed.rows() > 1) closed(1, 0) -= g.bias;
    radius = std::max(radius, Eigen::EigenSolver<MatX>(closed, false).eigenvalues().cwiseAbs().maxCoeff());
  }
  return radius;
}

}  // namespace mpo
