// target/hal/hal.hpp and cpu.hpp on the host: every call goes to the current simulated bus;
// the CPU-core operations, which have no registers here, are entries in its trace.
#include "peripherals/host_bus.hpp"
#include "target/hal/cpu.hpp"
#include "target/hal/hal.hpp"

namespace mpo_fw {
namespace hal {

uint16_t read16(uint32_t address) { return mpo::sim::HostBus::current().read(address); }
void write16(uint32_t address, uint16_t value) { mpo::sim::HostBus::current().write(address, value); }
void eallow() { mpo::sim::HostBus::current().set_eallow(true); }
void edis() { mpo::sim::HostBus::current().set_eallow(false); }
void delay_us(uint32_t us) { mpo::sim::HostBus::current().elapse_us(us); }

void disable_interrupts() { mpo::sim::HostBus::current().cpu_operation("disable_interrupts"); }
void clear_cpu_interrupts() { mpo::sim::HostBus::current().cpu_operation("clear_cpu_interrupts"); }
void copy_ramfuncs() { mpo::sim::HostBus::current().cpu_operation("copy_ramfuncs"); }
void flash_pipeline_settle() { mpo::sim::HostBus::current().cpu_operation("flash_pipeline_settle"); }

void run_from_ram(void (*function)()) {
  mpo::sim::HostBus::current().cpu_operation("run_from_ram begin");
  function();
  mpo::sim::HostBus::current().cpu_operation("run_from_ram end");
}

// Any recognisable word pair: the host never jumps through the PIE.
uint32_t default_isr_address() { return 0x003F8000UL; }

}  // namespace hal
}  // namespace mpo_fw
