// index.html of a verify report: static, self-contained (inline CSS, no JavaScript, no
// external resources), every text escaped. Figures are referenced by their relative paths.
#pragma once

#include <string>
#include <vector>

#include "backtoback/verify_result.hpp"
#include "report/figures.hpp"
#include "report/provenance.hpp"
#include "report/thresholds.hpp"

namespace mpo::report {

std::string html_report(const verify::VerifyRun& run, const std::vector<verify::Check>& checks,
                        const Thresholds& thresholds, const Provenance& provenance, const std::vector<FigureFile>& figures);

}  // namespace mpo::report
