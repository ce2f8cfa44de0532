// The watchdog part of system control (specs/hardware-facts.md 3): WDCR and WDKEY are
// EALLOW-protected (a write outside EALLOW is lost and counted); 0x55 then 0xAA to WDKEY
// restarts the counter; when enabled (WDDIS = 0 with WDCHK = 101) and not serviced within
// its timeout it "resets the chip": the model counts the reset.
#pragma once

#include <cstdint>

#include "peripherals/host_bus.hpp"

namespace mpo::sim {

class SysCtrlModel : public Peripheral {
 public:
  std::string name() const override { return "system control"; }
  uint16_t read(uint32_t offset) override;
  void write(uint32_t offset, uint16_t value, bool eallow) override;
  void elapse_us(uint64_t us) override;

  bool watchdog_enabled() const { return enabled_; }
  uint64_t watchdog_resets() const { return resets_; }
  uint64_t services() const { return services_; }
  uint64_t unprotected_writes() const { return unprotected_writes_; }

 private:
  bool enabled_ = true;  // the watchdog runs after reset until software disables it
  uint64_t since_service_us_ = 0;
  uint64_t timeout_us_ = 4369;  // WDPS = 0 after reset: 512 * 256 / 30 MHz
  bool key_armed_ = false;
  uint64_t resets_ = 0, services_ = 0, unprotected_writes_ = 0;
  uint16_t wdcr_ = 0;
};

}  // namespace mpo::sim
