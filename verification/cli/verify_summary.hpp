// What `mpo verify` prints (one screen) and writes (--report): the checks against the
// committed thresholds, the worst numbers, and where the report is.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "backtoback/verify_result.hpp"
#include "report/thresholds.hpp"

namespace mpo::cli {

// What to write besides the printed summary; an empty path: nothing.
struct VerifyOutputs {
  std::string report_dir;   // --report: index.html, summary.json, figures/
  std::string junit_file;   // --junit: JUnit XML, one test case per check
};

// Prints the summary to `out`, writes the outputs asked for, and returns the names of the
// failing checks (empty when every check holds).
std::vector<std::string> report_and_summarize(const verify::VerifyRun& run, const report::Thresholds& thresholds,
                                              const VerifyOutputs& outputs, std::ostream& out);

}  // namespace mpo::cli
