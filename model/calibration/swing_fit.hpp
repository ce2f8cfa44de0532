// The paper's swing calibration (eq. 78-81) fitted against the GPS course of a log: while
// the vehicle moves, its course over ground is its true heading (no sideslip: a car, or an
// aircraft in still air), so each new fix pairs a reference heading with the uncalibrated
// magnetic heading the reference computes at that sample.
#pragma once

#include <string>
#include <vector>

#include "model/config/config.hpp"
#include "model/log/quantize.hpp"
#include "model/measurements/swing_calibration.hpp"

namespace mpo {

// Headings of the samples where a new valid fix arrives at or above the GPS switch's on
// threshold ([gps] speed_on_kmh, in the fix's integer units as heading_source.hpp decides)
// with a usable magnetometer and accelerometer.
struct SwingPairs {
  std::vector<double> psi_hat;  // rad, eq. 75-77 before the swing correction (what eq. 78 reads)
  std::vector<double> psi_ref;  // rad, GPS course minus declination: the magnetic heading eq. 81 must give
  std::size_t fast_fixes = 0;   // new valid fixes at or above the threshold, used or not
};

// psi_hat as the reference's measurement builder computes it when the accelerometer is
// used: counts to SI with the configuration's calibration and mounting (body_inputs), tilt
// from the accelerometer (eq. 70-71) inside the gate and the pitch limit, tilt compensation
// (eq. 76), heading (eq. 75-77). Samples where the reference would not use the magnetometer
// are left out. The centripetal correction (eq. 18) needs the estimator's attitude and is
// not applied.
SwingPairs swing_pairs(const QuantizedLog& log, const EstimatorConfig& config);

struct SwingFit {
  SwingCoefficients coefficients;  // A..E, rad
  std::size_t pairs = 0;
  double rms_before_rad = 0.0;  // RMS of wrap(psi_ref - psi_hat)
  double rms_after_rad = 0.0;   // RMS of wrap(psi_ref - psi_hat - delta psi), eq. 78
};

constexpr std::size_t kMinSwingPairs = 20;
constexpr int kSwingSectors = 8;     // 45 deg each
constexpr int kMinSwingSectors = 6;  // of them holding at least one uncalibrated heading

// std::invalid_argument naming the log when there are fewer than kMinSwingPairs pairs,
// when they fill fewer than kMinSwingSectors sectors, or when fit_swing_calibration
// refuses them (its regressor's condition check).
SwingFit fit_swing(const QuantizedLog& log, const EstimatorConfig& config);

}  // namespace mpo
