// One of the four reference estimators (MPO or EKF, quaternion or Euler form), following
// the step contract of DESIGN.md 5.2 exactly as the generated code will:
//   y(k) from the integer inputs, gain at x(k) and w(k),
//   x(k+1) = f(x(k), w(k)) + L_o (y(k) - h(x(k))),
// and the output after processing sample k is x(k+1) (compared with truth at k).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "model/config/config.hpp"
#include "model/estimators/ekf_gain.hpp"
#include "model/estimators/mpo_gain.hpp"
#include "model/estimators/vector_observer.hpp"
#include "model/log/sensor_counts.hpp"
#include "model/measurements/measurement.hpp"

namespace mpo {

struct StepDiagnostics {
  Measurement measurement;
  MatX F_d;                        // transition at x(k), w(k)
  MatX L_o;                        // observer gain (n x p)
  MatX H_active;                   // H with skipped channels zeroed
  double spectral_radius = 0.0;    // DESIGN.md 5.6 (only when enabled)
  bool gyro_held = false;          // the gyro was invalid: predicted on the last good sample
};

class AttitudeEstimator {
 public:
  explicit AttitudeEstimator(const EstimatorConfig& config);

  // Alignment at rest from one sample (eq. 65-67 corrected).
  void init(const SensorCounts& first);
  // An explicit initial attitude (tests, injected initial errors).
  void init(const Quat& attitude);

  void step(const SensorCounts& counts);

  Quat attitude() const;  // x after the last step, as a unit quaternion
  Euler euler() const;
  const StepDiagnostics& diagnostics() const { return diagnostics_; }
  // The projected closed-loop spectral radius costs an eigen-decomposition per step.
  void enable_spectral_radius(bool on) { spectral_radius_enabled_ = on; }
  const EstimatorConfig& config() const { return config_; }
  // The gyro-bias estimate of a form with bias states ([mpo] or [ekf] bias, issue 6), else zero.
  const Vec3& bias() const { return b_; }
  // The vector observation model's estimator (config.model == vector), else null.
  const VectorObserver* vector_observer() const { return vector_ ? &*vector_ : nullptr; }

  // The reference's own sensitivity (issue 17): its continuous estimate, named as the
  // generated step names those state words (q1..q4, or phi, theta, psi; bias_x..z with bias
  // states; accel_lp_x..z for the vector model), in SI units. Discrete states (counters,
  // GPS engagement) and the EKF's covariance are not among them: P weighs the correction
  // and reaches the attitude only through the gain.
  const std::vector<std::string>& continuous_state_names() const { return continuous_state_names_; }
  // Adds delta (in continuous_state_names' order) to those states. The quaternion is then
  // renormalized, as eq. 7 keeps it, and the Euler pitch held within its limit.
  void perturb_continuous_state(const std::vector<double>& delta);

 private:
  GainProblem gain_problem(const MatX& F_d, const MatX& G_d, const Measurement& m) const;
  void correct_bias(const MatX& L_o, const VecX& innovation);
  MatX gain(const GainProblem& problem);
  void step_quaternion(const Vec3& w, const Measurement& m);
  void step_euler(const Vec3& w, const Measurement& m);
  double spectral_radius(const MatX& F_d, const MatX& L_o, const MatX& H, const Quat* prediction) const;
  void make_ekf();
  std::vector<std::string> make_continuous_state_names() const;

  EstimatorConfig config_;
  MeasurementBuilder builder_;
  std::optional<MpoGain> mpo_;
  std::optional<EkfGain> ekf_;
  std::optional<VectorObserver> vector_;  // issue 6: replaces the paper's y, gain and update
  Quat q_ = Quat(1, 0, 0, 0);  // quaternion form state
  Euler x_;                    // Euler form state
  Vec3 last_good_gyro_ = Vec3::Zero();
  Vec3 b_ = Vec3::Zero();      // gyro bias, body, rad/s (forms with bias states)
  bool spectral_radius_enabled_ = false;
  std::vector<std::string> continuous_state_names_;  // fixed by the configuration
  StepDiagnostics diagnostics_;
};

}  // namespace mpo
