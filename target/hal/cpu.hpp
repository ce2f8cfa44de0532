// The start-up's CPU-core operations that are not peripheral register accesses (issue 18):
// instructions, CPU registers and linker symbols on the F28335 (target/f28335/hal_f28335.cpp),
// events in the simulated bus's trace on the host (verification/peripherals/host_hal.cpp),
// so that a host test can check the start-up sequence's order against TI's documented one.
#ifndef MPO_TARGET_HAL_CPU_HPP
#define MPO_TARGET_HAL_CPU_HPP

#include <stdint.h>

namespace mpo_fw {
namespace hal {

// DINT: no maskable interrupt is taken until the PIE is set up.
void disable_interrupts();
// IER = 0 and IFR = 0 (CPU registers, not memory-mapped).
void clear_cpu_interrupts();
// Copies the `ramfuncs` section from its load address in flash to its run address in L0
// SARAM (the linker's LOAD_START / LOAD_END / RUN_START symbols).
void copy_ramfuncs();
// Calls `function`, which must be placed in `ramfuncs` (it runs from SARAM: no flash access,
// prefetch included, may be in flight while the flash settings change).
void run_from_ram(void (*function)());
// RPT #7 || NOP: the pipeline drains so that new flash settings take effect.
void flash_pipeline_settle();
// The address the PIE's 128 vectors are filled with: a handler that counts, acknowledges and
// parks (target/f28335/hal_f28335.cpp).
uint32_t default_isr_address();

}  // namespace hal
}  // namespace mpo_fw

#endif
