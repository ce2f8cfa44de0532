#include "model/calibration/swing_fit.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "model/core/angles.hpp"
#include "model/measurements/accel_tilt.hpp"
#include "model/measurements/body_inputs.hpp"
#include "model/measurements/gps_fix.hpp"
#include "model/measurements/heading_source.hpp"
#include "model/measurements/magnetic_heading.hpp"

namespace mpo {

namespace {

// Step contract items 2-3 with the accelerometer in use; empty where the reference would
// take no magnetic heading (or would take its tilt from the estimate instead).
std::optional<double> uncalibrated_heading(const SensorCounts& counts, const EstimatorConfig& config) {
  const BodyInputs in = body_inputs(counts, config);
  if (!in.mag_valid || !in.accel_valid) return std::nullopt;
  const AccelTilt acc = accel_tilt(in.accel);
  if (!accel_within_gate(acc.norm, config.measurement) || std::abs(acc.pitch) > config.measurement.pitch_limit)
    return std::nullopt;
  const Eigen::Vector2d mh = tilt_compensate(in.mag, acc.roll, acc.pitch);  // eq. 76
  if (mh(0) == 0.0 && mh(1) == 0.0) return std::nullopt;
  return magnetic_heading(mh(0), mh(1));  // eq. 75-77
}

double rms(const std::vector<double>& v) {
  double sum = 0.0;
  for (double x : v) sum += x * x;
  return v.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(v.size()));
}

std::string log_label(const QuantizedLog& log) { return "swing fit on log '" + log.name + "'"; }

// The five terms of eq. 78 reach the second harmonic, so a fit over part of the circle
// extrapolates the rest: a sector of tens of degrees still passes the regressor's
// condition check but gives coefficients that fit only there. Headings must fill most of
// the circle's 45-degree sectors.
int occupied_sectors(const std::vector<double>& psi_hat) {
  bool hit[kSwingSectors] = {};
  for (double psi : psi_hat) {
    const int k = static_cast<int>(std::floor(wrap_two_pi(psi) / (2.0 * kPi / kSwingSectors)));
    hit[std::min(std::max(k, 0), kSwingSectors - 1)] = true;
  }
  int n = 0;
  for (bool h : hit) n += h ? 1 : 0;
  return n;
}

void require_pairs(const QuantizedLog& log, const EstimatorConfig& config, const SwingPairs& p) {
  std::ostringstream os;
  os << log_label(log) << ": ";
  const int sectors = occupied_sectors(p.psi_hat);
  if (p.psi_hat.size() < kMinSwingPairs) {
    os << p.psi_hat.size() << " usable GPS fixes (" << p.fast_fixes << " new valid fixes at or above "
       << config.gps.speed_on_kmh << " km/h, of which " << p.fast_fixes - p.psi_hat.size()
       << " without a usable magnetometer or accelerometer); need at least " << kMinSwingPairs
       << ", taken while driving through all headings";
  } else if (sectors < kMinSwingSectors) {
    os << "the " << p.psi_hat.size() << " headings cover only " << sectors << " of the " << kSwingSectors
       << " 45-deg sectors of the circle; need at least " << kMinSwingSectors
       << " (drive through all headings, e.g. circles both ways)";
  } else {
    return;
  }
  throw std::invalid_argument(os.str());
}

}  // namespace

SwingPairs swing_pairs(const QuantizedLog& log, const EstimatorConfig& config) {
  const GpsSwitchThresholds t = gps_switch_thresholds(config.gps, config.sample_rate_hz);
  SwingPairs p;
  for (const SensorCounts& c : log.inputs) {
    if (!c.gps.is_new || !c.gps.valid || c.gps.speed_centiknots < t.on_centiknots) continue;
    ++p.fast_fixes;
    const std::optional<double> psi_hat = uncalibrated_heading(c, config);
    if (!psi_hat) continue;
    p.psi_hat.push_back(*psi_hat);
    // The reference adds the declination after eq. 81 (magnetic_heading.hpp), so eq. 81
    // itself must reach the course less the declination.
    p.psi_ref.push_back(wrap_two_pi(gps_course_rad(c.gps) - config.measurement.declination));
  }
  return p;
}

SwingFit fit_swing(const QuantizedLog& log, const EstimatorConfig& config) {
  const SwingPairs p = swing_pairs(log, config);
  require_pairs(log, config, p);
  SwingFit fit;
  try {
    fit.coefficients = fit_swing_calibration(p.psi_hat, p.psi_ref);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(log_label(log) + ": " + e.what());
  }
  fit.pairs = p.psi_hat.size();
  std::vector<double> before, after;
  for (std::size_t i = 0; i < p.psi_hat.size(); ++i) {
    before.push_back(wrap_pi(p.psi_ref[i] - p.psi_hat[i]));
    after.push_back(wrap_pi(p.psi_ref[i] - apply_swing_calibration(p.psi_hat[i], fit.coefficients)));
  }
  fit.rms_before_rad = rms(before);
  fit.rms_after_rad = rms(after);
  return fit;
}

}  // namespace mpo
