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

ChannelGain ekf_channel_gain(const ChannelModel& model, double R) {
  const GainProblem problem = channel_problem(model);
  const MatX& F = model.F;
  const MatX H = problem.H;
  const MatX W = problem.W();
  const MatX Qx = W * W.transpose();
  MatX P = Qx + MatX::Identity(F.rows(), F.rows()) * 1e-6;
  for (int iteration = 0; iteration < 2000000; ++iteration) {
    const double S = (H * P * H.transpose())(0, 0) + R;
    const MatX K = P * H.transpose() / S;
    const MatX next = F * (P - K * H * P) * F.transpose() + Qx;
    const double change = (next - P).norm();
    P = 0.5 * (next + next.transpose());
    if (change <= 1e-13 * P.norm()) return from_column(F * K);
  }
  throw std::runtime_error("ekf_channel_gain: the Riccati iteration did not converge (Q_bias or R too small?)");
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
