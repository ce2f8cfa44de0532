#include "model/simulator/edge_scenarios.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>

#include "model/rotations/rotations.hpp"
#include "model/simulator/profile.hpp"
#include "model/simulator/scenario.hpp"

namespace mpo {

namespace {

// The peak slope of the smootherstep S(u) = 10u^3 - 15u^4 + 6u^5 (at u = 1/2): a
// transition of A over D peaks at a rate of 15/8 A / D (profile.hpp).
constexpr double kSmootherstepPeak = 15.0 / 8.0;
constexpr double kGyroFullScaleDps = 300.0;  // ADIS16407 range setting (model/presets [sensor])
constexpr double kAccelFullScaleG = 18.0;    // ADIS16407 accelerometer range
constexpr double kG0 = 9.80665;
const Vec3 kAxes[3] = {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};

// edge_pitch_loop: a full loop about body y, at rest before and after.
constexpr double kLoopStart = 20.0, kLoopDuration = 12.0, kLoopLength = 80.0;
// edge_full_scale_rate: per axis, +720 deg then back, peaking at 97 % of the range (so the
// 0.3 % scale, 0.1 % FS nonlinearity and 0.1 deg/s bias stay inside it, README.md).
constexpr double kFullScaleFraction = 0.97, kLegAngleDeg = 720.0;
constexpr double kLegsStart = 10.0, kLegHold = 1.0, kAxisSpacing = 13.0, kFullScaleLength = 70.0;
// edge_sensor_saturation: a 25 g shake along north between two GPS epochs, then a yaw spin
// peaking at 1.5 times the gyro range; at rest after, long enough to recover.
constexpr double kShakeStart = 10.2, kShakeCycles = 3.0, kShakeHz = 5.0, kShakePeakG = 25.0;
static_assert(kShakePeakG > kAccelFullScaleG, "the shake must exceed the accelerometer range");
constexpr double kSpinStart = 20.0, kSpinAngleDeg = 360.0, kSpinPeakFactor = 1.5, kSaturationLength = 90.0;
// edge_gps_loss: the uav flight cut to 180 s, no valid fix for 60 s while airborne.
constexpr double kGpsLossStart = 60.0, kGpsLossEnd = 120.0, kGpsLossLength = 180.0;
constexpr double kStandstillLength = 600.0;
// edge_magnetic_disturbance: a 20 uT offset along body y (a magnet beside the sensor);
// the site's horizontal field is 26.3 uT, so the magnetic heading turns by 45.4 deg at
// this heading (at most asin(20 / 26.3) = 49.5 deg at any heading).
constexpr double kDisturbanceStart = 40.0, kDisturbanceEnd = 60.0, kDisturbanceLength = 120.0;
const Vec3 kDisturbanceUt(0.0, 20.0, 0.0);
// edge_stuck_gyro: the ground drive cut to 120 s, the gyro holding its value from 60 s on.
constexpr double kStuckStart = 60.0, kStuckLength = 120.0;
// edge_zero_accel / edge_zero_mag: at rest, the triad reads [0 0 0] (still valid) from 20 s.
constexpr double kZeroStart = 20.0, kZeroLength = 60.0;
constexpr double kRestHeadingDeg = 30.0;

double leg_duration() { return kSmootherstepPeak * kLegAngleDeg / (kFullScaleFraction * kGyroFullScaleDps); }
double spin_duration() { return kSmootherstepPeak * kSpinAngleDeg / (kSpinPeakFactor * kGyroFullScaleDps); }
double shake_end() { return kShakeStart + kShakeCycles / kShakeHz; }
double legs_end() { return kLegsStart + 2.0 * kAxisSpacing + 2.0 * leg_duration() + kLegHold; }

ScenarioOptions base_options(const std::string& scenario, double rate, uint64_t seed, double duration) {
  ScenarioOptions o;
  o.name = scenario;
  o.sample_rate_hz = rate;
  o.seed = seed;
  o.duration_s = duration;
  o.attitude.yaw = kRestHeadingDeg * kDegToRad;
  // Turn-on biases calibrated out (README.md): the accelerometer's 0.02 g alone leaves a
  // 2 deg attitude floor that would hide what each scenario exercises. Everything else
  // (noise, bias instability, scale, nonlinearity, iron, GPS noise) stays on.
  o.sensors.gyro.initial_bias_sigma = 0.0;
  o.sensors.accel.initial_bias_sigma = 0.0;
  return o;
}

// First sample at or after time t (sample k is at k T).
size_t sample_at(const Log& log, double t) {
  const double k = std::ceil(t / log.sample_period - 1e-9);
  return std::min(log.samples.size(), static_cast<size_t>(std::max(0.0, k)));
}

// Applies `change` to one triad of every sample in [start, end).
void edit_triad(Log& log, std::optional<Vec3> LogSample::*triad, double start, double end,
                const std::function<void(Vec3&)>& change) {
  for (size_t k = sample_at(log, start); k < sample_at(log, end); ++k)
    if (log.samples[k].*triad) change(*(log.samples[k].*triad));
}

Log named(Log log, const std::string& name) {
  log.name = name;
  log.source = "scenario:" + name;
  return log;
}

// A rotation about each body axis in turn (only one angle moves at a time), from q0.
Trajectory body_axis_rotations(const Quat& q0, const SmoothProfile (&angle)[3]) {
  return [q0, angle](double t) {
    PoseState p;
    p.q = q0;
    for (int i = 0; i < 3; ++i) p.q = quat_multiply(p.q, quat_from_rotation_vector(angle[i].value(t) * kAxes[i]));
    return p;
  };
}

Log pitch_loop(double rate, uint64_t seed) {
  SmoothProfile angle[3];
  angle[1].transition(kLoopStart, kLoopDuration, 2.0 * kPi);
  const Quat q0 = quat_from_euler(Euler{0.0, 0.0, kRestHeadingDeg * kDegToRad});
  ScenarioOptions o = base_options("static", rate, seed, kLoopLength);
  // The accelerometer's bias instability (0.05 m/s^2) off as well: its 3-sigma tilt and the
  // heading it drags along reach 1.4 deg, and issue 4 asks for 1 deg after the loop.
  o.sensors.accel.bias_instability = 0.0;
  return simulate_along(o, body_axis_rotations(q0, angle));
}

Log full_scale_rate(double rate, uint64_t seed) {
  SmoothProfile angle[3];
  const double d = leg_duration();
  for (int i = 0; i < 3; ++i) {
    const double start = kLegsStart + i * kAxisSpacing;
    angle[i].transition(start, d, kLegAngleDeg * kDegToRad);
    angle[i].transition(start + d + kLegHold, d, 0.0);
  }
  const Quat q0 = quat_from_euler(Euler{0.0, 0.0, kRestHeadingDeg * kDegToRad});
  return simulate_along(base_options("static", rate, seed, kFullScaleLength), body_axis_rotations(q0, angle));
}

// The shake's velocity north, V sin(w (t - t0)) over whole cycles, and its derivative.
void shake(double t, PoseState& p) {
  if (t < kShakeStart || t >= shake_end()) return;
  const double w = 2.0 * kPi * kShakeHz;
  const double v = kShakePeakG * kG0 / w;
  p.velocity.x() = v * std::sin(w * (t - kShakeStart));
  p.acceleration.x() = v * w * std::cos(w * (t - kShakeStart));
}

Log sensor_saturation(double rate, uint64_t seed) {
  const auto yaw = std::make_shared<SmoothProfile>();
  yaw->transition(kSpinStart, spin_duration(), kSpinAngleDeg * kDegToRad);
  Trajectory trajectory = [yaw](double t) {
    PoseState p;
    p.q = quat_from_rotation_vector(yaw->value(t) * Vec3::UnitZ());
    shake(t, p);
    return p;
  };
  ScenarioOptions o = base_options("static", rate, seed, kSaturationLength);
  // The sensor model's own clamp (and the nonlinearity tied to it) off: the quantizer's
  // count range is then what clips, and its saturation counters see it.
  for (TriadErrorParams* triad : {&o.sensors.gyro, &o.sensors.accel}) {
    triad->full_scale = std::numeric_limits<double>::infinity();
    triad->nonlinearity = 0.0;
  }
  return simulate_along(o, trajectory);
}

Log gps_loss(double rate, uint64_t seed) {
  ScenarioOptions o = base_options("uav", rate, seed, kGpsLossLength);
  o.gps.dropouts.push_back(TimeWindow{kGpsLossStart, kGpsLossEnd});
  return simulate(o);
}

Log standstill(double rate, uint64_t seed) { return simulate(base_options("static", rate, seed, kStandstillLength)); }

Log magnetic_disturbance(double rate, uint64_t seed) {
  Log log = simulate(base_options("static", rate, seed, kDisturbanceLength));
  edit_triad(log, &LogSample::mag, kDisturbanceStart, kDisturbanceEnd, [](Vec3& m) { m += kDisturbanceUt; });
  return log;
}

Log stuck_gyro(double rate, uint64_t seed) {
  Log log = simulate(base_options("ground", rate, seed, kStuckLength));
  const size_t k0 = sample_at(log, kStuckStart);
  const Vec3 held = *log.samples.at(k0).gyro;
  edit_triad(log, &LogSample::gyro, kStuckStart, kStuckLength, [&held](Vec3& g) { g = held; });
  return log;
}

Log zero_triad(std::optional<Vec3> LogSample::*triad, double rate, uint64_t seed) {
  Log log = simulate(base_options("static", rate, seed, kZeroLength));
  edit_triad(log, triad, kZeroStart, kZeroLength, [](Vec3& v) { v.setZero(); });
  return log;
}

struct EdgeScenario {
  const char* name;
  const char* description;
  EdgeWindow window;
  std::function<Log(double, uint64_t)> simulate;
};

const std::vector<EdgeScenario>& scenarios() {
  static const std::vector<EdgeScenario> all = {
      {"edge_pitch_loop", "a full 360 deg loop about body y (pitch through +90, inverted, -90 deg) in 12 s, at rest 48 s after",
       {kLoopStart, kLoopStart + kLoopDuration}, pitch_loop},
      {"edge_full_scale_rate", "+720 deg and back about body x, y, z in turn, peaking at 97 % of the gyro's +-300 deg/s range",
       {kLegsStart, legs_end()}, full_scale_rate},
      {"edge_sensor_saturation", "a 25 g shake (accelerometer range 18 g), then a yaw spin peaking at 450 deg/s (range 300): counts clip",
       {kShakeStart, kSpinStart + spin_duration()}, sensor_saturation},
      {"edge_gps_loss", "the uav flight cut to 180 s, no valid GPS fix from 60 s to 120 s while airborne",
       {kGpsLossStart, kGpsLossEnd}, gps_loss},
      {"edge_standstill", "600 s at rest, level, heading 30 deg: gyro bias drift against the corrections",
       {0.0, kStandstillLength}, standstill},
      {"edge_magnetic_disturbance", "at rest; a 20 uT body-y field offset from 40 s to 60 s turns the magnetic heading by 45 deg",
       {kDisturbanceStart, kDisturbanceEnd}, magnetic_disturbance},
      {"edge_stuck_gyro", "the ground drive cut to 120 s, the gyro holding its 60 s reading to the end",
       {kStuckStart, kStuckLength}, stuck_gyro},
      {"edge_zero_accel", "at rest; the accelerometer reads [0 0 0] (still valid) from 20 s to the end",
       {kZeroStart, kZeroLength}, [](double r, uint64_t s) { return zero_triad(&LogSample::accel, r, s); }},
      {"edge_zero_mag", "at rest; the magnetometer reads [0 0 0] (still valid) from 20 s to the end",
       {kZeroStart, kZeroLength}, [](double r, uint64_t s) { return zero_triad(&LogSample::mag, r, s); }},
  };
  return all;
}

const EdgeScenario& find(const std::string& name) {
  for (const EdgeScenario& s : scenarios())
    if (name == s.name) return s;
  std::string valid;
  for (const EdgeScenario& s : scenarios()) valid += std::string(valid.empty() ? "" : ", ") + s.name;
  throw std::invalid_argument("unknown edge scenario '" + name + "', expected one of " + valid);
}

}  // namespace

std::vector<std::string> edge_scenario_names() {
  std::vector<std::string> names;
  for (const EdgeScenario& s : scenarios()) names.emplace_back(s.name);
  return names;
}

bool is_edge_scenario(const std::string& name) {
  const auto& all = scenarios();
  return std::any_of(all.begin(), all.end(), [&name](const EdgeScenario& s) { return name == s.name; });
}

std::string edge_scenario_description(const std::string& name) { return find(name).description; }

EdgeWindow edge_scenario_window(const std::string& name) { return find(name).window; }

Log simulate_edge(const std::string& name, double sample_rate_hz, uint64_t seed) {
  return named(find(name).simulate(sample_rate_hz, seed), name);
}

}  // namespace mpo
