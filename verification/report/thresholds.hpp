// The pass / warn / fail thresholds of a verify run, read from a committed TOML file
// (verification/report/thresholds.toml); no threshold lives in code.
#pragma once

#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace mpo::report {

// A numeric limit: a value above warn_above warns, above fail_above fails. Infinity: never.
struct Limit {
  double warn_above = std::numeric_limits<double>::infinity();
  double fail_above = std::numeric_limits<double>::infinity();
};

// A check that is known to fail on named logs of one configuration, with the reason: it is
// reported as a warning naming the reason (never hidden), and a listed check that passes
// warns too, so that a fixed failure gets its entry removed.
struct KnownFailure {
  std::string configuration;
  std::vector<std::string> logs;    // log names
  std::vector<std::string> checks;  // check names: "saturations", "quantization_max", ...
  std::string reason;
};

struct Thresholds {
  std::string source;                 // the file read, for the provenance
  std::vector<std::string> floor_log_kinds;  // where floors_apply configurations must meet the floors
  bool bit_exact_required = true, finite_required = true, expectations_required = true;
  Limit quantization_max_deg, quantization_rms_deg, saturations, unexpected_overflows;
  Limit broad_total_rmse_deg, truth_rms_deg;  // warn only: fail_above stays infinite
  // Issue 17: a run whose reference sensitivity (max or RMS) exceeds this share of the
  // quantization floor (its fail_above) is ill-conditioned, and its quantization floors warn.
  double ill_conditioned_share = 0.5;
  // Issue 17: an Euler-form run whose reference |pitch| exceeds this (deg) is outside the
  // Euler envelope, and its floors (quantization, saturations) warn.
  double euler_pitch_limit_deg = 80.0;
  std::vector<KnownFailure> known_failures;
  // The known failure covering (configuration, log, check), or null.
  const KnownFailure* known_failure(const std::string& configuration, const std::string& log, const std::string& check) const;
};

// "<file>:<line>: key '<key>': <what>", so a reader finds the offending line.
class ThresholdsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads and validates the file: every key known, every limit a number >= 0 with
// warn_above <= fail_above, every required table present. Throws ThresholdsError.
Thresholds load_thresholds(const std::filesystem::path& file);
Thresholds parse_thresholds(const std::string& text, const std::string& source_name);

// The committed file of this source tree.
std::filesystem::path default_thresholds_file();

}  // namespace mpo::report
