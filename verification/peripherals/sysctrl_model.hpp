// The watchdog part of system control (specs/hardware-facts.md 3): WDCR and WDKEY are
// EALLOW-protected (a write outside EALLOW is lost and counted); 0x55 then 0xAA to WDKEY
// restarts the counter; when enabled (WDDIS = 0 with WDCHK = 101) and not serviced within
// its timeout it "resets the chip": the model counts the reset.
// The clock part (issue 18, f28335-bringup 2): PLLSTS and PLLCR as the boot ROM leaves them
// (PLL bypassed, DIVSEL = 2), PLLLOCKS clear for a few reads after a PLLCR write, the
// missing-clock flag settable (limp mode), and TI's rules counted when broken: PLLCR
// written with DIVSEL not 0 or without MCLKOFF, DIVSEL raised before the lock.
// HISPCP, LOSPCP, PCLKCR0 and PCLKCR3 hold what is written. Every register is
// EALLOW-protected.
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

  void set_missing_clock(bool on) { missing_clock_ = on; }
  void set_lock_never(bool on) { lock_never_ = on; }
  uint16_t register_word(uint32_t offset) const;  // what the firmware left there
  uint64_t pll_rule_violations() const { return pll_rule_violations_; }

 private:
  bool enabled_ = true;  // the watchdog runs after reset until software disables it
  uint64_t since_service_us_ = 0;
  uint64_t timeout_us_ = 4369;  // WDPS = 0 after reset: 512 * 256 / 30 MHz
  bool key_armed_ = false;
  uint64_t resets_ = 0, services_ = 0, unprotected_writes_ = 0;
  uint16_t wdcr_ = 0;
  void write_clock(uint32_t offset, uint16_t value);
  uint16_t pllsts() const;
  uint16_t divsel_ = 2, pllcr_ = 0, hispcp_ = 1, lospcp_ = 2, pclkcr0_ = 0, pclkcr3_ = 0;
  bool mclkoff_ = false, missing_clock_ = false, lock_never_ = false;
  unsigned lock_reads_left_ = 0;  // PLLSTS reads until PLLLOCKS sets after a PLLCR write
  uint64_t pll_rule_violations_ = 0;
};

}  // namespace mpo::sim
