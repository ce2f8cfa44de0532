// Rotations (eq. 1, 10-14) against independent answers: elementary rotation products,
// unit-norm and cross-formula agreement, and rotation (not angle) comparison near +-90 deg.
#include <gtest/gtest.h>

#include <cmath>

#include "model/rotations/rotations.hpp"

using namespace mpo;

namespace {

Mat3 rot_x(double a) { Mat3 m; m << 1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a); return m; }
Mat3 rot_y(double a) { Mat3 m; m << std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a); return m; }
Mat3 rot_z(double a) { Mat3 m; m << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1; return m; }

std::vector<Euler> attitude_grid() {
  std::vector<Euler> grid;
  const std::vector<double> pitches{-90.0, -89.995, -89.99, -60.0, -10.0, 0.0, 25.0, 89.99, 89.995, 90.0};
  for (double roll = -180.0; roll < 180.0; roll += 37.0)
    for (double pitch : pitches)
      for (double yaw = -175.0; yaw <= 180.0; yaw += 41.0)
        grid.push_back(Euler{roll * kDegToRad, pitch * kDegToRad, yaw * kDegToRad});
  return grid;
}

}  // namespace

TEST(Rotations, Eq1IsRzRyRx) {
  for (const Euler& e : attitude_grid()) {
    const Mat3 expected = rot_z(e.yaw) * rot_y(e.pitch) * rot_x(e.roll);
    EXPECT_LT((dcm_from_euler(e) - expected).norm(), 1e-14);
  }
}

TEST(Rotations, CorrectedEq12IsUnitAndAgreesWithEq10) {
  for (const Euler& e : attitude_grid()) {
    const Quat q = quat_from_euler(e);
    EXPECT_NEAR(q.norm(), 1.0, 1e-15);
    EXPECT_LT((dcm_from_quat(q) - dcm_from_euler(e)).norm(), 1e-14);
  }
}

TEST(Rotations, PrintedEq12WouldFail) {
  // The erratum matters: with the printed plus sign q4 is wrong and the norm is not 1.
  const Euler e{0.4, 0.3, 0.2};
  const double cf = std::cos(0.2), sf = std::sin(0.2), ct = std::cos(0.15), st = std::sin(0.15);
  const double cp = std::cos(0.1), sp = std::sin(0.1);
  const double printed_q4 = cf * ct * sp + sf * st * cp;
  EXPECT_GT(std::abs(printed_q4 - quat_from_euler(e)(3)), 1e-3);
}

TEST(Rotations, QuaternionFromDcmRoundTripsIncludingSmallQ1) {
  for (const Euler& e : attitude_grid()) {
    const Mat3 c = dcm_from_euler(e);
    const Quat q = quat_from_dcm(c);
    EXPECT_NEAR(q.norm(), 1.0, 1e-15);
    EXPECT_LT((dcm_from_quat(q) - c).norm(), 1e-14);
  }
  // q1 = 0 exactly: a 180 deg turn about x, y, z and a skew axis.
  for (const Vec3& axis : {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1), Vec3(1, -2, 3).normalized()}) {
    const Quat q = quat_from_rotation_vector(kPi * axis);
    const Quat back = quat_from_dcm(dcm_from_quat(q));
    EXPECT_LT(rotation_angle_between(back, q), 1e-7);
    EXPECT_LT((dcm_from_quat(back) - dcm_from_quat(q)).norm(), 1e-14);
  }
}

TEST(Rotations, EulerFromDcmRoundTripsAndIsRotationExactInTheSingularBand) {
  const double band = 0.011 * kDegToRad;  // pitch within 0.01 deg of +-90 is treated by eq. 14
  for (const Euler& e : attitude_grid()) {
    const Mat3 c = dcm_from_euler(e);
    const Euler back = euler_from_dcm(c, e.roll, band);
    if (std::abs(std::abs(e.pitch) - 0.5 * kPi) > band) {
      EXPECT_NEAR(back.pitch, e.pitch, 1e-9);
      EXPECT_LT((dcm_from_euler(back) - c).norm(), 1e-12);
    } else {
      // Inside the band only psi -+ phi is observable: compare rotations, not angles.
      EXPECT_LT((dcm_from_euler(back) - c).norm(), 3e-4) << e.roll << " " << e.pitch << " " << e.yaw;
      EXPECT_DOUBLE_EQ(back.roll, e.roll);  // eq. 14: roll held
    }
  }
}

TEST(Rotations, QuaternionProductComposesRotations) {
  const Quat a = quat_from_euler(Euler{0.1, 0.2, 0.3});
  const Quat b = quat_from_euler(Euler{-0.5, 0.4, 2.0});
  EXPECT_LT((dcm_from_quat(quat_multiply(a, b)) - dcm_from_quat(a) * dcm_from_quat(b)).norm(), 1e-14);
  EXPECT_LT((quat_multiply(a, quat_conjugate(a)) - Quat(1, 0, 0, 0)).norm(), 1e-15);
}

// Issue 17 measures the reference against itself at one LSB (1e-9 rad and below): the
// angle between two attitudes keeps its relative precision there, where 2 acos(a.b)
// returns 0 or 2e-8 rad (a.b rounds to 1). Known answers: a turn by theta about any axis,
// and the same from -q; pi at the far end.
TEST(Rotations, AngleBetweenIsExactForTinyAndLargeTurns) {
  const Quat q = quat_from_rotation_vector(Vec3(0.3, -1.1, 0.7));
  for (const double theta : {1e-12, 1e-9, 3e-8, 1e-3, 1.0, 3.0}) {
    const Quat turned = quat_multiply(q, quat_from_rotation_vector(theta * Vec3(1, 2, -2).normalized()));
    EXPECT_NEAR(rotation_angle_between(q, turned), theta, 1e-15 + 1e-12 * theta) << theta;
    EXPECT_NEAR(rotation_angle_between(q, Quat(-turned)), theta, 1e-15 + 1e-12 * theta) << theta;
  }
  EXPECT_NEAR(rotation_angle_between(Quat(1, 0, 0, 0), Quat(0, 0, 1, 0)), kPi, 1e-15);
  EXPECT_EQ(rotation_angle_between(q, q), 0.0);
}
