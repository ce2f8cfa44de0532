// Tests of the scenario simulator and sensor models (model/simulator/). Expected values
// come from closed forms (gravity and the Earth field rotated by hand-written formulas,
// Gauss-Markov and white-noise statistics, course = atan2(ve, vn)) or from the scenario
// briefs (durations, stops, speeds, bank), never from numbers printed by the simulator.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "model/core/angles.hpp"
#include "model/rotations/rotations.hpp"
#include "model/simulator/profile.hpp"
#include "model/simulator/random.hpp"
#include "model/simulator/scenario.hpp"
#include "model/simulator/magnetic_field.hpp"
#include "model/simulator/sensor_models.hpp"

using namespace mpo;

namespace {

constexpr double kG = 9.80665;

ScenarioOptions options_for(const std::string& name, bool ideal = false) {
  ScenarioOptions o;
  o.name = name;
  o.ideal_sensors = ideal;
  return o;
}

// Hamilton product written out here, independently of model/rotations.
Quat hamilton(const Quat& a, const Quat& b) {
  return Quat(a(0) * b(0) - a(1) * b(1) - a(2) * b(2) - a(3) * b(3),
              a(0) * b(1) + a(1) * b(0) + a(2) * b(3) - a(3) * b(2),
              a(0) * b(2) - a(1) * b(3) + a(2) * b(0) + a(3) * b(1),
              a(0) * b(3) + a(1) * b(2) - a(2) * b(1) + a(3) * b(0));
}

// q * exp(T w / 2): the exact solution of eq. 8 for a rate held over one period.
Quat exact_step(const Quat& q, const Vec3& w, double period) {
  const double angle = w.norm() * period;
  if (angle == 0.0) return q;
  const Vec3 axis = w.normalized();
  const double s = std::sin(0.5 * angle);
  return hamilton(q, Quat(std::cos(0.5 * angle), axis(0) * s, axis(1) * s, axis(2) * s));
}

// Angle of conj(a) b, by atan2 (acos loses half the digits near zero).
double angle_between_deg(const Quat& a, const Quat& b) {
  const Quat a_conj(a(0), -a(1), -a(2), -a(3));
  const Quat d = hamilton(a_conj, b);
  return 2.0 * std::atan2(Vec3(d(1), d(2), d(3)).norm(), std::abs(d(0))) * kRadToDeg;
}

// Worst angle between the gyro integrated from the first truth and the truth.
double max_integration_error_deg(const Log& log) {
  Quat q = *log.samples[0].truth;
  double worst = 0.0;
  for (size_t k = 1; k < log.samples.size(); ++k) {
    q = exact_step(q, *log.samples[k].gyro, log.sample_period);
    q.normalize();
    worst = std::max(worst, angle_between_deg(q, *log.samples[k].truth));
  }
  return worst;
}

struct Stats {
  double mean = 0.0, sd = 0.0;
};
Stats stats(const std::vector<double>& x) {
  Stats s;
  for (double v : x) s.mean += v;
  s.mean /= static_cast<double>(x.size());
  for (double v : x) s.sd += (v - s.mean) * (v - s.mean);
  s.sd = std::sqrt(s.sd / static_cast<double>(x.size() - 1));
  return s;
}

void expect_same_log(const Log& a, const Log& b) {
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (size_t k = 0; k < a.samples.size(); ++k) {
    const LogSample& x = a.samples[k];
    const LogSample& y = b.samples[k];
    ASSERT_EQ(*x.gyro, *y.gyro) << "sample " << k;
    ASSERT_EQ(*x.accel, *y.accel) << "sample " << k;
    ASSERT_EQ(*x.mag, *y.mag) << "sample " << k;
    ASSERT_EQ(*x.truth, *y.truth) << "sample " << k;
    ASSERT_EQ(x.gps.has_value(), y.gps.has_value()) << "sample " << k;
    if (x.gps) {
      ASSERT_EQ(x.gps->course_rad, y.gps->course_rad) << "sample " << k;
      ASSERT_EQ(x.gps->speed_mps, y.gps->speed_mps) << "sample " << k;
    }
  }
}

// Intervals (start, length) where the horizontal truth speed stays below `limit`.
std::vector<std::pair<double, double>> slow_intervals(const std::vector<TruthSample>& truth, double limit) {
  std::vector<std::pair<double, double>> out;
  bool slow = false;
  double start = 0.0;
  for (const TruthSample& t : truth) {
    const bool now = t.velocity.head<2>().norm() < limit;
    if (now && !slow) start = t.time;
    if (!now && slow) out.emplace_back(start, t.time - start);
    slow = now;
  }
  if (slow) out.emplace_back(start, truth.back().time - start);
  return out;
}

}  // namespace

TEST(SimulatorScenario, NamesTheFiveScenarios) {
  EXPECT_EQ(scenario_names(), (std::vector<std::string>{"ground", "uav", "static", "constant_rate", "ground_tumble"}));
}

// The calibration log: 240 s in place (no GPS course), the car's iron, the sensor turned
// through every side: its field samples lie on the car's ellipsoid, |S^-1 (m - h)| = |m_n|
// within the magnetometer's noise, and leave no plane (coverage as mpo calibrate reads it).
TEST(SimulatorScenario, GroundTumbleTurnsTheCarsMagnetometerInPlace) {
  ScenarioOptions o = options_for("ground_tumble");
  o.sample_rate_hz = 50.0;
  const Log log = simulate(o);
  ASSERT_EQ(log.samples.size(), 12000u);
  const Vec3 h(6.0, -4.0, 9.0);
  Mat3 S;
  S << 1.04, 0.02, -0.01, 0.02, 0.97, 0.015, -0.01, 0.015, 1.01;
  const double field = earth_field_ned(o.site).norm();
  double worst = 0.0, min_z = 1.0, max_z = -1.0;
  for (const LogSample& s : log.samples) {
    ASSERT_TRUE(s.mag.has_value());
    worst = std::max(worst, std::abs((S.inverse() * (*s.mag - h)).norm() - field));
    const Vec3 down_body = dcm_from_quat(*s.truth).transpose() * Vec3(0.0, 0.0, 1.0);
    min_z = std::min(min_z, down_body(2));
    max_z = std::max(max_z, down_body(2));
    if (s.gps) {
      EXPECT_LT(s.gps->speed_mps, 0.5);
    }
  }
  EXPECT_LT(worst, 2.0);                       // uT: noise and bias, not iron (h alone is 11.5 uT)
  EXPECT_LT(min_z, -0.5);                      // upside down and ...
  EXPECT_GT(max_z, 0.9);                       // ... upright
}

TEST(SimulatorScenario, SameSeedGivesTheSameLogAndAnotherSeedAnother) {
  ScenarioOptions o = options_for("ground");
  o.seed = 7;
  const Log a = simulate(o);
  const Log b = simulate(o);
  expect_same_log(a, b);
  o.seed = 8;
  const Log c = simulate(o);
  ASSERT_EQ(c.samples.size(), a.samples.size());
  EXPECT_NE(*a.samples[100].gyro, *c.samples[100].gyro);
  EXPECT_NE(*a.samples[100].accel, *c.samples[100].accel);
  EXPECT_NE(*a.samples[100].mag, *c.samples[100].mag);
}

TEST(SimulatorScenario, LogCarriesNameTruthMovementAndGps) {
  const Log log = simulate(options_for("static"));
  EXPECT_EQ(log.name, "static");
  EXPECT_EQ(log.source, "scenario:static");
  EXPECT_DOUBLE_EQ(log.sample_period, 0.02);
  EXPECT_EQ(log.samples.size(), 1500u);  // 30 s at 50 Hz
  size_t fixes = 0;
  for (const LogSample& s : log.samples) {
    ASSERT_TRUE(s.truth && s.gyro && s.accel && s.mag && s.moving);
    EXPECT_FALSE(*s.moving);
    if (s.gps) ++fixes;
  }
  // 1 Hz fixes, the first arriving 0.4 s after t = 0: epochs 0..29 s arrive by 29.4 s.
  EXPECT_EQ(fixes, 30u);
  const Log spin = simulate(options_for("constant_rate"));
  for (const LogSample& s : spin.samples) EXPECT_TRUE(*s.moving);
}

TEST(SimulatorScenario, InvalidOptionsThrowNamingTheOption) {
  auto expect_rejected = [](ScenarioOptions o, const std::string& option) {
    try {
      simulate(o);
      ADD_FAILURE() << "accepted a bad " << option;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(option), std::string::npos) << e.what();
    }
  };
  ScenarioOptions o = options_for("static");
  o.name = "submarine";
  expect_rejected(o, "ScenarioOptions.name");
  o = options_for("static");
  o.sample_rate_hz = 0.0;
  expect_rejected(o, "ScenarioOptions.sample_rate_hz");
  o = options_for("static");
  o.duration_s = -1.0;
  expect_rejected(o, "ScenarioOptions.duration_s");
  o = options_for("static");
  o.duration_s = std::nan("");
  expect_rejected(o, "ScenarioOptions.duration_s");
  o = options_for("static");
  o.sensors.gyro.noise_density = -0.1;
  expect_rejected(o, "ScenarioOptions.sensors.gyro.noise_density");
  o = options_for("static");
  o.sensors.accel.bias_correlation_time = 0.0;
  expect_rejected(o, "ScenarioOptions.sensors.accel.bias_correlation_time");
  o = options_for("static");
  o.sensors.mag.full_scale = 0.0;
  expect_rejected(o, "ScenarioOptions.sensors.mag.full_scale");
  o = options_for("static");
  MagnetometerIron iron;
  iron.soft_iron(0, 1) = 0.1;  // not symmetric
  o.sensors.iron = iron;
  expect_rejected(o, "ScenarioOptions.sensors.iron.soft_iron(0,1)");
  o = options_for("static");
  o.gps.latency_s = -0.2;
  expect_rejected(o, "ScenarioOptions.gps.latency_s");
  o = options_for("static");
  o.gps.rate_hz = 100.0;  // above the sample rate
  expect_rejected(o, "ScenarioOptions.gps.rate_hz");
  o = options_for("static");
  o.gps.dropouts = {{10.0, 5.0}};
  expect_rejected(o, "ScenarioOptions.gps.dropouts[0].end");
  o = options_for("static");
  o.gravity = 0.0;
  expect_rejected(o, "ScenarioOptions.gravity");
}

TEST(SimulatorKinematics, IdealGyroIntegratesToTheGroundTruth) {
  const Log log = simulate(options_for("ground", true));
  EXPECT_LT(max_integration_error_deg(log), 0.01);
}

TEST(SimulatorKinematics, IdealGyroIntegratesToTheUavTruth) {
  const Log log = simulate(options_for("uav", true));
  EXPECT_LT(max_integration_error_deg(log), 0.01);
}

TEST(SimulatorKinematics, IdealGyroIntegratesAtOtherSampleRates) {
  ScenarioOptions o = options_for("uav", true);
  o.sample_rate_hz = 285.714;  // BROAD's rate
  o.duration_s = 300.0;
  EXPECT_LT(max_integration_error_deg(simulate(o)), 0.01);
  o = options_for("constant_rate", true);
  o.sample_rate_hz = 20.0;
  o.body_rate = Vec3(30.0, -50.0, 120.0) * kDegToRad;
  const Log spin = simulate(o);
  EXPECT_LT(max_integration_error_deg(spin), 1e-9);
  for (const LogSample& s : spin.samples) EXPECT_LT((*s.gyro - o.body_rate).norm(), 1e-12);
}

TEST(SimulatorKinematics, SpecificForceAtRestIsRotatedGravity) {
  ScenarioOptions o = options_for("static", true);
  const double roll = 10.0 * kDegToRad, pitch = -20.0 * kDegToRad;
  o.attitude.roll = roll;
  o.attitude.pitch = pitch;
  o.attitude.yaw = 30.0 * kDegToRad;
  const Log log = simulate(o);
  // C_n^b [0 0 -g] for ZYX angles: [g sin(theta), -g sin(phi) cos(theta), -g cos(phi) cos(theta)].
  const Vec3 expected(kG * std::sin(pitch), -kG * std::sin(roll) * std::cos(pitch),
                      -kG * std::cos(roll) * std::cos(pitch));
  for (const LogSample& s : log.samples) {
    EXPECT_LT((*s.accel - expected).norm(), 1e-12);
    EXPECT_LT(s.gyro->norm(), 1e-12);
  }
  const Log ground = simulate(options_for("ground", true));
  EXPECT_LT((*ground.samples[0].accel - Vec3(0.0, 0.0, -kG)).norm(), 1e-12);  // level at the start
}

TEST(SimulatorKinematics, AccelerationIsTheDerivativeOfVelocity) {
  for (const char* name : {"ground", "uav"}) {
    const std::vector<TruthSample> truth = simulate_truth(options_for(name));
    const double period = truth[1].time - truth[0].time;
    double worst = 0.0;
    for (size_t k = 1; k + 1 < truth.size(); ++k) {
      const Vec3 central = (truth[k + 1].velocity - truth[k - 1].velocity) / (2.0 * period);
      worst = std::max(worst, (central - truth[k].acceleration).norm());
    }
    EXPECT_LT(worst, 2e-3) << name;  // central-difference error ~ T^2 |jerk'| / 6
  }
}

TEST(SimulatorKinematics, CarMovesAlongItsNose) {
  // Yaw is the road heading: the velocity has no sideways component in the body frame.
  for (const TruthSample& t : simulate_truth(options_for("ground"))) {
    const Vec3 v_body = dcm_from_quat(t.q).transpose() * t.velocity;
    EXPECT_LE(std::abs(v_body(1)), 1e-3 * t.velocity.norm() + 1e-12);
  }
}

TEST(SimulatorScenario, GroundDriveHasStopsCornersAndTownSpeeds) {
  const std::vector<TruthSample> truth = simulate_truth(options_for("ground"));
  EXPECT_EQ(truth.size(), 60000u);
  EXPECT_NEAR(truth.back().time, 1200.0, 0.05);
  const auto slow = slow_intervals(truth, 3.0 / 3.6);
  ASSERT_GE(slow.size(), 4u);
  EXPECT_EQ(slow.front().first, 0.0);
  EXPECT_GE(slow.front().second, 10.0);  // alignment at rest
  int stops = 0, long_stops = 0;
  for (size_t i = 1; i < slow.size(); ++i) {
    ++stops;
    if (slow[i].second >= 20.0) ++long_stops;
  }
  EXPECT_GE(stops, 4);
  EXPECT_GE(long_stops, 2);
  double v_max = 0.0, roll_max = 0.0, pitch_max = 0.0;
  for (const TruthSample& t : truth) {
    v_max = std::max(v_max, t.velocity.norm());
    const Euler e = euler_from_quat(t.q);
    roll_max = std::max(roll_max, std::abs(e.roll));
    pitch_max = std::max(pitch_max, std::abs(e.pitch));
  }
  EXPECT_NEAR(v_max * 3.6, 60.0, 3.0);
  EXPECT_GT(roll_max * kRadToDeg, 0.5);   // suspension roll in the corners
  EXPECT_LT(roll_max * kRadToDeg, 3.0);
  EXPECT_GT(pitch_max * kRadToDeg, 4.0);  // 5 deg road grade
  EXPECT_LT(pitch_max * kRadToDeg, 7.0);
  const Log log = simulate(options_for("ground"));
  for (size_t k = 0; k < 500; ++k) EXPECT_FALSE(*log.samples[k].moving) << k;  // first 10 s
}

TEST(SimulatorScenario, UavFlightBanksTo45DegAndCrabsInTheWind) {
  const std::vector<TruthSample> truth = simulate_truth(options_for("uav"));
  EXPECT_EQ(truth.size(), 90000u);
  EXPECT_NEAR(truth.back().time, 1800.0, 0.05);
  double bank_max = 0.0, pitch_max = 0.0, crab_max = 0.0;
  for (const TruthSample& t : truth) {
    const Euler e = euler_from_quat(t.q);
    bank_max = std::max(bank_max, std::abs(e.roll));
    pitch_max = std::max(pitch_max, e.pitch);
    if (t.velocity.head<2>().norm() > 15.0)
      crab_max = std::max(crab_max, std::abs(wrap_pi(std::atan2(t.velocity(1), t.velocity(0)) - e.yaw)));
  }
  EXPECT_NEAR(bank_max * kRadToDeg, 45.0, 2.0);
  EXPECT_GE(pitch_max * kRadToDeg, 5.0);  // climb
  EXPECT_LE(pitch_max * kRadToDeg, 15.0);
  EXPECT_GT(crab_max * kRadToDeg, 5.0);  // 5 m/s wind at 25 m/s: up to about 11 deg plus gusts
  const auto slow = slow_intervals(truth, 1.0);
  EXPECT_GE(slow.front().second, 10.0);  // alignment on the runway
  EXPECT_EQ(slow.size(), 2u);            // and the standstill after landing
}

TEST(SimulatorGps, IdealCourseIsTheTruthCourseDelayedByTheLatency) {
  for (double latency : {0.4, 1.0}) {
    ScenarioOptions o = options_for("ground", true);
    o.gps.latency_s = latency;
    const Log log = simulate(o);
    const std::vector<TruthSample> truth = simulate_truth(o);
    const size_t lag = static_cast<size_t>(std::lround(latency * 50.0));
    size_t fixes = 0, checked = 0;
    for (size_t k = 0; k < log.samples.size(); ++k) {
      if (!log.samples[k].gps) continue;
      ++fixes;
      const GpsRecord& g = *log.samples[k].gps;
      ASSERT_GE(k, lag);
      EXPECT_TRUE(g.valid);
      const Vec3& v = truth[k - lag].velocity;
      EXPECT_NEAR(g.speed_mps, std::sqrt(v(0) * v(0) + v(1) * v(1)), 1e-12);
      if (g.speed_mps < 0.5) continue;
      ++checked;
      EXPECT_NEAR(wrap_pi(g.course_rad - std::atan2(v(1), v(0))), 0.0, 1e-12) << "sample " << k;
      EXPECT_GE(g.course_rad, 0.0);
      EXPECT_LT(g.course_rad, 2.0 * kPi);
    }
    // Epochs every 50 samples arrive `lag` samples later, before sample 60000.
    EXPECT_EQ(fixes, latency < 1.0 ? 1200u : 1199u);
    EXPECT_GT(checked, 900u);
  }
}

TEST(SimulatorGps, DropoutWindowsGiveInvalidFixes) {
  ScenarioOptions o = options_for("ground");
  o.gps.dropouts = {{100.0, 130.0}};
  const Log log = simulate(o);
  for (const LogSample& s : log.samples) {
    if (!s.gps) continue;
    EXPECT_EQ(s.gps->valid, !(s.time >= 100.0 && s.time < 130.0)) << s.time;
  }
}

TEST(SimulatorGps, CourseNoiseGrowsAsSpeedFalls) {
  // Course noise from velocity noise sigma_v at speed V: sigma_course ~ sigma_v / V.
  GpsParams p;
  p.velocity_noise = 0.1;
  p.latency_s = 0.0;
  for (double speed : {2.0, 20.0}) {
    const std::vector<Vec3> velocity(4000, Vec3(speed, 0.0, 0.0));  // north, 1 Hz samples
    std::vector<double> course;
    for (const GpsFix& f : simulate_gps(velocity, 1.0, p, true, 5)) course.push_back(wrap_pi(f.record.course_rad));
    ASSERT_EQ(course.size(), 4000u);
    const double expected = std::atan(0.1 / speed);
    EXPECT_NEAR(stats(course).sd / expected, 1.0, 0.06) << speed;
  }
}

TEST(SimulatorSensors, StaticWhiteNoiseMatchesTheConfiguredSigma) {
  for (double rate : {50.0, 200.0}) {
    ScenarioOptions o = options_for("static");
    o.sample_rate_hz = rate;
    o.duration_s = 30000.0 / rate;  // 30000 samples: sigma estimates good to about 0.4 %
    o.sensors.gyro = TriadErrorParams{};
    o.sensors.gyro.noise_density = 0.05 * kDegToRad;
    o.sensors.accel = TriadErrorParams{};
    o.sensors.accel.noise_density = 0.01;
    o.sensors.mag = TriadErrorParams{};
    o.sensors.mag.noise_density = 0.035;
    o.sensors.iron = MagnetometerIron{};
    const Log log = simulate(o);
    const Vec3 field = Vec3(std::cos(56.0 * kDegToRad) * std::cos(5.0 * kDegToRad),
                            std::cos(56.0 * kDegToRad) * std::sin(5.0 * kDegToRad), std::sin(56.0 * kDegToRad)) * 47.0;
    for (int axis = 0; axis < 3; ++axis) {
      std::vector<double> g, a, m;
      for (const LogSample& s : log.samples) {
        g.push_back((*s.gyro)(axis));
        a.push_back((*s.accel)(axis) - (axis == 2 ? -kG : 0.0));
        m.push_back((*s.mag)(axis) - field(axis));
      }
      EXPECT_NEAR(stats(g).sd / (0.05 * kDegToRad * std::sqrt(rate)), 1.0, 0.03) << rate << " gyro " << axis;
      EXPECT_NEAR(stats(a).sd / (0.01 * std::sqrt(rate)), 1.0, 0.03) << rate << " accel " << axis;
      EXPECT_NEAR(stats(m).sd / (0.035 * std::sqrt(rate)), 1.0, 0.03) << rate << " mag " << axis;
      EXPECT_NEAR(stats(g).mean, 0.0, 5.0 * 0.05 * kDegToRad * std::sqrt(rate) / std::sqrt(30000.0));
    }
  }
}

TEST(SimulatorSensors, GaussMarkovBiasHasItsSigmaAndCorrelationTime) {
  TriadErrorParams p;
  p.bias_instability = 0.01;
  p.bias_correlation_time = 2.0;
  const double rate = 10.0;
  TriadSensor sensor(p, rate, 3);
  std::vector<double> x;
  for (int k = 0; k < 200000; ++k) x.push_back(sensor.measure(Vec3::Zero())(0));
  const Stats s = stats(x);
  EXPECT_NEAR(s.sd / 0.01, 1.0, 0.05);
  double lag1 = 0.0;
  for (size_t k = 1; k < x.size(); ++k) lag1 += (x[k] - s.mean) * (x[k - 1] - s.mean);
  lag1 /= (static_cast<double>(x.size() - 1) * s.sd * s.sd);
  EXPECT_NEAR(lag1, std::exp(-0.1 / 2.0), 0.01);
}

TEST(SimulatorSensors, ScaleFactorNonlinearitySaturationAndLsb) {
  const double fs = 300.0 * kDegToRad;
  TriadErrorParams p;
  p.scale_factor_sigma = 0.01;
  TriadSensor scaled(p, 50.0, 4);
  const Vec3 a = scaled.measure(Vec3(1.0, 2.0, -3.0));
  const Vec3 b = scaled.measure(Vec3(2.0, 4.0, -6.0));
  EXPECT_NEAR(b(0), 2.0 * a(0), 1e-12);  // linear through zero
  EXPECT_NEAR(b(2), 2.0 * a(2), 1e-12);
  EXPECT_NE(a(0), 1.0);

  TriadErrorParams q;
  q.nonlinearity = 0.001;
  q.full_scale = fs;
  TriadSensor curved(q, 50.0, 4);
  const Vec3 half = curved.measure(Vec3::Constant(0.5 * fs));
  const Vec3 minus_half = curved.measure(Vec3::Constant(-0.5 * fs));
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(std::abs(half(i) - 0.5 * fs), 0.001 * fs / 4.0, 1e-15);  // n x^2 / FS at x = FS/2
    EXPECT_NEAR(half(i) - 0.5 * fs, minus_half(i) + 0.5 * fs, 1e-15);   // even in x
  }
  const Vec3 clipped = curved.measure(Vec3(2.0 * fs, -2.0 * fs, 0.0));
  EXPECT_EQ(clipped(0), fs);
  EXPECT_EQ(clipped(1), -fs);
  EXPECT_EQ(clipped(2), 0.0);

  TriadErrorParams r;
  r.lsb = 0.05 * kDegToRad;
  TriadSensor stepped(r, 50.0, 4);
  const Vec3 y = stepped.measure(Vec3(0.123, -0.456, 0.0));
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(y(i) / r.lsb, std::round(y(i) / r.lsb), 1e-9);
  EXPECT_NEAR(y(0), 0.123, 0.5 * r.lsb);
}

TEST(SimulatorSensors, GyroSaturatesAtTheAdis16407FullScale) {
  ScenarioOptions o = options_for("constant_rate");
  o.body_rate = Vec3(0.0, 0.0, 400.0 * kDegToRad);
  o.duration_s = 2.0;
  for (const LogSample& s : simulate(o).samples) EXPECT_EQ((*s.gyro)(2), 300.0 * kDegToRad);
}

TEST(SimulatorSensors, InitialGyroBiasSpreadIsTheDocumentedDefaultOrTable1) {
  for (double sigma : {adis16407_gyro_errors().initial_bias_sigma, kTable1GyroInitialBias}) {
    TriadErrorParams p;
    p.initial_bias_sigma = sigma;
    std::vector<double> b;
    for (uint64_t seed = 0; seed < 3000; ++seed) b.push_back(TriadSensor(p, 50.0, seed).initial_bias()(1));
    EXPECT_NEAR(stats(b).sd / sigma, 1.0, 0.05);
  }
  EXPECT_NEAR(adis16407_gyro_errors().initial_bias_sigma * kRadToDeg, 0.1, 1e-12);
  EXPECT_NEAR(kTable1GyroInitialBias * kRadToDeg, 3.0, 1e-12);
}

TEST(SimulatorMagnetometer, IdealFieldIsTheSiteFieldRotatedIntoTheBody) {
  const double total = 47.0, incl = 56.0 * kDegToRad, decl = 5.0 * kDegToRad;
  const double h = total * std::cos(incl), z = total * std::sin(incl);
  for (double yaw_deg : {0.0, 90.0, -135.0}) {
    ScenarioOptions o = options_for("static", true);
    o.attitude.yaw = yaw_deg * kDegToRad;
    const Vec3 m = *simulate(o).samples[10].mag;
    // Level body, heading psi: magnetic north at D - psi from the nose.
    const double rel = decl - yaw_deg * kDegToRad;
    EXPECT_NEAR(m(0), h * std::cos(rel), 1e-12) << yaw_deg;
    EXPECT_NEAR(m(1), h * std::sin(rel), 1e-12) << yaw_deg;
    EXPECT_NEAR(m(2), z, 1e-12) << yaw_deg;
  }
}

TEST(SimulatorMagnetometer, HardAndSoftIronAreAppliedInTheBodyFrame) {
  ScenarioOptions o = options_for("static");
  o.attitude.roll = 15.0 * kDegToRad;
  o.attitude.yaw = 40.0 * kDegToRad;
  o.sensors.mag = TriadErrorParams{};
  MagnetometerIron iron;
  iron.hard_iron = Vec3(5.0, -3.0, 8.0);
  iron.soft_iron << 1.05, 0.02, -0.01, 0.02, 0.96, 0.03, -0.01, 0.03, 1.02;
  o.sensors.iron = iron;
  const Log with_iron = simulate(o);
  const Vec3 clean = *simulate(options_for("static", true)).samples[0].mag;  // level, north
  ScenarioOptions ideal = options_for("static", true);
  ideal.attitude = o.attitude;
  const Vec3 body = *simulate(ideal).samples[0].mag;
  EXPECT_LT((*with_iron.samples[0].mag - (iron.soft_iron * body + iron.hard_iron)).norm(), 1e-12);
  EXPECT_NEAR(body.norm(), 47.0, 1e-12);
  EXPECT_NEAR(clean.norm(), 47.0, 1e-12);
}

TEST(SimulatorProfile, SmoothProfileValueSlopeAndIntegralAreClosedForms) {
  SmoothProfile p(1.0);
  p.transition(1.0, 2.0, 3.0);  // 1 -> 3 over [1, 3]
  EXPECT_DOUBLE_EQ(p.value(0.0), 1.0);
  EXPECT_DOUBLE_EQ(p.value(2.0), 2.0);     // midpoint of a symmetric step
  EXPECT_DOUBLE_EQ(p.slope(2.0), 1.875);   // 2 * 15/8 / 2
  EXPECT_DOUBLE_EQ(p.value(5.0), 3.0);
  EXPECT_DOUBLE_EQ(p.slope(3.5), 0.0);
  EXPECT_DOUBLE_EQ(p.integral(1.0), 1.0);
  EXPECT_DOUBLE_EQ(p.integral(3.0), 1.0 + 2.0 * 2.0);  // mean level 2 over the step
  EXPECT_DOUBLE_EQ(p.integral(4.0), 5.0 + 3.0);
  EXPECT_DOUBLE_EQ(p.integral(-1.0), -1.0);
  EXPECT_THROW(p.transition(2.0, 1.0, 0.0), std::logic_error);
  EXPECT_THROW(p.transition(4.0, 0.0, 0.0), std::logic_error);
}

TEST(SimulatorRandom, NormalSourceHasZeroMeanAndUnitVariance) {
  NormalSource n(42);
  std::vector<double> x;
  for (int i = 0; i < 200000; ++i) x.push_back(n.normal());
  const Stats s = stats(x);
  EXPECT_NEAR(s.mean, 0.0, 0.01);
  EXPECT_NEAR(s.sd, 1.0, 0.01);
  EXPECT_NE(derive_seed(1, 1), derive_seed(1, 2));
  EXPECT_NE(derive_seed(1, 1), derive_seed(2, 1));
}
