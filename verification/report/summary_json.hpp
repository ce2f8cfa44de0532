// summary.json: every number of the report, for CI and other tools. The schema is
// documented field by field in SUMMARY_SCHEMA.md; NaN and infinity are written as null.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "backtoback/verify_result.hpp"
#include "report/provenance.hpp"
#include "report/thresholds.hpp"

namespace mpo::report {

constexpr int kSummarySchemaVersion = 2;  // 2: quantization checks judge the rotation (issue 17)

nlohmann::json summary_json(const verify::VerifyRun& run, const std::vector<verify::Check>& checks,
                            const Thresholds& thresholds, const Provenance& provenance);

}  // namespace mpo::report
