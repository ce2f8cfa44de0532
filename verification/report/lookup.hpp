// Finding a run's configuration and log by name in a verify run (null when absent).
#pragma once

#include <string>

#include "backtoback/verify_result.hpp"

namespace mpo::report {

const verify::LogInfo* find_log_info(const verify::VerifyRun& run, const std::string& name);
const verify::ConfigurationInfo* find_configuration_info(const verify::VerifyRun& run, const std::string& name);

}  // namespace mpo::report
