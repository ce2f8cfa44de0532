#include "model/rotations/rotations.hpp"

#include <cmath>

#include "model/core/angles.hpp"

namespace mpo {

Mat3 dcm_from_euler(const Euler& e) {
  const double cf = std::cos(e.roll), sf = std::sin(e.roll);
  const double ct = std::cos(e.pitch), st = std::sin(e.pitch);
  const double cp = std::cos(e.yaw), sp = std::sin(e.yaw);
  Mat3 c;
  c << ct * cp, -cf * sp + sf * st * cp, sf * sp + cf * st * cp,
       ct * sp, cf * cp + sf * st * sp, -sf * cp + cf * st * sp,
       -st, sf * ct, cf * ct;
  return c;
}

Mat3 dcm_from_quat(const Quat& q) {
  const double q1 = q(0), q2 = q(1), q3 = q(2), q4 = q(3);
  Mat3 c;
  c << q1 * q1 + q2 * q2 - q3 * q3 - q4 * q4, 2.0 * (q2 * q3 - q1 * q4), 2.0 * (q2 * q4 + q1 * q3),
       2.0 * (q2 * q3 + q1 * q4), q1 * q1 - q2 * q2 + q3 * q3 - q4 * q4, 2.0 * (q3 * q4 - q1 * q2),
       2.0 * (q2 * q4 - q1 * q3), 2.0 * (q3 * q4 + q1 * q2), q1 * q1 - q2 * q2 - q3 * q3 + q4 * q4;
  return c;
}

Quat quat_from_dcm(const Mat3& c) {
  // Eq. 11 divides by 4 q1; when q1 is small use the largest diagonal combination instead.
  const double tr = c.trace();
  const double p1 = 1.0 + tr;
  const double p2 = 1.0 + c(0, 0) - c(1, 1) - c(2, 2);
  const double p3 = 1.0 - c(0, 0) + c(1, 1) - c(2, 2);
  const double p4 = 1.0 - c(0, 0) - c(1, 1) + c(2, 2);
  Quat q;
  if (p1 >= p2 && p1 >= p3 && p1 >= p4) {
    const double q1 = 0.5 * std::sqrt(p1);
    q << q1, (c(2, 1) - c(1, 2)) / (4.0 * q1), (c(0, 2) - c(2, 0)) / (4.0 * q1), (c(1, 0) - c(0, 1)) / (4.0 * q1);
  } else if (p2 >= p3 && p2 >= p4) {
    const double q2 = 0.5 * std::sqrt(p2);
    q << (c(2, 1) - c(1, 2)) / (4.0 * q2), q2, (c(0, 1) + c(1, 0)) / (4.0 * q2), (c(0, 2) + c(2, 0)) / (4.0 * q2);
  } else if (p3 >= p4) {
    const double q3 = 0.5 * std::sqrt(p3);
    q << (c(0, 2) - c(2, 0)) / (4.0 * q3), (c(0, 1) + c(1, 0)) / (4.0 * q3), q3, (c(1, 2) + c(2, 1)) / (4.0 * q3);
  } else {
    const double q4 = 0.5 * std::sqrt(p4);
    q << (c(1, 0) - c(0, 1)) / (4.0 * q4), (c(0, 2) + c(2, 0)) / (4.0 * q4), (c(1, 2) + c(2, 1)) / (4.0 * q4), q4;
  }
  if (q(0) < 0.0) q = -q;
  return q / q.norm();
}

Quat quat_from_euler(const Euler& e) {
  const double cf = std::cos(0.5 * e.roll), sf = std::sin(0.5 * e.roll);
  const double ct = std::cos(0.5 * e.pitch), st = std::sin(0.5 * e.pitch);
  const double cp = std::cos(0.5 * e.yaw), sp = std::sin(0.5 * e.yaw);
  Quat q;
  q << cf * ct * cp + sf * st * sp,
       sf * ct * cp - cf * st * sp,
       cf * st * cp + sf * ct * sp,
       cf * ct * sp - sf * st * cp;  // DESIGN.md 5.1: minus, not the printed plus
  return q;
}

Euler euler_from_dcm(const Mat3& c, double held_roll, double singular_band) {
  Euler e;
  const double s = std::max(-1.0, std::min(1.0, -c(2, 0)));
  e.pitch = std::asin(s);
  if (std::abs(std::abs(e.pitch) - 0.5 * kPi) > singular_band) {
    e.roll = std::atan2(c(2, 1), c(2, 2));  // eq. 13
    e.yaw = std::atan2(c(1, 0), c(0, 0));
    return e;
  }
  // Eq. 14: only psi - phi (pitch +90) or psi + phi (pitch -90) is observable.
  e.roll = held_roll;
  if (e.pitch > 0.0) {
    e.pitch = 0.5 * kPi;
    e.yaw = wrap_pi(std::atan2(c(1, 2) - c(0, 1), c(0, 2) + c(1, 1)) + held_roll);
  } else {
    e.pitch = -0.5 * kPi;
    e.yaw = wrap_pi(std::atan2(-(c(1, 2) + c(0, 1)), -(c(0, 2) - c(1, 1))) - held_roll);
  }
  return e;
}

Euler euler_from_quat(const Quat& q, double held_roll, double singular_band) {
  return euler_from_dcm(dcm_from_quat(q / q.norm()), held_roll, singular_band);
}

Quat quat_multiply(const Quat& p, const Quat& q) {
  Quat r;
  r << p(0) * q(0) - p(1) * q(1) - p(2) * q(2) - p(3) * q(3),
       p(0) * q(1) + p(1) * q(0) + p(2) * q(3) - p(3) * q(2),
       p(0) * q(2) - p(1) * q(3) + p(2) * q(0) + p(3) * q(1),
       p(0) * q(3) + p(1) * q(2) - p(2) * q(1) + p(3) * q(0);
  return r;
}

Quat quat_conjugate(const Quat& q) { return Quat(q(0), -q(1), -q(2), -q(3)); }

Quat quat_normalized(const Quat& q) { return q / q.norm(); }

// For unit a and b = +-a rotated by theta, |a - b| = 2 sin(theta / 4) and |a + b| =
// 2 cos(theta / 4) (the sign taken so that a.b >= 0: q and -q are one rotation). atan2 of the
// two keeps full relative precision at small angles, where 2 acos(a.b) cannot resolve below
// about 3e-8 rad (a.b rounds to 1): issue 17 measures differences of 1e-9 rad.
double rotation_angle_between(const Quat& a, const Quat& b) {
  const Quat u = a.normalized();
  const Quat v = u.dot(b) < 0 ? Quat(-b.normalized()) : Quat(b.normalized());
  return 4.0 * std::atan2((u - v).norm(), (u + v).norm());
}

Quat quat_from_rotation_vector(const Vec3& v) {
  const double angle = v.norm();
  if (angle < 1e-300) return Quat(1.0, 0.0, 0.0, 0.0);
  const Vec3 axis = v / angle;
  const double s = std::sin(0.5 * angle);
  return Quat(std::cos(0.5 * angle), axis(0) * s, axis(1) * s, axis(2) * s);
}

Mat3 skew(const Vec3& v) {
  Mat3 m;
  m << 0.0, -v(2), v(1), v(2), 0.0, -v(0), -v(1), v(0), 0.0;
  return m;
}

}  // namespace mpo
