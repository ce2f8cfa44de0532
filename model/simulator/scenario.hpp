// Deterministic, seeded synthetic scenarios (DESIGN.md 8): the paper's two field tests
// ("ground": test 2, a car in town, 1200 s; "uav": test 1, a fixed-wing flight, 1800 s)
// and two bench cases for unit tests ("static": 30 s at rest; "constant_rate": 30 s of
// rotation at a constant body rate), and "ground_tumble" (240 s: the car's magnetometer
// tumbled in place for a calibration), with ADIS16407 and Garmin GPS 35 error models.
// The result is a Log in SI units (model/log/log.hpp); quantization to sensor counts is
// the quantizer's job. Sensor frame = body frame (identity mounting).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "model/core/types.hpp"
#include "model/log/log.hpp"
#include "model/simulator/magnetic_field.hpp"
#include "model/simulator/sensor_models.hpp"
#include "model/simulator/trajectory.hpp"

namespace mpo {

struct SensorErrorOptions {
  TriadErrorParams gyro = adis16407_gyro_errors();
  TriadErrorParams accel = adis16407_accel_errors();
  TriadErrorParams mag = adis16407_mag_errors();
  std::optional<MagnetometerIron> iron;  // empty: the scenario's vehicle (README.md)
};

struct ScenarioOptions {
  std::string name;                 // one of scenario_names()
  double sample_rate_hz = 50.0;
  uint64_t seed = 1;
  double duration_s = 0.0;          // 0 = scenario default (1200, 1800, 30, 30 s)
  bool ideal_sensors = false;       // every sensor error off (GPS latency stays: it is timing)
  double gravity = 9.80665;         // m/s^2
  MagneticSite site;                // Tabriz by default
  Euler attitude;                   // static: the attitude held; constant_rate: at t = 0
  Vec3 body_rate = Vec3(0.0, 0.0, 10.0 * kDegToRad);  // constant_rate, rad/s
  SensorErrorOptions sensors;
  GpsParams gps;
};

std::vector<std::string> scenario_names();

// Throws std::invalid_argument naming the option ("ScenarioOptions.sample_rate_hz: ...").
void validate(const ScenarioOptions& options);

// The truth on every sample (attitude, body rate, velocity, acceleration, specific force).
std::vector<TruthSample> simulate_truth(const ScenarioOptions& options);

// Truth plus sensors: gyro, accel, mag on every sample, GPS on the samples a fix arrives.
Log simulate(const ScenarioOptions& options);

// The same sensors and GPS along a caller's trajectory instead of the named scenario's
// (model/simulator/edge_scenarios.*): options.name still picks the default iron and
// labels the log, options.duration_s (0: the name's default) sets the length.
Log simulate_along(const ScenarioOptions& options, const Trajectory& trajectory);

}  // namespace mpo
