#include "peripherals/firmware_dispatch.hpp"

#include <cstdio>
#include <stdexcept>

#include "generated_includes.inc"
#include "target/drivers/adis16407.hpp"
#include "target/loop/firmware_loop.hpp"
#include "target/loop/generated_estimator.hpp"

#define MPO_GENERATED_CONFIGURATION(name) MPO_FIRMWARE_ESTIMATOR(name##_estimator, name)
#include "generated_configurations.inc"
#undef MPO_GENERATED_CONFIGURATION

namespace mpo::sim {

namespace {

// What a configuration was generated for (its header's board constants, issue 18).
struct GeneratedFor {
  uint32_t rate_millihz, gyro_lsb_micro_dps, accel_lsb_micro_mg, mag_lsb_micro_mgauss;
};

struct Entry {
  const char* name;
  FirmwareRun (*run)(const QuantizedLog&, const FirmwareRunOptions&);
  int (*attitude_q)(unsigned);
  GeneratedFor board;
};

#define MPO_GENERATED_CONFIGURATION(name)                                                                      \
  {#name, &run_firmware<name##_estimator>, &name##_estimator::attitude_q,                                       \
   {name::sample_rate_millihz, name::gyro_lsb_micro_dps, name::accel_lsb_micro_mg, name::mag_lsb_micro_mgauss}},
const Entry kEntries[] = {
#include "generated_configurations.inc"
};
#undef MPO_GENERATED_CONFIGURATION

const Entry& find(const std::string& name) {
  for (const Entry& e : kEntries)
    if (name == e.name) return e;
  throw std::invalid_argument("firmware-run: configuration '" + name + "' is not compiled into this build");
}

// A generated constant in its unit: `fraction` of a unit per count (1e-3 for mHz, 1e-6 for
// the LSBs' millionths).
std::string in_unit(uint32_t value, double fraction, const char* unit) {
  char text[48];
  std::snprintf(text, sizeof text, "%.6g %s", value * fraction, unit);
  return text;
}

void differs(const Entry& e, const char* what, uint32_t generated, uint32_t firmware, double fraction, const char* unit,
             const char* whose) {
  if (generated == firmware) return;
  throw std::invalid_argument("firmware-run: configuration '" + std::string(e.name) + "' was generated for a " + what +
                              " of " + in_unit(generated, fraction, unit) + ", " + whose + " is " +
                              in_unit(firmware, fraction, unit) + ": it does not run on this board");
}

// The same refusals as the chip's build (target/loop/board_check.hpp), with both values.
void check_board(const Entry& e) {
  const char* driver = "the ADIS16407 driver's";
  differs(e, "sample rate", e.board.rate_millihz, mpo_fw::kLoopRateHz * 1000UL, 1e-3, "Hz", "the firmware loop's");
  differs(e, "gyro LSB", e.board.gyro_lsb_micro_dps, mpo_fw::kAdisGyroLsbMicroDps, 1e-6, "deg/s", driver);
  differs(e, "accelerometer LSB", e.board.accel_lsb_micro_mg, mpo_fw::kAdisAccelLsbMicroMg, 1e-6, "mg", driver);
  differs(e, "magnetometer LSB", e.board.mag_lsb_micro_mgauss, mpo_fw::kAdisMagLsbMicroMgauss, 1e-6, "mgauss", driver);
}

}  // namespace

std::vector<std::string> firmware_configuration_names() {
  std::vector<std::string> names;
  for (const Entry& e : kEntries) names.push_back(e.name);
  return names;
}

void check_firmware_board(const std::string& name) { check_board(find(name)); }

FirmwareRun run_firmware_by_name(const std::string& name, const QuantizedLog& log, const FirmwareRunOptions& options) {
  const Entry& e = find(name);
  check_board(e);
  return e.run(log, options);
}

int firmware_attitude_q(const std::string& name, unsigned k) { return find(name).attitude_q(k); }

}  // namespace mpo::sim
