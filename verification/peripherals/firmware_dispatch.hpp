// The firmware run of any compiled-in configuration by name (`mpo firmware-run`): the
// generated namespaces wrapped as the loop's Estimator (target/loop/generated_estimator.hpp)
// and looked up in a table built from generated/'s list.
#pragma once

#include <string>
#include <vector>

#include "peripherals/firmware_rig.hpp"

namespace mpo::sim {

std::vector<std::string> firmware_configuration_names();
// Throws std::invalid_argument naming the configuration when it is not compiled in.
FirmwareRun run_firmware_by_name(const std::string& name, const QuantizedLog& log, const FirmwareRunOptions& options);
// The fraction bits of attitude word k of configuration `name` (the step's Q format).
int firmware_attitude_q(const std::string& name, unsigned k);

}  // namespace mpo::sim
