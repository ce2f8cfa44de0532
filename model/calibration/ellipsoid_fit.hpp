// Hard- and soft-iron calibration of the magnetometer: m_cal = S (m_raw - b) with b the
// hard-iron offset and S symmetric positive definite (soft iron, scale and non-orthogonality
// lumped), chosen so that |m_cal| = F, the local field magnitude, on every sample. The
// samples of a sensor turned through many orientations lie on the ellipsoid
// (m - b)^T S^2 (m - b) = F^2; the fit finds it by nonlinear least squares with Ipopt.
#pragma once

#include <optional>
#include <vector>

#include "model/calibration/orientation_coverage.hpp"
#include "model/core/types.hpp"

namespace mpo {

struct EllipsoidFitOptions {
  // The field magnitude F in uT when known (e.g. from a field model at the site). Without
  // it F is free, and since S and F can only be told apart up to a common factor, S is
  // normalized to det S = 1 (it keeps the volume of the raw ellipsoid).
  std::optional<double> field_ut;
  // Start Ipopt from the algebraic least-squares ellipsoid (close to the answer on a good
  // log), or from the sphere about the samples' mean (S = I; it makes the solver do all the
  // work, which the tests use to check it).
  bool algebraic_start = true;
};

struct EllipsoidFit {
  Vec3 offset = Vec3::Zero();          // b, uT, sensor frame
  Mat3 soft_iron = Mat3::Identity();   // S, symmetric positive definite
  double field_ut = 0.0;               // F, uT (given, or fitted)
  bool field_given = false;
  double residual_rms_ut = 0.0;        // RMS of |S (m_i - b)| - F
  double condition = 1.0;              // cond(S) = largest / smallest eigenvalue
  int iterations = 0;                  // Ipopt's
  OrientationCoverage coverage;        // of the raw samples
};

// Thresholds on the input and on the result.
constexpr std::size_t kMinEllipsoidSamples = 30;  // 10 unknowns, with margin against noise
constexpr double kMaxSoftIronCondition = 10.0;   // far beyond any real soft iron (a few %)
constexpr double kMaxRelativeResidual = 0.1;     // residual RMS / F: the samples are no ellipsoid

// std::invalid_argument, saying what is missing, for fewer than kMinEllipsoidSamples
// samples, a non-finite value, a bad field_ut, samples that fail require_coverage (checked
// before fitting), a solver that does not converge, or a result that is not SPD, has
// cond(S) > kMaxSoftIronCondition or a residual above kMaxRelativeResidual * F.
EllipsoidFit fit_ellipsoid(const std::vector<Vec3>& m_raw, const EllipsoidFitOptions& options = {});

}  // namespace mpo
