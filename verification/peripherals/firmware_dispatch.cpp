#include "peripherals/firmware_dispatch.hpp"

#include <stdexcept>

#include "generated_includes.inc"
#include "target/loop/generated_estimator.hpp"

#define MPO_GENERATED_CONFIGURATION(name) MPO_FIRMWARE_ESTIMATOR(name##_estimator, name)
#include "generated_configurations.inc"
#undef MPO_GENERATED_CONFIGURATION

namespace mpo::sim {

namespace {

struct Entry {
  const char* name;
  FirmwareRun (*run)(const QuantizedLog&, const FirmwareRunOptions&);
  int (*attitude_q)(unsigned);
};

#define MPO_GENERATED_CONFIGURATION(name) {#name, &run_firmware<name##_estimator>, &name##_estimator::attitude_q},
const Entry kEntries[] = {
#include "generated_configurations.inc"
};
#undef MPO_GENERATED_CONFIGURATION

const Entry& find(const std::string& name) {
  for (const Entry& e : kEntries)
    if (name == e.name) return e;
  throw std::invalid_argument("firmware-run: configuration '" + name + "' is not compiled into this build");
}

}  // namespace

std::vector<std::string> firmware_configuration_names() {
  std::vector<std::string> names;
  for (const Entry& e : kEntries) names.push_back(e.name);
  return names;
}

FirmwareRun run_firmware_by_name(const std::string& name, const QuantizedLog& log, const FirmwareRunOptions& options) {
  return find(name).run(log, options);
}

int firmware_attitude_q(const std::string& name, unsigned k) { return find(name).attitude_q(k); }

}  // namespace mpo::sim
