#include "report/lookup.hpp"

namespace mpo::report {

const verify::LogInfo* find_log_info(const verify::VerifyRun& run, const std::string& name) {
  for (const auto& l : run.logs)
    if (l.name == name) return &l;
  return nullptr;
}

const verify::ConfigurationInfo* find_configuration_info(const verify::VerifyRun& run, const std::string& name) {
  for (const auto& c : run.configurations)
    if (c.name == name) return &c;
  return nullptr;
}

}  // namespace mpo::report
