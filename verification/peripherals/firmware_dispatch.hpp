// The firmware run of any compiled-in configuration by name (`mpo firmware-run`): the
// generated namespaces wrapped as the loop's Estimator (target/loop/generated_estimator.hpp)
// and looked up in a table built from generated/'s list.
#pragma once

#include <string>
#include <vector>

#include "peripherals/firmware_rig.hpp"

namespace mpo::sim {

std::vector<std::string> firmware_configuration_names();
// Throws std::invalid_argument naming the configuration and both values when it was
// generated for another sample rate or sensor scale than the firmware's loop and driver
// (issue 18; the chip's build refuses the same at compile time, target/loop/board_check.hpp).
void check_firmware_board(const std::string& name);
// Throws std::invalid_argument naming the configuration when it is not compiled in, or
// when check_firmware_board refuses it.
FirmwareRun run_firmware_by_name(const std::string& name, const QuantizedLog& log, const FirmwareRunOptions& options);
// The fraction bits of attitude word k of configuration `name` (the step's Q format).
int firmware_attitude_q(const std::string& name, unsigned k);

}  // namespace mpo::sim
