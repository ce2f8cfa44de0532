// The paper's MPO forms with three gyro-bias states (issue 6, model/estimators/bias_states.hpp):
// the augmented problem's blocks, the gain's bias rows (zero with a one-step horizon, as the
// issue says, nonzero with two), the configuration's refusal of Np = 1, and a 1 deg/s bias
// per axis estimated by both forms from a still sensor whose counts are built here from a
// known attitude and field.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "model/config/config.hpp"
#include "model/estimators/attitude_estimator.hpp"
#include "model/estimators/bias_states.hpp"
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
  const Vec3 quantized(counts.gyro[0] * c.sensor.gyro.lsb, counts.gyro[1] * c.sensor.gyro.lsb,
                       counts.gyro[2] * c.sensor.gyro.lsb);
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

TEST(BiasStates, ConfigurationRefusesAHorizonOfOne) {
  const std::string path = ::testing::TempDir() + "/bias_np1.toml";
  FILE* f = std::fopen(path.c_str(), "w");
  std::fputs("base = \"ground\"\nname = \"x\"\n[mpo]\nbias = true\n", f);  // ground: Np = 1
  std::fclose(f);
  try {
    load_config(path);
    FAIL() << "accepted bias = true with Np = 1";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "mpo.Np");
    EXPECT_NE(std::string(e.what()).find("Np >= 2"), std::string::npos) << e.what();
  }
}

// A 1 deg/s bias on every axis, still and tilted (ground_tuned, Np = 3, Q_bias = 1e-5):
// both forms estimate it to within 0.1 deg/s within 60 s (measured: 37 s quaternion, 39 s
// Euler) and hold the attitude within 0.5 deg; without bias states the same gyro leaves
// the attitude off by the bias times the correction time constant (8 deg here).
TEST(BiasStates, AOneDegreePerSecondBiasConvergesInBothForms) {
  const Vec3 bias = Vec3::Constant(1.0 * kDegToRad);
  for (Form form : {Form::quat, Form::euler}) {
    const EstimatorConfig c = bias_config(form);
    const Converged r = run_still(c, kTilted, bias, 120.0);
    EXPECT_LT(r.bias_error_dps, 0.02) << static_cast<int>(form);
    EXPECT_GT(r.seconds_to_within, 0.0) << static_cast<int>(form);
    EXPECT_LT(r.seconds_to_within, 60.0) << static_cast<int>(form);
    EXPECT_LT(r.attitude_error_deg, 0.5) << static_cast<int>(form);
    std::printf("form %s: within 0.1 deg/s after %.1f s; at 120 s bias error %.4f deg/s, attitude %.3f deg\n",
                form == Form::quat ? "quat" : "euler", r.seconds_to_within, r.bias_error_dps, r.attitude_error_deg);
    EstimatorConfig plain = c;
    plain.mpo.bias = false;
    EXPECT_GT(run_still(plain, kTilted, bias, 120.0).attitude_error_deg, 2.0 * r.attitude_error_deg);
  }
}
