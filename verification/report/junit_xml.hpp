// JUnit XML of a verify run (issue 17), for CI systems that read test results in that
// format (Jenkins, GitLab, GitHub's test reporters): one <testsuite> per configuration and
// log, one <testcase> per check. A failing check is a <failure> carrying its detail; a
// warning passes (JUnit has no warning) and carries verdict=warn as a property and its
// detail in <system-out>, so it is shown, never hidden. The overall verdict is the root's
// result (failures > 0 exactly when it is "fail"); every suite's properties name it
// (overall_verdict) and the suite's own worst verdict (verdict).
#pragma once

#include <string>
#include <vector>

#include "backtoback/verify_result.hpp"

namespace mpo::report {

// Durations: each suite's time is its run's wall time (the three implementations and the
// reference's perturbed twin); the run's bit_exact test case carries that time, since it is
// the check that needed the whole run, and the checks derived from its numbers take 0 s. The
// root's time is the verify run's wall time.
std::string junit_xml(const verify::VerifyRun& run, const std::vector<verify::Check>& checks);

// Written to "<file>.tmp" and renamed; throws std::runtime_error naming the file.
void write_junit(const std::string& file, const verify::VerifyRun& run, const std::vector<verify::Check>& checks);

}  // namespace mpo::report
