// How well a magnetometer log covers the orientations a hard- and soft-iron fit needs
// (ellipsoid_fit.hpp). A full fit has 9 or 10 unknowns; samples from turns about one axis
// only lie on one circle of the ellipsoid, which many ellipsoids pass through, so the
// fit would be decided by noise. This is checked on the raw samples before any fitting.
#pragma once

#include <string>
#include <vector>

#include "model/core/types.hpp"

namespace mpo {

struct OrientationCoverage {
  std::size_t samples = 0;
  double spread_ut = 0.0;         // RMS distance of the samples from their mean
  double rms_norm_ut = 0.0;       // RMS magnitude of the samples
  double out_of_plane_deg = 0.0;  // see orientation_coverage(); 45 for a full sphere
  Vec3 plane_normal = Vec3::UnitZ();  // the direction of least spread (sensor frame)
};

// Directions u_i = (m_i - mean) / |m_i - mean| and their scatter C = mean(u u^T), whose
// eigenvalues l1 >= l2 >= l3 add to 1. out_of_plane_deg = atan(sqrt(l3 / ((l1 + l2) / 2))):
// near 0 when the samples lie on one plane (turns about its normal alone), 45 when they
// cover a sphere evenly. Samples at the mean carry no direction and are left out.
OrientationCoverage orientation_coverage(const std::vector<Vec3>& m);

// Thresholds of require_coverage.
// Spread / RMS magnitude: a full turn gives R / sqrt(R^2 + |b|^2), above this up to a hard
// iron of about 4 field magnitudes; BROAD's translation trials (tilts of tens of degrees)
// give 0.10 to 0.28, and the solver cannot settle on them.
constexpr double kMinSpreadFraction = 0.25;
constexpr double kMinOutOfPlaneDeg = 10.0;

// std::invalid_argument starting with `who` when the samples stay near one plane
// (out_of_plane_deg below kMinOutOfPlaneDeg: turns about one axis only) or hardly move
// (spread below kMinSpreadFraction of their magnitude: the sensor did not turn enough).
void require_coverage(const OrientationCoverage& coverage, const std::string& who);

}  // namespace mpo
