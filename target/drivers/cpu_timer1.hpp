// CPU Timer 1 as a free-running cycle counter for hal::delay_us on the F28335 (issue 18):
// started by device_init, it counts SYSCLKOUT cycles down through the whole 32-bit range
// (PRD = 0xFFFFFFFF, no prescaler, no interrupt), so a delay is a number of cycles measured,
// not a count of loop iterations whose cycle cost the compiler decides.
#ifndef MPO_TARGET_DRIVERS_CPU_TIMER1_HPP
#define MPO_TARGET_DRIVERS_CPU_TIMER1_HPP

#include <stdint.h>

namespace mpo_fw {

void cpu_timer1_start_free_running();
uint32_t cpu_timer1_count();
// Returns once at least `cycles` SYSCLKOUT cycles have passed (up to 2^32 - 1: 28.6 s).
void cpu_timer1_delay_cycles(uint32_t cycles);

}  // namespace mpo_fw

#endif
