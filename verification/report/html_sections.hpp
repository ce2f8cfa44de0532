// The sections of index.html, each a function of the results returning HTML (every text
// escaped). html_report.cpp puts them in order; the sections are split by subject over
// html_checks.cpp, html_accuracy.cpp and html_implementation.cpp.
#pragma once

#include <string>
#include <vector>

#include "backtoback/verify_result.hpp"
#include "report/figures.hpp"
#include "report/lookup.hpp"
#include "report/provenance.hpp"
#include "report/thresholds.hpp"

namespace mpo::report {

// html_checks.cpp: the verdicts, bit-exactness, quantization, saturations, expectations.
std::string verdict_section(const verify::VerifyRun& run, const std::vector<verify::Check>& checks,
                            const Thresholds& thresholds);
std::string bit_exact_section(const verify::VerifyRun& run);
std::string quantization_section(const verify::VerifyRun& run, const Thresholds& thresholds);
std::string saturation_section(const verify::VerifyRun& run);
std::string expectation_section(const verify::VerifyRun& run);

// html_accuracy.cpp: against truth.
std::string paper_section(const verify::VerifyRun& run);
std::string broad_section(const verify::VerifyRun& run);

// html_implementation.cpp: the generated code and how it ran.
std::string headroom_section(const verify::VerifyRun& run);
std::string spectral_section(const verify::VerifyRun& run);
std::string cost_section(const verify::VerifyRun& run);
std::string speed_section(const verify::VerifyRun& run);

// html_report.cpp.
std::string figure_section(const std::vector<FigureFile>& figures);
std::string provenance_section(const Provenance& provenance);

// "paper" or "tuned" (tuned and BROAD presets are the ones the floors apply to).
std::string preset_family(const verify::ConfigurationInfo* configuration);

}  // namespace mpo::report
