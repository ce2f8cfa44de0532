// The reference's continuous-state perturbation (issue 17, AttitudeEstimator::
// perturb_continuous_state): the names follow the generated step's state words form by
// form, and each delta lands on exactly the state it names (known answers from the
// definition: q + dq renormalized, x + dx, b + db).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "model/config/config.hpp"
#include "model/estimators/attitude_estimator.hpp"
#include "model/rotations/rotations.hpp"

using namespace mpo;

namespace {

EstimatorConfig config(Form form, bool bias) {
  EstimatorConfig c = load_preset("ground_tuned");
  c.form = form;
  c.mpo.bias = bias;
  c.mpo.Q_bias = 1e-5;
  return c;
}

TEST(StatePerturbation, NamesFollowTheGeneratedStateWords) {
  EXPECT_EQ(AttitudeEstimator(config(Form::quat, false)).continuous_state_names(),
            (std::vector<std::string>{"q1", "q2", "q3", "q4"}));
  EXPECT_EQ(AttitudeEstimator(config(Form::euler, true)).continuous_state_names(),
            (std::vector<std::string>{"phi", "theta", "psi", "bias_x", "bias_y", "bias_z"}));
  EstimatorConfig vector = config(Form::quat, false);
  vector.model = ObservationModel::vector;
  EXPECT_EQ(AttitudeEstimator(vector).continuous_state_names(),
            (std::vector<std::string>{"q1", "q2", "q3", "q4", "bias_x", "bias_y", "bias_z", "accel_lp_x", "accel_lp_y",
                                      "accel_lp_z"}));
}

TEST(StatePerturbation, TheQuaternionMovesByTheDeltaAndIsRenormalized) {
  AttitudeEstimator e(config(Form::quat, true));
  e.init(Quat(1, 0, 0, 0));
  e.perturb_continuous_state({0, 1e-3, 0, 0, 1e-4, -2e-4, 3e-4});
  const Quat q = e.attitude();
  const double norm = std::sqrt(1 + 1e-6);
  EXPECT_NEAR(q(0), 1 / norm, 1e-15);
  EXPECT_NEAR(q(1), 1e-3 / norm, 1e-15);
  EXPECT_EQ(q(2), 0.0);
  EXPECT_EQ(q(3), 0.0);
  EXPECT_EQ(e.bias(), Vec3(1e-4, -2e-4, 3e-4));
}

TEST(StatePerturbation, EulerAnglesMoveByTheDeltaWithinThePitchLimit) {
  AttitudeEstimator e(config(Form::euler, false));
  e.init(quat_from_euler(Euler{0.1, 0.2, 0.3}));
  const Euler before = e.euler();
  e.perturb_continuous_state({1e-6, -2e-6, 3e-6});
  EXPECT_NEAR(e.euler().roll, before.roll + 1e-6, 1e-15);
  EXPECT_NEAR(e.euler().pitch, before.pitch - 2e-6, 1e-15);
  EXPECT_NEAR(e.euler().yaw, before.yaw + 3e-6, 1e-15);
  e.perturb_continuous_state({0, 10.0, 0});  // far past the limit: held at it
  EXPECT_DOUBLE_EQ(e.euler().pitch, e.config().measurement.pitch_limit);
}

TEST(StatePerturbation, AWrongNumberOfDeltasIsRefused) {
  AttitudeEstimator e(config(Form::quat, false));
  e.init(Quat(1, 0, 0, 0));
  EXPECT_THROW(e.perturb_continuous_state({0, 0, 0}), std::invalid_argument);
}

}  // namespace
