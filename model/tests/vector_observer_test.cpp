// The vector observation model (issue 6): its constant gain against closed forms, the
// bias it estimates against a known injected bias, the separation of tilt and heading,
// the rest detector and the magnetic disturbance hold, all on inputs built independently
// from known attitudes and fields.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "model/config/config.hpp"
#include "model/estimators/attitude_estimator.hpp"
#include "model/estimators/vector_gain.hpp"
#include "model/estimators/vector_observer.hpp"
#include "model/measurements/field_reference.hpp"
#include "model/measurements/rest_detector.hpp"
#include "model/rotations/rotations.hpp"
#include "still_sensor.hpp"

using namespace mpo;

namespace {


EstimatorConfig vector_config() {
  EstimatorConfig c = load_preset("broad_tuned");
  c.model = ObservationModel::vector;
  c.form = Form::quat;
  c.kind = EstimatorKind::mpo;
  c.vector.tilt.R = 1e-6;    // correction time constants about 0.7 s (T / L_angle)
  c.vector.heading.R = 1e-6;
  c.vector.Q_bias = 1e-2;    // a bias loop of about 10 s (1e-1 is unstable: the accelerometer
                             // low-pass is outside the gain's model)
  return c;
}

// An Earth field of 50 uT with a 60 deg dip, magnetic north along true north (NED).
Vec3 field_ned() { return testing_support::still_field_ned(); }

using testing_support::count_of;

SensorCounts still_counts(const EstimatorConfig& c, const Quat& q, const Vec3& gyro, const Vec3& field = field_ned()) {
  return testing_support::still_counts(c, q, gyro, field);
}

using testing_support::quantized_gyro;

}  // namespace

// Without bias states and with Np = 1 the MPO gain has the closed form of DESIGN.md 5.3:
// L = W^2 D / (1 + W^2 D), W = T sqrt(Q), D = (1 - a^(2N)) / r.
TEST(VectorGain, MpoScalarMatchesClosedForm) {
  VectorParams p;
  p.bias = false;
  const double T = 0.01;
  const VectorChannel ch{0.6, 3, 2e-5};
  const ChannelGain g = mpo_channel_gain(channel_model(p, T), ch, 1);
  const double W2 = T * T * p.Q_gyro;
  const double D = (1.0 - std::pow(0.6, 6)) / 2e-5;
  EXPECT_NEAR(g.angle, W2 * D / (1.0 + W2 * D), 1e-15);
  EXPECT_EQ(g.bias, 0.0);
}

// With bias states: Np = 1 gives an exactly zero bias gain (the bias reaches the angle
// only one step later); Np = 2 gives a negative one (the bias is subtracted from the gyro).
TEST(VectorGain, BiasGainNeedsAHorizonOfTwo) {
  VectorParams p;
  const ChannelModel m = channel_model(p, 0.01);
  EXPECT_EQ(mpo_channel_gain(m, VectorChannel{0.5, 2, 1e-6}, 1).bias, 0.0);
  EXPECT_LT(mpo_channel_gain(m, VectorChannel{0.5, 2, 1e-6}, 2).bias, 0.0);
}

// The scalar Riccati equation p = p - p^2 / (p + R) + q has p = (q + sqrt(q^2 + 4 q R)) / 2
// and the predictor gain p / (p + R).
TEST(VectorGain, EkfScalarMatchesRiccatiClosedForm) {
  VectorParams p;
  p.bias = false;
  const double T = 0.01, R = 3e-6;
  const double q = T * T * p.Q_gyro;
  const double P = 0.5 * (q + std::sqrt(q * q + 4.0 * q * R));
  EXPECT_NEAR(ekf_channel_gain(channel_model(p, T), R).angle, P / (P + R), 1e-9);
}

// DESIGN.md 5.3: with a long horizon the MPO's gain approaches the steady-state Kalman
// predictor gain of the same model (both solve the same dual LQ problem).
TEST(VectorGain, LongHorizonMpoApproachesSteadyStateKalman) {
  VectorParams p;
  p.Q_gyro = 1.0;
  p.Q_bias = 0.5;
  const ChannelModel m = channel_model(p, 0.05);
  const ChannelGain kalman = ekf_channel_gain(m, 1e-3);
  const ChannelGain mpo = mpo_channel_gain(m, VectorChannel{0.5, 20, 1e-3}, 100);
  EXPECT_NEAR(mpo.angle, kalman.angle, 1e-3 * std::abs(kalman.angle));
  EXPECT_NEAR(mpo.bias, kalman.bias, 1e-3 * std::abs(kalman.bias));
  // A horizon of 60 with 10 terms is measurably short of it (2 % on the bias gain).
  const ChannelGain short_horizon = mpo_channel_gain(m, VectorChannel{0.5, 10, 1e-3}, 60);
  EXPECT_GT(std::abs(short_horizon.bias - kalman.bias), 1e-2 * std::abs(kalman.bias));
}

namespace {

// Runs the observer still at attitude q with a constant gyro bias; returns the largest
// bias error per axis, deg/s, at `seconds`.
struct BiasRun {
  double error_dps = 0.0;  // max over axes of |b_est - b_true|
  double attitude_error_deg = 0.0;
};

BiasRun run_still(const EstimatorConfig& c, const Quat& q, const Vec3& bias, double seconds) {
  VectorObserver observer(c);
  const SensorCounts counts = still_counts(c, q, bias);
  observer.init(counts, q);
  const long steps = std::lround(seconds * c.sample_rate_hz);
  for (long k = 0; k < steps; ++k) observer.step(counts);
  BiasRun r;
  r.error_dps = (observer.bias() - quantized_gyro(c, bias)).cwiseAbs().maxCoeff() * kRadToDeg;
  r.attitude_error_deg = rotation_angle_between(observer.attitude(), q) * kRadToDeg;
  return r;
}

const Quat kTilted = quat_from_euler(Euler{20.0 * kDegToRad, -10.0 * kDegToRad, 30.0 * kDegToRad});
const Vec3 kBias = Vec3::Constant(1.0 * kDegToRad);  // 1 deg/s on every axis

}  // namespace

// Issue 6: a 1 deg/s bias on every axis converges by the MPO's bias gain alone (rest
// detection off) to within 0.05 deg/s in 60 s (Np = 4, Q_bias = 1e-2, R = 1e-6); the
// attitude then stays within 0.5 deg.
TEST(VectorObserver, BiasConvergesByTheGainAlone) {
  EstimatorConfig c = vector_config();
  c.vector.rest_time = 1e6;  // never at rest
  const BiasRun early = run_still(c, kTilted, kBias, 1.0);
  EXPECT_GT(early.error_dps, 0.5);  // not converged at once: the test can tell
  const BiasRun r = run_still(c, kTilted, kBias, 60.0);
  EXPECT_LT(r.error_dps, 0.05);
  EXPECT_LT(r.attitude_error_deg, 0.5);
}

// With Np = 1 the bias gain is zero, so without rest detection the bias never moves.
TEST(VectorObserver, HorizonOfOneNeverEstimatesBias) {
  EstimatorConfig c = vector_config();
  c.vector.rest_time = 1e6;
  c.vector.Np = 1;
  EXPECT_NEAR(run_still(c, kTilted, kBias, 60.0).error_dps, 1.0, 0.03);
}

// At rest the bias follows the gyro: within 0.01 deg/s after rest_time plus
// ten rest_bias_tau (1.5 + 10 x 2 s).
TEST(VectorObserver, RestDetectionConvergesFaster) {
  EstimatorConfig c = vector_config();
  c.vector.Q_bias = 1e-9;  // a bias gain too small to matter in 20 s: what converges is the rest path
  c.vector.rest_gyro = 2.0 * kDegToRad;  // the 1.7 deg/s norm of the bias is "slow"
  EXPECT_LT(run_still(c, kTilted, kBias, 21.5).error_dps, 0.01);
  c.vector.rest_gyro = 1.0 * kDegToRad;  // now the bias itself looks like motion
  c.vector.rest_time = 1.5;
  const BiasRun moving = run_still(c, kTilted, kBias, 21.5);
  EXPECT_GT(moving.error_dps, 0.05);
}

// The magnetometer never corrects inclination: a field turned 20 deg about the vertical
// moves the heading and leaves roll and pitch where the accelerometer holds them.
TEST(VectorObserver, MagnetometerCorrectsHeadingOnly) {
  EstimatorConfig c = vector_config();
  c.vector.bias = false;
  c.vector.heading_limit = kPi;
  const Mat3 turn = dcm_from_euler(Euler{0.0, 0.0, 20.0 * kDegToRad});
  VectorObserver observer(c);
  const SensorCounts counts = still_counts(c, kTilted, Vec3::Zero(), turn * field_ned());
  observer.init(counts, kTilted);
  for (int k = 0; k < 60 * 286; ++k) observer.step(counts);
  const Euler truth = euler_from_quat(kTilted), e = euler_from_quat(observer.attitude());
  EXPECT_NEAR(e.roll, truth.roll, 0.02 * kDegToRad);
  EXPECT_NEAR(e.pitch, truth.pitch, 0.02 * kDegToRad);
  // The field's north is 20 deg east: the estimate's heading turns 20 deg back to it.
  // The 0.1 uT counts of a 25 uT horizontal field resolve about 0.2 deg.
  EXPECT_NEAR(e.yaw - truth.yaw, -20.0 * kDegToRad, 0.15 * kDegToRad);
}

// The bands in counts^2, by hand: an upper threshold of 10.5 LSB gives floor(10.5^2) =
// 110 and a clip of floor(sqrt(110)) + 1 = 11 (11^2 = 121 > 110: a clipped axis alone
// fails); a lower one of 3.2 LSB gives ceil(10.24) = 11.
TEST(CountBand, LimitsAreTheThresholdsInCounts) {
  const CountBand r = count_band(3.2 * 0.05, 10.5 * 0.05, 0.05);
  EXPECT_EQ(r.lo2, 11);
  EXPECT_EQ(r.hi2, 110);
  EXPECT_EQ(r.clip, 11);
  const CountBand exact = count_band(0.0, 12.0, 1.0);  // 144 exactly: the boundary is included
  EXPECT_EQ(exact.hi2, 144);
  EXPECT_EQ(exact.clip, 13);
  static_assert(3LL * kMaxCountClip * kMaxCountClip < (1LL << 30), "the sum of squares stays exact");
  EXPECT_EQ(count_band(0.0, 1e9, 1.0).clip, kMaxCountClip);  // a threshold beyond the clip's reach
  const int32_t inside[3] = {6, 8, 3}, below[3] = {3, 1, 0}, above[3] = {6, 8, 4}, huge[3] = {30000, 0, 0};
  EXPECT_TRUE(within(r, inside));   // 109
  EXPECT_FALSE(within(r, below));   // 10 < 11
  EXPECT_FALSE(within(r, above));   // 116 > 110
  EXPECT_FALSE(within(r, huge));    // clipped to 11: 121 > 110
}

// The accelerometer gate of the vector model is | |f|/g - 1 | <= accel_gate on the counts.
TEST(CountBand, AccelerometerGateIsTheSameTestInCounts) {
  EstimatorConfig c = vector_config();
  c.vector.accel_gate = 0.1;
  const CountBand b = accel_gate_band(c);
  const double lsb = c.sensor.accel.lsb, g = c.measurement.gravity;
  EXPECT_EQ(b.lo2, static_cast<int64_t>(std::ceil(std::pow(0.9 * g / lsb, 2))));
  EXPECT_EQ(b.hi2, static_cast<int64_t>(std::floor(std::pow(1.1 * g / lsb, 2))));
  // Samples along z just inside and outside 1.1 g, in whole counts.
  const int32_t top = static_cast<int32_t>(std::floor(1.1 * g / lsb));
  const int32_t in_gate[3] = {0, 0, -top}, out_of_gate[3] = {0, 0, -(top + 1)};
  EXPECT_TRUE(within(b, in_gate));
  EXPECT_FALSE(within(b, out_of_gate));
}

// Still means sum(gyro^2) <= limit2 and sum((f(k) - f(k-1))^2) <= limit2, in counts, for
// rest_time of valid samples; hand-counted cases on either side of each limit.
TEST(RestDetector, NeedsRestTimeOfStillSamples) {
  EstimatorConfig c = vector_config();
  c.sample_rate_hz = 100.0;
  c.vector.rest_time = 0.1;  // 10 samples
  c.vector.rest_gyro = 10.5 * c.sensor.gyro.lsb;    // limit 110 counts^2
  c.vector.rest_accel = 3.2 * c.sensor.accel.lsb;   // limit floor(10.24) = 10 counts^2
  RestDetector rest(c);
  SensorCounts s;
  s.gyro_valid = s.accel_valid = true;
  s.accel[2] = -300;
  rest.reset(s);
  s.gyro[0] = 6;
  s.gyro[1] = 8;
  s.gyro[2] = 3;  // 36 + 64 + 9 = 109: slow
  for (int k = 0; k < 9; ++k) EXPECT_FALSE(rest.update(s)) << k;
  EXPECT_TRUE(rest.update(s));
  s.gyro[2] = 4;  // 116: motion, and the count starts again
  EXPECT_FALSE(rest.update(s));
  s.gyro[2] = 3;
  s.gyro[0] = 30000;  // clipped to 11: 121 + 64 + 9, motion however large
  EXPECT_FALSE(rest.update(s));
  s.gyro[0] = 6;
  for (int k = 0; k < 10; ++k) rest.update(s);
  EXPECT_TRUE(rest.at_rest());
  s.accel[0] = 3;  // a change of 3 counts: 9 <= 10, still
  EXPECT_TRUE(rest.update(s));
  s.accel[0] = 0;
  s.accel[1] = 2;  // from (3, 0) to (0, 2): 9 + 4 = 13 > 10, motion
  EXPECT_FALSE(rest.update(s));
  for (int k = 0; k < 10; ++k) rest.update(s);
  EXPECT_TRUE(rest.at_rest());
  s.gyro_valid = false;  // an invalid sample is no rest
  EXPECT_FALSE(rest.update(s));
}

// The norm band by hand, for BROAD's 0.1 uT counts and a gate of 0.1: the clip is
// 100 uT = 1000 counts, so |m|^2 <= 3e6 counts^2; 1.21 * 3e6 = 3.63e6, and 128 is the
// largest power of two whose product with it stays within 2^29 = 536870912 (256 gives
// 9.3e8). So upper = round(128 * 1.21) = round(154.88) = 155, lower = round(128 * 0.81) =
// round(103.68) = 104. Against a reference of 500^2 = 250000 (50 uT): 128 n2 <= 155 * 250000
// passes n2 up to 302734.375, and 104 * 250000 <= 128 n2 from n2 = 203125 exactly.
TEST(FieldNormBand, TestIsTheGateInCounts) {
  EstimatorConfig c = vector_config();
  ASSERT_DOUBLE_EQ(c.sensor.mag.lsb, 0.1);
  c.vector.mag_norm_gate = 0.1;
  const FieldNormBand band = field_norm_band(c);
  EXPECT_EQ(band.clip, 1000);
  EXPECT_EQ(band.scale, 128);
  EXPECT_EQ(band.upper, 155);
  EXPECT_EQ(band.lower, 104);
  const auto n2 = [&](int16_t x, int16_t y, int16_t z) {
    const int16_t counts[3] = {x, y, z};
    return field_norm2(band, counts);
  };
  const int64_t ref = n2(500, 0, 0);
  EXPECT_EQ(ref, 250000);
  EXPECT_EQ(n2(550, 15, 3), 302734);
  EXPECT_TRUE(field_norm_close(band, n2(550, 15, 3), ref));
  EXPECT_FALSE(field_norm_close(band, n2(550, 15, 4), ref));  // 302741
  EXPECT_TRUE(field_norm_close(band, n2(450, 25, 0), ref));   // 203125, the edge itself
  EXPECT_FALSE(field_norm_close(band, n2(450, 24, 6), ref));  // 203112
  EXPECT_EQ(n2(-2000, 0, 0), 1000000);                        // clipped at 100 uT
  // A hard-iron offset of (10, -5, 0) uT is taken off in counts, before the clip.
  c.magnetometer.offset = Vec3(10.0, -5.0, 0.0);
  const FieldNormBand offset = field_norm_band(c);
  const int16_t counts[3] = {600, -50, 0};
  EXPECT_EQ(field_norm2(offset, counts), 250000);
  // A gate of 1 or more tests no lower edge; one too wide for 2^29 products no upper edge.
  c.vector.mag_norm_gate = 20.0;
  EXPECT_EQ(field_norm_band(c).lower, 0);
  EXPECT_EQ(field_norm_band(c).upper, 0);
}

TEST(FieldReference, DisturbedFieldIsHeldThenTakenAsTheNewReference) {
  EstimatorConfig c = vector_config();
  c.sample_rate_hz = 10.0;
  c.vector.mag_norm_gate = 0.1;
  c.vector.mag_dip_gate = 0.1;
  c.vector.mag_hold = 1.0;
  FieldReference field(c);
  field.reset(250000, 0.8);  // 50 uT
  EXPECT_TRUE(field.accept(260000, 0.82));  // within the norm gate (302734, above)
  EXPECT_DOUBLE_EQ(field.dip_weight(), 1.0);
  EXPECT_FALSE(field.accept(360000, 0.8));  // 60 uT: 20 % off
  EXPECT_TRUE(field.accept(250000, 0.8));   // back: accepted, the hold ends
  // The dip weighs, it does not decide: 0.15 from the reference is half weight.
  const double reference_dip = field.sin_dip();
  EXPECT_TRUE(field.accept(250000, reference_dip - 0.15));
  EXPECT_NEAR(field.dip_weight(), 0.5, 1e-12);
  EXPECT_TRUE(field.accept(250000, reference_dip - 0.25));
  EXPECT_DOUBLE_EQ(field.dip_weight(), 0.0);
  for (int k = 0; k < 10; ++k) EXPECT_FALSE(field.accept(490000, 0.5)) << k;  // 70 uT, held for 1 s
  EXPECT_TRUE(field.accept(490000, 0.5));  // held long enough: the new field is the reference
  EXPECT_EQ(field.norm2(), 490000);
  EXPECT_DOUBLE_EQ(field.sin_dip(), 0.5);
  EXPECT_TRUE(field.accept(500000, 0.52));
}

// The paper's estimators are untouched by the new model: a vector configuration is
// refused in the Euler form, named by its key.
TEST(VectorConfig, NeedsTheQuaternionForm) {
  const std::string path = ::testing::TempDir() + "/vector_euler.toml";
  FILE* f = std::fopen(path.c_str(), "w");
  std::fputs("base = \"broad_tuned\"\nname = \"x\"\n[estimator]\nform = \"euler\"\nmodel = \"vector\"\n", f);
  std::fclose(f);
  try {
    load_config(path);
    FAIL() << "accepted model = vector with form = euler";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "estimator.model");
  }
}

// The norm gate leaves the soft iron out (field_norm_band.hpp), so a calibration whose
// condition number spreads |m| by more than half the gate is refused by its key: here
// eigenvalues 1.1 and 1.0 (spread 10 %) against a gate of 0.1 (half: 5 %). With a gate of
// 0.3 the same matrix loads.
TEST(VectorConfig, RefusesASoftIronTheNormGateCannotIgnore) {
  const auto write = [](const std::string& gate) {
    const std::string path = ::testing::TempDir() + "/vector_soft_iron.toml";
    FILE* f = std::fopen(path.c_str(), "w");
    std::fputs(("base = \"broad_tuned\"\nname = \"x\"\n[estimator]\nform = \"quat\"\nmodel = \"vector\"\n"
                "[vector]\nmag_norm_gate = " + gate +
                "\n[magnetometer]\nsoft_iron = [[1.1, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]\n").c_str(), f);
    std::fclose(f);
    return path;
  };
  try {
    load_config(write("0.1"));
    FAIL() << "accepted a soft iron with a condition number of 1.1 against a norm gate of 0.1";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "magnetometer.soft_iron");
    EXPECT_NE(std::string(e.what()).find("1.05"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(load_config(write("0.3")));
}

// The closed loop of one channel, [[1 - L_angle, -T], [-L_bias, 1]], has the characteristic
// polynomial z^2 - (2 - La) z + (1 - La - T Lb); its roots by the quadratic formula.
TEST(VectorGain, SpectralRadiusIsTheChannelClosedLoops) {
  EstimatorConfig c = vector_config();
  const VectorGain L = vector_gain(c);
  const double T = c.sample_period();
  double expected = 0.0;
  for (const ChannelGain& g : {L.tilt, L.heading}) {
    const double b = 2.0 - g.angle, k = 1.0 - g.angle - T * g.bias;
    const double disc = b * b - 4.0 * k;
    const double r = disc >= 0 ? std::max(std::abs(0.5 * (b + std::sqrt(disc))), std::abs(0.5 * (b - std::sqrt(disc))))
                               : std::sqrt(k);
    expected = std::max(expected, r);
  }
  EXPECT_NEAR(vector_spectral_radius(c, L), expected, 1e-12);
  EXPECT_LT(expected, 1.0);
}

// Where the bias pole sits next to 1 (Q_bias 1e-14, the tuner's lower bound) the EKF's
// steady state still converges (plain iteration of the recursion does not, in millions of
// steps), and its P satisfies the Riccati equation, checked by one step of the recursion.
TEST(VectorGain, EkfSteadyStateConvergesWithAnAlmostConstantBias) {
  VectorParams p;
  p.Q_bias = 1e-14;
  const double T = 1.0 / 285.714, R = 1e-6;
  const ChannelModel m = channel_model(p, T);
  const MatX P = ekf_steady_covariance(m, R);
  const MatX W = m.G_d * m.Q.cwiseSqrt().asDiagonal();
  const MatX K = P.col(0) / (P(0, 0) + R);
  const MatX next = m.F * (P - K * P.row(0)) * m.F.transpose() + W * W.transpose();
  EXPECT_LT((next - P).norm(), 1e-10 * P.norm());
  EXPECT_GT(P.eigenvalues().real().minCoeff(), 0.0);
  const ChannelGain g = ekf_channel_gain(m, R);
  EXPECT_LT(g.bias, 0.0);
  EXPECT_NEAR(g.angle, (m.F * K)(0, 0), 1e-15);
}
