#include "model/simulator/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "model/rotations/rotations.hpp"
#include "model/simulator/fixed_wing.hpp"
#include "model/simulator/ground_vehicle.hpp"
#include "model/simulator/tumble.hpp"

namespace mpo {

namespace {

constexpr double kMaxSamples = 2.0e7;  // about 110 h at 50 Hz: beyond that, a typo

[[noreturn]] void reject(const std::string& option, const std::string& expected, double got) {
  std::ostringstream s;
  s << "ScenarioOptions." << option << ": expected " << expected << ", got " << got;
  throw std::invalid_argument(s.str());
}

void require_non_negative(const std::string& option, double v) {
  if (!std::isfinite(v) || v < 0.0) reject(option, "a finite value >= 0", v);
}
void require_positive(const std::string& option, double v) {
  if (!std::isfinite(v) || v <= 0.0) reject(option, "a finite value > 0", v);
}
void require_finite(const std::string& option, const Vec3& v) {
  for (int i = 0; i < 3; ++i)
    if (!std::isfinite(v(i))) reject(option + "[" + std::to_string(i) + "]", "a finite value", v(i));
}

void validate_triad(const std::string& name, const TriadErrorParams& p) {
  require_non_negative(name + ".noise_density", p.noise_density);
  require_non_negative(name + ".bias_instability", p.bias_instability);
  require_positive(name + ".bias_correlation_time", p.bias_correlation_time);
  require_non_negative(name + ".initial_bias_sigma", p.initial_bias_sigma);
  require_non_negative(name + ".scale_factor_sigma", p.scale_factor_sigma);
  require_non_negative(name + ".nonlinearity", p.nonlinearity);
  if (std::isnan(p.full_scale) || !(p.full_scale > 0.0)) reject(name + ".full_scale", "a value > 0 (or infinity)", p.full_scale);
  require_non_negative(name + ".lsb", p.lsb);
}

void validate_iron(const MagnetometerIron& iron) {
  require_finite("sensors.iron.hard_iron", iron.hard_iron);
  const Mat3& s = iron.soft_iron;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      const std::string entry = "sensors.iron.soft_iron(" + std::to_string(r) + "," + std::to_string(c) + ")";
      if (!std::isfinite(s(r, c))) reject(entry, "a finite value", s(r, c));
      if (std::abs(s(r, c) - s(c, r)) > 1e-12) reject(entry, "a symmetric matrix, entry equal to its transpose's", s(r, c));
    }
  const double smallest = Eigen::SelfAdjointEigenSolver<Mat3>(s).eigenvalues().minCoeff();
  if (!(smallest > 0.0)) reject("sensors.iron.soft_iron", "a positive definite matrix, smallest eigenvalue", smallest);
}

void validate_gps(const GpsParams& g, double sample_rate_hz) {
  require_positive("gps.rate_hz", g.rate_hz);
  if (g.rate_hz > sample_rate_hz) reject("gps.rate_hz", "at most sample_rate_hz", g.rate_hz);
  require_non_negative("gps.latency_s", g.latency_s);
  require_non_negative("gps.first_epoch_s", g.first_epoch_s);
  require_non_negative("gps.velocity_noise", g.velocity_noise);
  require_non_negative("gps.vertical_velocity_noise", g.vertical_velocity_noise);
  for (size_t i = 0; i < g.dropouts.size(); ++i) {
    const std::string w = "gps.dropouts[" + std::to_string(i) + "]";
    if (!std::isfinite(g.dropouts[i].start)) reject(w + ".start", "a finite value", g.dropouts[i].start);
    if (!std::isfinite(g.dropouts[i].end) || !(g.dropouts[i].end > g.dropouts[i].start))
      reject(w + ".end", "a finite value > start", g.dropouts[i].end);
  }
}

double default_duration(const std::string& name) {
  if (name == "ground") return 1200.0;
  if (name == "uav") return 1800.0;
  if (name == "ground_tumble") return 240.0;  // four minutes cover the sphere (tumble.hpp)
  return 30.0;  // static, constant_rate
}

Trajectory trajectory_for(const ScenarioOptions& o) {
  if (o.name == "ground") {
    const auto plan = std::make_shared<GroundVehiclePlan>(town_drive_plan(o.seed));
    return [plan](double t) { return ground_vehicle_pose(*plan, t); };
  }
  if (o.name == "uav") {
    const auto plan = std::make_shared<FixedWingPlan>(test_flight_plan(o.seed, o.gravity));
    return [plan](double t) { return fixed_wing_pose(*plan, t); };
  }
  if (o.name == "ground_tumble") return tumble_trajectory();
  const Quat q0 = quat_from_euler(o.attitude);
  if (o.name == "static") {
    return [q0](double) {
      PoseState p;
      p.q = q0;
      return p;
    };
  }
  // constant_rate: q(t) = q0 * exp(t w / 2), turning on the spot.
  const Vec3 w = o.body_rate;
  return [q0, w](double t) {
    PoseState p;
    p.q = quat_multiply(q0, quat_from_rotation_vector(w * t));
    return p;
  };
}

// The vehicle's iron (README.md): a car body disturbs the magnetometer more than the
// small UAV's airframe; the bench cases have none.
MagnetometerIron default_iron(const std::string& name) {
  MagnetometerIron iron;
  if (name == "ground" || name == "ground_tumble") {
    iron.hard_iron = Vec3(6.0, -4.0, 9.0);
    iron.soft_iron << 1.04, 0.02, -0.01, 0.02, 0.97, 0.015, -0.01, 0.015, 1.01;
  } else if (name == "uav") {
    iron.hard_iron = Vec3(1.5, -1.0, 2.0);
    iron.soft_iron << 1.01, 0.005, 0.0, 0.005, 0.99, 0.004, 0.0, 0.004, 1.0;
  }
  return iron;
}

size_t sample_count(const ScenarioOptions& o) {
  const double duration = o.duration_s > 0.0 ? o.duration_s : default_duration(o.name);
  return static_cast<size_t>(std::max(1L, std::lround(duration * o.sample_rate_hz)));
}

bool is_moving(const TruthSample& s) {
  return s.velocity.norm() > 0.1 || s.body_rate.norm() > 1.0 * kDegToRad;
}

}  // namespace

std::vector<std::string> scenario_names() { return {"ground", "uav", "static", "constant_rate", "ground_tumble"}; }

void validate(const ScenarioOptions& o) {
  const auto names = scenario_names();
  if (std::find(names.begin(), names.end(), o.name) == names.end())
    throw std::invalid_argument("ScenarioOptions.name: unknown scenario '" + o.name +
                                "', expected one of ground, uav, static, constant_rate, ground_tumble");
  require_positive("sample_rate_hz", o.sample_rate_hz);
  require_non_negative("duration_s", o.duration_s);
  const double duration = o.duration_s > 0.0 ? o.duration_s : default_duration(o.name);
  if (duration * o.sample_rate_hz > kMaxSamples)
    reject("duration_s", "duration_s * sample_rate_hz <= 2e7 samples", o.duration_s);
  require_positive("gravity", o.gravity);
  require_positive("site.total_ut", o.site.total_ut);
  if (!(std::abs(o.site.inclination) <= 0.5 * kPi)) reject("site.inclination", "a value in [-pi/2, pi/2] rad", o.site.inclination);
  if (!std::isfinite(o.site.declination)) reject("site.declination", "a finite value", o.site.declination);
  require_finite("attitude", Vec3(o.attitude.roll, o.attitude.pitch, o.attitude.yaw));
  require_finite("body_rate", o.body_rate);
  validate_triad("sensors.gyro", o.sensors.gyro);
  validate_triad("sensors.accel", o.sensors.accel);
  validate_triad("sensors.mag", o.sensors.mag);
  if (o.sensors.iron) validate_iron(*o.sensors.iron);
  validate_gps(o.gps, o.sample_rate_hz);
}

std::vector<TruthSample> simulate_truth(const ScenarioOptions& o) {
  validate(o);
  return sample_truth(trajectory_for(o), sample_count(o), 1.0 / o.sample_rate_hz, o.gravity);
}

Log simulate(const ScenarioOptions& o) {
  validate(o);
  return simulate_along(o, trajectory_for(o));
}

Log simulate_along(const ScenarioOptions& o, const Trajectory& trajectory) {
  validate(o);
  const std::vector<TruthSample> truth = sample_truth(trajectory, sample_count(o), 1.0 / o.sample_rate_hz, o.gravity);
  const bool real = !o.ideal_sensors;
  const TriadErrorParams none;
  TriadSensor gyro(real ? o.sensors.gyro : none, o.sample_rate_hz, derive_seed(o.seed, 11));
  TriadSensor accel(real ? o.sensors.accel : none, o.sample_rate_hz, derive_seed(o.seed, 12));
  TriadSensor mag(real ? o.sensors.mag : none, o.sample_rate_hz, derive_seed(o.seed, 13));
  const MagnetometerIron iron = real ? o.sensors.iron.value_or(default_iron(o.name)) : MagnetometerIron{};
  const Vec3 field_n = earth_field_ned(o.site);

  Log log;
  log.name = o.name;
  log.source = "scenario:" + o.name;
  log.sample_period = 1.0 / o.sample_rate_hz;
  log.samples.resize(truth.size());
  std::vector<Vec3> velocity(truth.size());
  for (size_t k = 0; k < truth.size(); ++k) {
    const TruthSample& t = truth[k];
    LogSample& s = log.samples[k];
    s.time = t.time;
    s.truth = t.q;
    s.moving = is_moving(t);
    s.gyro = gyro.measure(t.body_rate);
    s.accel = accel.measure(t.specific_force);
    const Vec3 field_b = dcm_from_quat(t.q).transpose() * field_n;
    s.mag = mag.measure(iron.soft_iron * field_b + iron.hard_iron);
    velocity[k] = t.velocity;
  }
  for (const GpsFix& fix : simulate_gps(velocity, o.sample_rate_hz, o.gps, real, derive_seed(o.seed, 14)))
    log.samples[fix.arrival_sample].gps = fix.record;
  return log;
}

}  // namespace mpo
