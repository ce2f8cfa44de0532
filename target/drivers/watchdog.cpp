#include "watchdog.hpp"

#include "target/hal/hal.hpp"
#include "target/registers/f28335_system.hpp"

namespace mpo_fw {

namespace {
void protected_write(uint32_t offset, uint16_t value) {
  hal::eallow();
  hal::write16(sysctrl::kBase + offset, value);
  hal::edis();
}
}  // namespace

void watchdog_enable() { protected_write(sysctrl::kWdcr, sysctrl::kWdcrEnableSlowest); }
void watchdog_disable() { protected_write(sysctrl::kWdcr, sysctrl::kWdcrDisable); }

void watchdog_service() {
  hal::eallow();
  hal::write16(sysctrl::kBase + sysctrl::kWdkey, sysctrl::kWdKey1);
  hal::write16(sysctrl::kBase + sysctrl::kWdkey, sysctrl::kWdKey2);
  hal::edis();
}

}  // namespace mpo_fw
