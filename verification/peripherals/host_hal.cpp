// target/hal/hal.hpp on the host: every call goes to the current simulated bus.
#include "peripherals/host_bus.hpp"
#include "target/hal/hal.hpp"

namespace mpo_fw {
namespace hal {

uint16_t read16(uint32_t address) { return mpo::sim::HostBus::current().read(address); }
void write16(uint32_t address, uint16_t value) { mpo::sim::HostBus::current().write(address, value); }
void eallow() { mpo::sim::HostBus::current().set_eallow(true); }
void edis() { mpo::sim::HostBus::current().set_eallow(false); }
void delay_us(uint32_t us) { mpo::sim::HostBus::current().elapse_us(us); }

}  // namespace hal
}  // namespace mpo_fw
