// The pass / warn / fail checks of a verify run: each RunResult measured against the
// committed thresholds (thresholds.toml), and the overall verdict.
#pragma once

#include <string>
#include <vector>

#include "backtoback/verify_result.hpp"
#include "report/thresholds.hpp"

namespace mpo::report {

using verify::Check;
using verify::Verdict;

// One check per run and measure: bit_exact, finite, quantization_max, quantization_rms,
// saturations, unexpected_overflows, one "expectation: <name>" per expectation, and the
// warn-only accuracy checks (broad_total_rmse, truth_rms) where truth exists.
std::vector<Check> evaluate_checks(const verify::VerifyRun& run, const Thresholds& thresholds);

// Why a run's floors only warn although they apply (issue 17); each is empty or the reason
// with the numbers behind it.
struct FloorConditions {
  // The reference's own sensitivity (max or RMS) exceeds thresholds' share of the floor:
  // the quantization floors warn.
  std::string ill_conditioned;
  // An Euler-form run whose reference pitch leaves the envelope: the quantization and
  // saturation floors warn.
  std::string outside_envelope;
};
FloorConditions floor_conditions(const verify::VerifyRun& run, const verify::RunResult& r, const Thresholds& t);

// Issue 4's floors fail this run (a tuned or BROAD configuration on a log of one of the
// thresholds' floor log kinds); elsewhere they only warn.
bool floors_apply(const verify::VerifyRun& run, const verify::RunResult& r, const Thresholds& t);

// Fail if any check fails, else warn if any warns, else pass (also for no checks).
Verdict overall_verdict(const std::vector<Check>& checks);

// "pass", "warn", "fail".
const char* verdict_name(Verdict verdict);

// One line per failing check: "<name> [<configuration> / <log>]: <detail>".
std::vector<std::string> failing_checks(const std::vector<Check>& checks);

// A value against a limit: NaN fails (a measure that should exist does not), a value equal
// to a limit passes it. With warn_only, what would fail only warns.
Verdict judge(double value, const Limit& limit, bool warn_only);

}  // namespace mpo::report
