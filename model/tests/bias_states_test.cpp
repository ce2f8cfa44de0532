// The paper's MPO and EKF forms with three gyro-bias states (issue 6,
// model/estimators/bias_states.hpp): the augmented problem's blocks, the MPO gain's bias rows
// (zero with a one-step horizon, as the issue says, nonzero with two), the configuration's
// refusals, and a 1 deg/s bias per axis estimated by every form from a still sensor whose
// counts are built here from a known attitude and field.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "model/config/config.hpp"
#include "model/estimators/attitude_estimator.hpp"
#include "model/estimators/bias_states.hpp"
#include "model/estimators/ekf_bounds.hpp"
#include "model/estimators/ekf_gain.hpp"
#include "model/estimators/mpo_gain.hpp"
#include "model/kinematics/quaternion_kinematics.hpp"
#include "model/rotations/rotations.hpp"
#include "still_sensor.hpp"

using namespace mpo;

namespace {

EstimatorConfig bias_config(Form form) {
  EstimatorConfig c = load_preset("ground_tuned");  // Np = 3, 50 Hz, the ADIS16407
  c.kind = EstimatorKind::mpo;
  c.form = form;
  c.mpo.bias = true;
  c.mpo.Q_bias = 1e-5;
  return c;
}

// ground_tuned's EKF with bias states: P0_bias = 1 deg/s (the default), the walk 1e-9
// (rad/s)^2 per step (0.0026 deg/s/sqrt(s) at 50 Hz, a MEMS gyro's order).
EstimatorConfig ekf_bias_config(Form form) {
  EstimatorConfig c = load_preset("ground_tuned");
  c.kind = EstimatorKind::ekf;
  c.form = form;
  c.ekf.bias = true;
  c.ekf.Q_bias = 1e-9;
  return c;
}

// A perfect still sensor whose gyro reads `bias`, in a field whose magnetic north is the
// configuration's declination east of true north.
SensorCounts still_counts(const EstimatorConfig& c, const Quat& q, const Vec3& bias) {
  return testing_support::still_counts(c, q, bias, testing_support::still_field_ned(c.measurement.declination));
}

struct Converged {
  double bias_error_dps = 0.0;      // max over axes, at the end
  double attitude_error_deg = 0.0;  // at the end
  double seconds_to_within = -1.0;  // first time every axis stays within 0.1 deg/s
};

Converged run_still(const EstimatorConfig& c, const Quat& q, const Vec3& bias, double seconds) {
  AttitudeEstimator est(c);
  const SensorCounts counts = still_counts(c, q, bias);
  est.init(q);
  const Vec3 quantized = testing_support::quantized_gyro(c, bias);
  Converged r;
  const long steps = std::lround(seconds * c.sample_rate_hz);
  for (long k = 0; k < steps; ++k) {
    est.step(counts);
    const double error = (est.bias() - quantized).cwiseAbs().maxCoeff() / kDegToRad;
    if (error > 0.1) r.seconds_to_within = -1.0;
    else if (r.seconds_to_within < 0.0) r.seconds_to_within = double(k + 1) / c.sample_rate_hz;
    r.bias_error_dps = error;
  }
  r.attitude_error_deg = rotation_angle_between(est.attitude(), q) / kDegToRad;
  return r;
}

const Quat kTilted = quat_from_euler(Euler{10.0 * kDegToRad, -15.0 * kDegToRad, 40.0 * kDegToRad});

}  // namespace

TEST(BiasStates, AugmentedProblemHasTheDerivativeOfThePredictionWithTheBias) {
  const QuatTransition t = quat_transition(kTilted, Vec3(0.1, -0.2, 0.3), 0.02);
  const MatX F = bias_augmented_transition(t.F_d, t.G_d);
  ASSERT_EQ(F.rows(), 7);
  EXPECT_EQ(F.topLeftCorner(4, 4), t.F_d);
  EXPECT_EQ(F.topRightCorner(4, 3), -t.G_d);  // d f(q, w - b) / db = -df/dw
  EXPECT_EQ(F.bottomLeftCorner(3, 4), MatX::Zero(3, 4));
  EXPECT_EQ(F.bottomRightCorner(3, 3), MatX::Identity(3, 3));
  const MatX G = bias_augmented_input(t.G_d);
  EXPECT_EQ(G.rows(), 7);
  EXPECT_EQ(G.cols(), 6);
  EXPECT_EQ(G.topLeftCorner(4, 3), t.G_d);
  EXPECT_EQ(G.bottomRightCorner(3, 3), MatX::Identity(3, 3));
  EXPECT_EQ(bias_augmented_measurement(4), (MatX(4, 7) << MatX::Identity(4, 4), MatX::Zero(4, 3)).finished());
}

// Np = 1: the bias rows of the gain are exactly zero (the first prediction does not see b);
// Np = 2: they are not, and the bias states correct with the same channels.
TEST(BiasStates, BiasGainNeedsAHorizonOfTwo) {
  const QuatTransition t = quat_transition(kTilted, Vec3(0.1, -0.2, 0.3), 0.02);
  GainProblem problem{bias_augmented_transition(t.F_d, t.G_d), bias_augmented_input(t.G_d),
                      bias_augmented_weights(Vec3::Constant(1e-2), 1e-5), bias_augmented_measurement(4),
                      std::vector<bool>(4, true)};
  EstimatorConfig c = bias_config(Form::quat);
  for (int Np : {1, 2}) {
    c.mpo.Np = Np;
    const MatX L = make_mpo_gain(c).reduced(problem);
    ASSERT_EQ(L.rows(), 7);
    if (Np == 1) EXPECT_EQ(L.bottomRows(3).cwiseAbs().maxCoeff(), 0.0);
    else EXPECT_GT(L.bottomRows(3).cwiseAbs().maxCoeff(), 1e-5);
    // The literal and reduced forms (DESIGN.md 5.3) agree on the augmented problem too.
    EXPECT_LT((make_mpo_gain(c).literal(problem) - L).cwiseAbs().maxCoeff(), 1e-9 * L.cwiseAbs().maxCoeff());
  }
}

namespace {

// A configuration file with `text` is refused at `key`, the message containing `expected`.
void expect_refused(const std::string& file, const char* text, const std::string& key, const std::string& expected) {
  const std::string path = ::testing::TempDir() + "/" + file;
  FILE* f = std::fopen(path.c_str(), "w");
  std::fputs(text, f);
  std::fclose(f);
  try {
    load_config(path);
    FAIL() << "accepted " << text;
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), key);
    EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(BiasStates, ConfigurationRefusesAHorizonOfOne) {  // ground: Np = 1
  expect_refused("bias_np1.toml", "base = \"ground\"\nname = \"x\"\n[mpo]\nbias = true\n", "mpo.Np", "Np >= 2");
}

TEST(BiasStates, ConfigurationRefusesEkfBiasStatesOnTheVectorModel) {
  expect_refused("ekf_bias_vector.toml",
                 "base = \"broad_tuned\"\nname = \"x\"\n[estimator]\nkind = \"ekf\"\nmodel = \"vector\"\n[ekf]\nbias = true\n",
                 "ekf.bias", "[vector] bias");
}

namespace {

void expect_one_degree_per_second_bias_converges(EstimatorConfig (*config)(Form), double within_s) {
  const Vec3 bias = Vec3::Constant(1.0 * kDegToRad);
  for (Form form : {Form::quat, Form::euler}) {
    const EstimatorConfig c = config(form);
    const Converged r = run_still(c, kTilted, bias, 120.0);
    EXPECT_LT(r.bias_error_dps, 0.02) << static_cast<int>(form);
    EXPECT_GT(r.seconds_to_within, 0.0) << static_cast<int>(form);
    EXPECT_LT(r.seconds_to_within, within_s) << static_cast<int>(form);
    EXPECT_LT(r.attitude_error_deg, 0.5) << static_cast<int>(form);
    std::printf("%s form %s: within 0.1 deg/s after %.1f s; at 120 s bias error %.4f deg/s, attitude %.3f deg\n",
                to_string(c.kind), form == Form::quat ? "quat" : "euler", r.seconds_to_within, r.bias_error_dps,
                r.attitude_error_deg);
    EstimatorConfig plain = c;
    plain.mpo.bias = plain.ekf.bias = false;
    EXPECT_GT(run_still(plain, kTilted, bias, 120.0).attitude_error_deg, 2.0 * r.attitude_error_deg);
  }
}

}  // namespace

// The MPO (ground_tuned, Np = 3, Q_bias = 1e-5): within 60 s (measured: 37 s quaternion,
// 39 s Euler).
TEST(BiasStates, AOneDegreePerSecondBiasConvergesInBothForms) {
  expect_one_degree_per_second_bias_converges(bias_config, 60.0);
}

// The EKF (ekf_bias_config, P0_bias = 1 deg/s): its gain follows its covariance, large at
// first, so the bias settles far sooner than with the MPO's constant-horizon gain: within
// 10 s (measured: 3.5 s quaternion, 4.5 s Euler).
TEST(BiasStates, TheEkfWithBiasStatesEstimatesAOneDegreePerSecondBias) {
  expect_one_degree_per_second_bias_converges(ekf_bias_config, 10.0);
}

// The bias block's scale (model/estimators/ekf_bounds.hpp): the closed-form steady state of
// one axis' continuous Riccati equation against the discrete reference run to its steady
// state at rest and level (Euler form, F_d = [[I, -T I], [0, I]]), within 5 % for T = 20 ms;
// d is the least power of two with d^2 p_max >= max(m p_bias_ss, 2 P0_bias^2).
TEST(BiasStates, TheEkfBiasScaleFollowsTheSteadyBiasVariance) {
  EstimatorConfig c = ekf_bias_config(Form::euler);
  c.ekf.Q = Vec3::Constant(1e-4);
  c.ekf.R_euler = {1e-3, 1e-3, 1e-3};
  c.ekf.P0_bias_sigma = 0.01 * kDegToRad;  // small, so m p_bias_ss decides d
  const double T = c.sample_period();
  const double q = 1e-4 * T, q_b = c.ekf.Q_bias / T, r = 1e-3 * T;
  const double p_angle = std::sqrt(r * (q + 2.0 * std::sqrt(q_b * r)));
  const double p_bias = p_angle * std::sqrt(q_b / r);
  const MatX F = bias_augmented_transition(MatX::Identity(3, 3), T * MatX::Identity(3, 3));
  const GainProblem rest{F, bias_augmented_input(T * MatX::Identity(3, 3)), bias_augmented_weights(c),
                         bias_augmented_measurement(3), {true, true, true}};
  EkfGain reference(MatX::Identity(6, 6) * 1e-6, c.ekf.R_euler);
  for (int k = 0; k < 50000; ++k) reference.update(rest);  // 1000 s, the bias loop's time constant ~5 s
  // The reference's P is the prior (after the prediction); the continuous form's angle
  // variance is the discrete one (densities q = T Q, r = r T give T sqrt(Q r) both ways).
  EXPECT_NEAR(reference.P()(3, 3) / p_bias, 1.0, 0.05);
  EXPECT_NEAR(reference.P()(0, 0) / p_angle, 1.0, 0.05);
  std::printf("steady bias variance %.4g (closed form %.4g), angle %.4g (%.4g)\n", reference.P()(3, 3), p_bias,
              reference.P()(0, 0), p_angle);
  const EkfBounds b = ekf_bounds(c);
  ASSERT_EQ(b.bias_states, 3);
  ASSERT_EQ(b.p_max.size(), 6u);
  const double needed = c.ekf.p_max_multiple * p_bias;
  EXPECT_GE(b.p_max[3], needed * (1.0 - 1e-12));
  EXPECT_LT(b.p_max[3], 4.0 * needed);
  EXPECT_EQ(b.p_max[3], b.bias_scale * b.bias_scale * b.p_max[0]);
  int exponent = 0;
  EXPECT_EQ(std::frexp(b.bias_scale, &exponent), 0.5);  // a power of two
}

