#include "tuning/tunable_parameters.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mpo::tuning {

double TunableParameter::value_at(double u) const {
  const double t = std::max(0.0, std::min(1.0, u));
  return log_scale ? lo * std::pow(hi / lo, t) : lo + t * (hi - lo);
}

double TunableParameter::coordinate_of(double value) const {
  const double t = log_scale ? std::log(value / lo) / std::log(hi / lo) : (value - lo) / (hi - lo);
  return std::isfinite(t) ? std::max(0.0, std::min(1.0, t)) : 0.0;
}

namespace {

using Field = double VectorParams::*;

// A scalar of [vector] stored as value * scale (the file's unit times scale is SI).
TunableParameter vector_key(const std::string& key, Field field, double lo, double hi, bool log_scale, double scale = 1.0) {
  TunableParameter p;
  p.key = "vector." + key;
  p.lo = lo;
  p.hi = hi;
  p.log_scale = log_scale;
  p.set = [field, scale](EstimatorConfig& c, double v) { c.vector.*field = v * scale; };
  p.get = [field, scale](const EstimatorConfig& c) { return c.vector.*field / scale; };
  return p;
}

TunableParameter channel_key(const std::string& channel, const std::string& key, double lo, double hi, bool log_scale) {
  const bool tilt = channel == "tilt";
  const bool pole = key == "a";
  TunableParameter p;
  p.key = "vector." + channel + "." + key;
  p.lo = lo;
  p.hi = hi;
  p.log_scale = log_scale;
  p.set = [tilt, pole](EstimatorConfig& c, double v) {
    VectorChannel& ch = tilt ? c.vector.tilt : c.vector.heading;
    (pole ? ch.a : ch.R) = v;
  };
  p.get = [tilt, pole](const EstimatorConfig& c) {
    const VectorChannel& ch = tilt ? c.vector.tilt : c.vector.heading;
    return pole ? ch.a : ch.R;
  };
  return p;
}

// An array key of the paper's model whose entries move together (one weight per form).
TunableParameter shared_array(const std::string& key, std::vector<double>* (*array)(EstimatorConfig&),
                              const std::vector<double>* (*read)(const EstimatorConfig&), int size, double lo, double hi,
                              bool log_scale) {
  TunableParameter p;
  p.key = key;
  p.lo = lo;
  p.hi = hi;
  p.log_scale = log_scale;
  p.array_size = size;
  p.set = [array](EstimatorConfig& c, double v) { std::fill(array(c)->begin(), array(c)->end(), v); };
  p.get = [read](const EstimatorConfig& c) { return read(c)->front(); };
  return p;
}

TunableParameter shared_q(const std::string& key, bool ekf) {
  TunableParameter p;
  p.key = key;
  p.lo = 1e-10;
  p.hi = 1e2;
  p.log_scale = true;
  p.array_size = 3;
  p.set = [ekf](EstimatorConfig& c, double v) { (ekf ? c.ekf.Q : c.mpo.Q) = Vec3::Constant(v); };
  p.get = [ekf](const EstimatorConfig& c) { return (ekf ? c.ekf.Q : c.mpo.Q)(0); };
  return p;
}

std::vector<TunableParameter> vector_parameters() {
  return {channel_key("tilt", "R", 1e-12, 1e-1, true),
          channel_key("heading", "R", 1e-12, 1e-1, true),
          channel_key("tilt", "a", 0.0, 0.95, false),
          channel_key("heading", "a", 0.0, 0.95, false),
          vector_key("Q_bias", &VectorParams::Q_bias, 1e-14, 1e-2, true),
          vector_key("accel_tau_s", &VectorParams::accel_tau, 0.05, 30.0, true),
          vector_key("accel_gate", &VectorParams::accel_gate, 0.1, 100.0, true),
          vector_key("heading_limit_deg", &VectorParams::heading_limit, 1.0, 180.0, true, kDegToRad),
          vector_key("mag_norm_gate", &VectorParams::mag_norm_gate, 0.01, 2.0, true),
          vector_key("mag_dip_gate", &VectorParams::mag_dip_gate, 0.01, 1.0, true),
          vector_key("mag_hold_s", &VectorParams::mag_hold, 0.5, 300.0, true),
          vector_key("mag_reference_tau_s", &VectorParams::mag_reference_tau, 1.0, 1000.0, true),
          vector_key("rest_gyro_dps", &VectorParams::rest_gyro, 0.1, 10.0, true, kDegToRad),
          vector_key("rest_accel", &VectorParams::rest_accel, 0.02, 5.0, true),
          vector_key("rest_time_s", &VectorParams::rest_time, 0.1, 10.0, true),
          vector_key("rest_bias_tau_s", &VectorParams::rest_bias_tau, 0.1, 30.0, true)};
}

// Issue 6's bias states: their random walk's weight (MPO) or variance per step (EKF).
TunableParameter bias_walk(EstimatorKind kind) {
  const bool mpo = kind == EstimatorKind::mpo;
  TunableParameter q_bias;
  q_bias.key = mpo ? "mpo.Q_bias" : "ekf.Q_bias";
  q_bias.lo = 1e-14;
  q_bias.hi = 1e-1;
  q_bias.log_scale = true;
  if (mpo) {
    q_bias.set = [](EstimatorConfig& c, double v) { c.mpo.Q_bias = v; };
    q_bias.get = [](const EstimatorConfig& c) { return c.mpo.Q_bias; };
  } else {
    q_bias.set = [](EstimatorConfig& c, double v) { c.ekf.Q_bias = v; };
    q_bias.get = [](const EstimatorConfig& c) { return c.ekf.Q_bias; };
  }
  return q_bias;
}

std::vector<TunableParameter> paper_parameters(const EstimatorConfig& config) {
  const bool quat = config.form == Form::quat;
  const int p = quat ? 4 : 3;
  const std::string form = quat ? "quat" : "euler";
  TunableParameter gate;
  gate.key = "measurement.accel_gate";
  gate.lo = 0.01;
  gate.hi = 1.0;
  gate.log_scale = true;
  gate.set = [](EstimatorConfig& c, double v) { c.measurement.accel_gate = v; };
  gate.get = [](const EstimatorConfig& c) { return c.measurement.accel_gate; };
  if (config.kind == EstimatorKind::ekf) {
    auto R = quat ? shared_array("ekf.quat.R", [](EstimatorConfig& c) { return &c.ekf.R_quat; },
                                 [](const EstimatorConfig& c) { return &c.ekf.R_quat; }, p, 1e-10, 1e2, true)
                  : shared_array("ekf.euler.R", [](EstimatorConfig& c) { return &c.ekf.R_euler; },
                                 [](const EstimatorConfig& c) { return &c.ekf.R_euler; }, p, 1e-10, 1e2, true);
    std::vector<TunableParameter> params{shared_q("ekf.Q", true), R, gate};
    if (config.ekf.bias) params.push_back(bias_walk(EstimatorKind::ekf));
    return params;
  }
  auto R = quat ? shared_array("mpo.quat.R", [](EstimatorConfig& c) { return &c.mpo.R_quat; },
                               [](const EstimatorConfig& c) { return &c.mpo.R_quat; }, p, 1e-12, 1e2, true)
                : shared_array("mpo.euler.R", [](EstimatorConfig& c) { return &c.mpo.R_euler; },
                               [](const EstimatorConfig& c) { return &c.mpo.R_euler; }, p, 1e-12, 1e2, true);
  auto a = quat ? shared_array("mpo.quat.a", [](EstimatorConfig& c) { return &c.mpo.quat.a; },
                               [](const EstimatorConfig& c) { return &c.mpo.quat.a; }, p, 0.0, 0.95, false)
                : shared_array("mpo.euler.a", [](EstimatorConfig& c) { return &c.mpo.euler.a; },
                               [](const EstimatorConfig& c) { return &c.mpo.euler.a; }, p, 0.0, 0.95, false);
  std::vector<TunableParameter> params{shared_q("mpo.Q", false), R, a, gate};
  if (config.mpo.bias) params.push_back(bias_walk(EstimatorKind::mpo));
  return params;
}

}  // namespace

std::vector<TunableParameter> tunable_parameters(const EstimatorConfig& config) {
  return config.model == ObservationModel::vector ? vector_parameters() : paper_parameters(config);
}

std::vector<TunableParameter> default_parameters(const EstimatorConfig& config) {
  if (config.model != ObservationModel::vector) return paper_parameters(config);
  // The gains, the low-pass and the rest detector carry most of the accuracy; the gates
  // and holds are left at their defaults unless named.
  return select_parameters(config, {"vector.tilt.R", "vector.heading.R", "vector.Q_bias", "vector.accel_tau_s",
                                    "vector.rest_gyro_dps", "vector.rest_accel", "vector.rest_bias_tau_s",
                                    "vector.mag_norm_gate", "vector.mag_dip_gate"});
}

std::vector<TunableParameter> select_parameters(const EstimatorConfig& config, const std::vector<std::string>& keys) {
  const std::vector<TunableParameter> all = tunable_parameters(config);
  std::vector<TunableParameter> chosen;
  for (const std::string& key : keys) {
    const auto it = std::find_if(all.begin(), all.end(), [&](const TunableParameter& p) { return p.key == key; });
    if (it == all.end()) {
      std::string known;
      for (const TunableParameter& p : all) known += (known.empty() ? "" : ", ") + p.key;
      throw std::invalid_argument("unknown tunable parameter '" + key + "' for configuration '" + config.name +
                                  "' (known: " + known + ")");
    }
    chosen.push_back(*it);
  }
  return chosen;
}

}  // namespace mpo::tuning
