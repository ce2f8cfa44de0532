// What `mpo verify` measures (issue 4, DESIGN.md 8): for each configuration and log, the
// three implementations (double reference, bit-true model, generated code) run side by side
// on the same quantized integer inputs. The back-to-back engine fills these structures; the
// report writer (reports: HTML, summary.json, PNG) only reads them. Angles are in degrees,
// times in seconds; NaN marks a value that does not exist (no truth, no samples), never 0.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "model/metrics/error_metrics.hpp"

namespace mpo::verify {

// The three implementations, in the order every per-implementation array uses.
enum class Implementation { reference = 0, bit_true = 1, generated = 2 };
constexpr int kImplementations = 3;

// One configuration as compiled in (generated/<name>/).
struct ConfigurationInfo {
  std::string name;            // "mpo_quat_uav_tuned"
  std::string estimator;       // "mpo" or "ekf"
  std::string form;            // "quat" or "euler"
  double sample_rate_hz = 0;
  std::string config_hash;     // FNV-1a 64 of the canonical TOML text (the generated header's)
  std::string source_file;     // the TOML verified: codegen/configs/<name>.toml, or the user's own file
  bool floors_apply = false;   // tuned and BROAD configurations: issue 4's floors hold for them
  // The generator's operation counts per step ("mul" -> 139, ...) and their total.
  std::vector<std::pair<std::string, int>> operations;
  int operations_total = 0;
  double f28335_cycles = 0;    // `mpo cost` estimate per step
  double f28335_budget_share = 0;  // cycles / (150 MHz / sample rate)
  // Memory footprint of the generated code, in 16-bit C28x words where stated.
  int state_words32 = 0;       // int32 words of State (counters excluded)
  int counter_words16 = 0;     // uint16 saturation counters in State
  int constant_words32 = 0;    // int32 constants in the step (tables included)
  std::size_t host_state_bytes = 0;  // sizeof(State) of the generated code built for the host
};

// One input log.
struct LogInfo {
  std::string name;            // "uav", "edge_gps_loss", "02_undisturbed_slow_rotation_B", file stem of a CSV
  std::string kind;            // "scenario", "edge", "broad", "csv"
  std::string path;            // file path, empty for scenarios
  std::uintmax_t size_bytes = 0;  // file size (0 for scenarios)
  std::string sha256;          // of the file, or of the scenario's canonical description
  double duration_s = 0;
  std::size_t samples = 0;
  double sample_rate_hz = 0;
  bool has_truth = false;
  bool has_movement = false;   // BROAD movement flags
  std::string description;     // one line: what the log exercises
};

// Max and RMS of fixed minus double for one angle (wrapped to (-180, 180]).
struct DifferenceStats {
  double max_abs_deg = 0, rms_deg = 0;
};

// The double reference's own sensitivity (issue 17, backtoback/reference_sensitivity.hpp):
// how far, as a rotation, the reference moves from itself when its continuous state words
// are perturbed each step by a seeded, uniform +-1 LSB of their Q formats.
struct ReferenceSensitivityStats {
  double rotation_max_deg = 0, rotation_rms_deg = 0;
  double seconds = 0;          // wall time of the perturbed twin over the log
};

// One signal of the generated step and its Q format.
struct SignalHeadroom {
  std::string name;            // the IR label ("state q1", "dot 17 (P11)", ...)
  bool is_state = false;
  int fraction_bits = 0;       // n of IQn
  double format_max = 0;       // 2^(31 - n): the largest magnitude the word holds
  double range_bound = 0;      // the range analysis' bound on |value|
  double max_abs_seen = 0;     // largest |value| over the log
  double headroom_bits = 0;    // log2(format_max / max_abs_seen); +inf when never non-zero
  std::uint32_t saturations = 0;  // its counter (0 when it cannot saturate)
};

// Decimated time series for the figures (at most a few thousand points per log).
struct AttitudeSeries {
  std::vector<double> time_s;
  // Euler angles (roll, pitch, heading) in degrees, wrapped to (-180, 180].
  std::vector<double> truth[3];          // empty when the log has no truth
  std::vector<double> reference[3];      // the double reference
  std::vector<double> fixed[3];          // the bit-true model (= generated code when bit-exact)
  std::vector<double> fixed_minus_double[3];
};

// An expectation of an edge scenario (or of any log), with what was measured.
struct Expectation {
  std::string name;            // "quat error below 1 deg within 10 s after the pitch loop"
  bool holds = false;
  std::string measured;        // "0.42 deg at 6.1 s"
  // A bound on the error against truth (rather than finiteness or overflow): required of
  // the tuned and BROAD configurations only, since the paper's presets barely correct.
  bool accuracy = false;
};

// One configuration on one log.
struct RunResult {
  std::string configuration;
  std::string log;
  std::size_t samples = 0;

  // Bit-exact check: generated code against the bit-true model, every word, every sample.
  bool bit_exact = false;
  long first_mismatch_sample = -1;   // -1: none (or after init when mismatch_signal is set)
  std::string mismatch_signal;       // empty when bit-exact
  std::string mismatch_message;      // configuration, log, sample, signal, both words and values

  // Quantization: fixed (bit-true) minus double reference.
  DifferenceStats angle[3];          // roll, pitch, heading
  double rotation_max_deg = 0, rotation_rms_deg = 0;  // as a rotation angle: what the floors judge
  ReferenceSensitivityStats reference_sensitivity;
  // The largest |pitch| of the double reference over the log: an Euler-form run beyond the
  // thresholds' envelope is outside the paper's vehicle forms' domain (issue 17).
  double reference_pitch_max_abs_deg = 0;
  std::uint64_t saturations = 0;     // total of the per-signal counters
  std::uint32_t unexpected_overflows = 0;
  bool finite = true;                // every reference value finite and no signal out of range
  int out_of_range_signals = 0;      // signals whose largest word exceeded the range analysis' bound
  std::vector<SignalHeadroom> signals;

  // Accuracy against truth (logs with truth): the paper's table for both the reference and
  // the fixed-point code, and BROAD's metric on BROAD logs.
  std::optional<PaperErrorTable> paper_reference, paper_fixed;
  std::optional<BroadErrors> broad_reference, broad_fixed;

  // DESIGN.md 5.6 along the log (reference), NaN when not computed.
  double spectral_radius_min = 0, spectral_radius_median = 0, spectral_radius_max = 0;

  // Wall time of each implementation over the log, and its samples per second.
  double seconds[kImplementations] = {0, 0, 0};
  double samples_per_second[kImplementations] = {0, 0, 0};

  std::vector<Expectation> expectations;  // edge scenarios
  AttitudeSeries series;
};

// A named check with a verdict, as the pass / warn / fail table at the top of the report
// and summary.json show it. Thresholds come from the committed thresholds file.
enum class Verdict { pass, warn, fail };
struct Check {
  std::string name;            // "bit_exact", "quantization_max", "saturations", ...
  std::string configuration;   // empty: a check over everything
  std::string log;
  Verdict verdict = Verdict::pass;
  double value = 0;            // what was measured (NaN for boolean checks)
  double warn_above = 0, fail_above = 0;  // the thresholds applied
  std::string detail;          // one line for a reader
};

// Everything one `mpo verify` run found.
struct VerifyRun {
  std::vector<ConfigurationInfo> configurations;
  std::vector<LogInfo> logs;
  std::vector<RunResult> runs;     // configurations x compatible logs
  double wall_seconds = 0;
  bool shortened = false;          // --short: logs cut for the sanitizer build
};

}  // namespace mpo::verify
