// What `mpo verify` prints (one screen) and writes (--report): the checks against the
// committed thresholds, the worst numbers, and where the report is.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "backtoback/verify_result.hpp"
#include "report/thresholds.hpp"

namespace mpo::cli {

// Prints the summary to `out`, writes the report when report_dir is not empty, and
// returns the names of the failing checks (empty when every check holds).
std::vector<std::string> report_and_summarize(const verify::VerifyRun& run, const report::Thresholds& thresholds,
                                              const std::string& report_dir, std::ostream& out);

}  // namespace mpo::cli
