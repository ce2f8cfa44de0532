// Tests of the edge scenarios (model/simulator/edge_scenarios.*): each does what its
// description says, checked on the log itself (truth, sensor values, GPS records) and on
// the counts of a 50 Hz configuration's sensor, against the numbers the README states.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <optional>
#include <string>
#include <utility>

#include "model/config/config.hpp"
#include "model/log/quantize.hpp"
#include "model/rotations/rotations.hpp"
#include "model/simulator/edge_scenarios.hpp"

using namespace mpo;

namespace {

constexpr double kRate = 50.0;

// Truth pitch from the body x axis in NED, independent of the Euler conversion:
// C_b^n e_x = [cos t cos p, cos t sin p, -sin t].
double truth_pitch_deg(const Quat& q) { return -std::asin(std::clamp(dcm_from_quat(q)(2, 0), -1.0, 1.0)) * kRadToDeg; }

// |rotation| between consecutive truth samples over the period: the true body rate.
double truth_rate_dps(const Log& log, size_t k) {
  return rotation_angle_between(*log.samples[k - 1].truth, *log.samples[k].truth) / log.sample_period * kRadToDeg;
}

bool in_window(double t, const EdgeWindow& w) { return t >= w.start - 1e-9 && t < w.end - 1e-9; }

SensorSpec fifty_hz_sensor() { return load_preset("uav_tuned").sensor; }

}  // namespace

TEST(EdgeScenarios, NamesArePrefixedKnownAndDescribed) {
  const auto names = edge_scenario_names();
  ASSERT_GE(names.size(), 8u);
  for (const std::string& name : names) {
    EXPECT_EQ(name.rfind("edge_", 0), 0u) << name;
    EXPECT_TRUE(is_edge_scenario(name));
    EXPECT_FALSE(edge_scenario_description(name).empty());
    const EdgeWindow w = edge_scenario_window(name);
    EXPECT_LT(w.start, w.end) << name;
  }
  EXPECT_FALSE(is_edge_scenario("uav"));
}

TEST(EdgeScenarios, UnknownNameListsTheValidOnes) {
  try {
    simulate_edge("edge_nope", kRate);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("edge_nope"), std::string::npos) << what;
    for (const std::string& name : edge_scenario_names()) EXPECT_NE(what.find(name), std::string::npos) << what;
  }
  EXPECT_THROW(edge_scenario_description("static"), std::invalid_argument);
  EXPECT_THROW(simulate_edge("edge_standstill", -1.0), std::invalid_argument);
}

TEST(EdgeScenarios, ShortWithTruthAndWindowsInside) {
  size_t total = 0;
  for (const std::string& name : edge_scenario_names()) {
    const Log log = simulate_edge(name, kRate);
    EXPECT_EQ(log.name, name);
    EXPECT_TRUE(log.has_truth()) << name;
    ASSERT_FALSE(log.samples.empty());
    const double end = log.samples.back().time + log.sample_period;
    EXPECT_LE(end, 600.0 + 1e-9) << name;
    EXPECT_LE(edge_scenario_window(name).end, end + 1e-9) << name;
    total += log.samples.size();
  }
  EXPECT_LT(total, 100000u);  // the whole set per configuration at 50 Hz
}

TEST(EdgeScenarios, DeterministicForASeed) {
  for (const std::string name : {"edge_sensor_saturation", "edge_stuck_gyro"}) {
    const Log a = simulate_edge(name, kRate, 7), b = simulate_edge(name, kRate, 7), c = simulate_edge(name, kRate, 8);
    ASSERT_EQ(a.samples.size(), b.samples.size());
    bool differs = false;
    for (size_t k = 0; k < a.samples.size(); ++k) {
      ASSERT_EQ(*a.samples[k].gyro, *b.samples[k].gyro) << name << " sample " << k;
      ASSERT_EQ(*a.samples[k].mag, *b.samples[k].mag) << name << " sample " << k;
      differs = differs || *a.samples[k].accel != *c.samples[k].accel;
    }
    EXPECT_TRUE(differs) << name << ": the seed changes nothing";
  }
}

TEST(EdgeScenarios, PitchLoopPassesBothPolesAndRestsAfter) {
  const Log log = simulate_edge("edge_pitch_loop", kRate);
  const EdgeWindow w = edge_scenario_window("edge_pitch_loop");
  double max_pitch = -90, min_pitch = 90, min_down_z = 1;
  for (const LogSample& s : log.samples) {
    max_pitch = std::max(max_pitch, truth_pitch_deg(*s.truth));
    min_pitch = std::min(min_pitch, truth_pitch_deg(*s.truth));
    min_down_z = std::min(min_down_z, dcm_from_quat(*s.truth)(2, 2));  // -1: inverted
  }
  EXPECT_GT(max_pitch, 89.0);
  EXPECT_LT(min_pitch, -89.0);
  EXPECT_LT(min_down_z, -0.999);
  // Back at the starting attitude and at rest for at least 10 s after the loop.
  EXPECT_LT(rotation_angle_between(*log.samples.front().truth, *log.samples.back().truth), 1e-9);
  EXPECT_GE(log.samples.back().time - w.end, 10.0);
  for (size_t k = 1; k < log.samples.size(); ++k)
    if (!in_window(log.samples[k].time, w) && !in_window(log.samples[k - 1].time, w)) {
      ASSERT_LT(truth_rate_dps(log, k), 1e-9) << "sample " << k;
    }
}

TEST(EdgeScenarios, FullScaleRateReachesTheRangeOnEveryAxisWithoutClipping) {
  const Log log = simulate_edge("edge_full_scale_rate", kRate);
  for (int axis = 0; axis < 3; ++axis) {
    double lo = 0, hi = 0;
    for (const LogSample& s : log.samples) {
      lo = std::min(lo, (*s.gyro)(axis) * kRadToDeg);
      hi = std::max(hi, (*s.gyro)(axis) * kRadToDeg);
    }
    EXPECT_GT(hi, 0.95 * 300.0) << "axis " << axis;
    EXPECT_LT(lo, -0.95 * 300.0) << "axis " << axis;
    // Below the range by more than an LSB (0.05 deg/s): the sensor model's own clamp at
    // full scale would read 300 deg/s, a count the quantizer does not flag.
    EXPECT_LT(std::max(hi, -lo), 300.0 - 0.05) << "axis " << axis;
  }
  const QuantizedLog q = quantize(log, fifty_hz_sensor());
  EXPECT_EQ(q.saturations.total(), 0u);
}

TEST(EdgeScenarios, SaturationClipsGyroAndAccelCounts) {
  const Log log = simulate_edge("edge_sensor_saturation", kRate);
  double peak_rate = 0, peak_accel = 0;
  for (size_t k = 1; k < log.samples.size(); ++k) {
    peak_rate = std::max(peak_rate, truth_rate_dps(log, k));
    peak_accel = std::max(peak_accel, log.samples[k].accel->norm() / 9.80665);
  }
  EXPECT_GT(peak_rate, 440.0);   // 1.5 x the 300 deg/s range
  EXPECT_GT(peak_accel, 20.0);   // the 18 g range
  const QuantizedLog q = quantize(log, fifty_hz_sensor());
  EXPECT_GT(q.saturations.gyro[2], 0u);   // the yaw spin
  EXPECT_GT(q.saturations.accel[0], 0u);  // the shake along north = body x
  // Nothing clips outside the event.
  const EdgeWindow w = edge_scenario_window("edge_sensor_saturation");
  for (size_t k = 0; k < q.inputs.size(); ++k)
    if (!in_window(q.time[k], w)) {
      ASSERT_LT(std::abs(q.inputs[k].gyro[2]), 6000) << "sample " << k;
    }
}

TEST(EdgeScenarios, GpsLossHasNoValidFixForSixtySecondsWhileFlying) {
  const Log log = simulate_edge("edge_gps_loss", kRate);
  const EdgeWindow w = edge_scenario_window("edge_gps_loss");
  EXPECT_DOUBLE_EQ(w.end - w.start, 60.0);
  double last_valid_before = -1, first_valid_after = 1e9;
  size_t records_inside = 0;
  for (const LogSample& s : log.samples) {
    if (!s.gps) continue;
    if (in_window(s.time, w)) {
      ++records_inside;
      ASSERT_FALSE(s.gps->valid) << "valid fix at " << s.time;
    } else if (s.gps->valid) {
      if (s.time < w.start) last_valid_before = s.time;
      if (s.time >= w.end) first_valid_after = std::min(first_valid_after, s.time);
      if (s.time > w.start - 5.0) {
        EXPECT_GT(s.gps->speed_mps, 10.0);  // airborne, not on the runway
      }
    }
  }
  EXPECT_GE(records_inside, 59u);  // the receiver still talks (RMC status 'V')
  EXPECT_GT(last_valid_before, w.start - 1.5);
  EXPECT_LT(first_valid_after, w.end + 1.5);
}

TEST(EdgeScenarios, StandstillIsLongAndStill) {
  const Log log = simulate_edge("edge_standstill", kRate);
  EXPECT_GE(log.samples.size(), static_cast<size_t>(600 * kRate));
  for (const LogSample& s : log.samples)
    ASSERT_LT(rotation_angle_between(*s.truth, *log.samples.front().truth), 1e-12);
}

TEST(EdgeScenarios, MagneticDisturbanceAddsTheStatedOffsetOnlyInItsWindow) {
  const Log log = simulate_edge("edge_magnetic_disturbance", kRate);
  const EdgeWindow w = edge_scenario_window("edge_magnetic_disturbance");
  Vec3 before = Vec3::Zero(), during = Vec3::Zero(), after = Vec3::Zero();
  int n_before = 0, n_during = 0, n_after = 0;
  for (const LogSample& s : log.samples) {
    if (s.time < w.start - 1e-9) {
      before += *s.mag;
      ++n_before;
    } else if (in_window(s.time, w)) {
      during += *s.mag;
      ++n_during;
    } else {
      after += *s.mag;
      ++n_after;
    }
  }
  // Means over >= 1000 samples: the 0.25 uT noise averages below 0.02 uT.
  const Vec3 offset = during / n_during - before / n_before;
  EXPECT_LT((offset - Vec3(0, 20, 0)).norm(), 0.1) << offset.transpose();
  EXPECT_LT((after / n_after - before / n_before).norm(), 0.1);
  // Level at true heading 30 deg, declination 5 deg east: the body reads the horizontal
  // field H = 47 cos 56 deg uT at magnetic heading 25 deg as [H cos 25, -H sin 25]; the
  // offset turns that heading to atan2(-(-H sin 25 + 20), H cos 25), 45.4 deg less.
  const double h = 47.0 * std::cos(56.0 * kDegToRad), psi = 25.0 * kDegToRad;
  const double expected_turn = (psi - std::atan2(h * std::sin(psi) - 20.0, h * std::cos(psi))) * kRadToDeg;
  const auto heading = [](const Vec3& m) { return std::atan2(-m.y(), m.x()) * kRadToDeg; };
  EXPECT_NEAR(heading(before / n_before) - heading(during / n_during), expected_turn, 0.1);
  EXPECT_NEAR(expected_turn, 45.4, 0.1);
}

TEST(EdgeScenarios, StuckGyroHoldsOneValueWhileTheCarMoves) {
  const Log log = simulate_edge("edge_stuck_gyro", kRate);
  const EdgeWindow w = edge_scenario_window("edge_stuck_gyro");
  std::optional<Vec3> held;
  double truth_departure = 0;
  bool varied_before = false;
  for (size_t k = 1; k < log.samples.size(); ++k) {
    const LogSample& s = log.samples[k];
    if (!in_window(s.time, w)) {
      varied_before = varied_before || *s.gyro != *log.samples[k - 1].gyro;
      continue;
    }
    if (!held) held = *s.gyro;
    ASSERT_EQ(*s.gyro, *held) << "sample " << k;
    truth_departure = std::max(truth_departure, std::abs(truth_rate_dps(log, k) - held->norm() * kRadToDeg));
  }
  EXPECT_TRUE(varied_before);
  EXPECT_GT(truth_departure, 1.0);  // the truth keeps turning; the stuck gyro does not
}

TEST(EdgeScenarios, ZeroTriadsReadZeroAndStayValid) {
  for (const auto& [name, triad] : {std::pair{"edge_zero_accel", &LogSample::accel}, std::pair{"edge_zero_mag", &LogSample::mag}}) {
    const Log log = simulate_edge(name, kRate);
    const EdgeWindow w = edge_scenario_window(name);
    size_t zeros = 0;
    for (const LogSample& s : log.samples) {
      ASSERT_TRUE((s.*triad).has_value()) << name;
      if (in_window(s.time, w)) {
        ASSERT_TRUE((s.*triad)->isZero(0.0)) << name << " at " << s.time;
        ++zeros;
      } else {
        ASSERT_GT((s.*triad)->norm(), 5.0) << name << " at " << s.time;  // g or the Earth field
      }
    }
    EXPECT_EQ(zeros, static_cast<size_t>((w.end - w.start) * kRate));
  }
}
