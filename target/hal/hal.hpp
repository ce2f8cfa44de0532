// The thin HAL of issue 5: drivers touch peripherals only through these four calls, so the
// same driver and loop sources run on the F28335 (target/f28335/hal_f28335.cpp: volatile
// 16-bit accesses at the documented addresses, asm(" EALLOW")) and on the host
// (verification/peripherals/host_hal.cpp: a bus of simulated peripherals).
#ifndef MPO_TARGET_HAL_HAL_HPP
#define MPO_TARGET_HAL_HAL_HPP

#include <stdint.h>

namespace mpo_fw {
namespace hal {

// One 16-bit peripheral register (the C28x peripheral frames are 16-bit; 32-bit registers
// such as the CPU timer's TIM and PRD are two words, low word first).
uint16_t read16(uint32_t address);
void write16(uint32_t address, uint16_t value);

// EALLOW / EDIS: the protected registers (watchdog, PIE vector table, GPIO mux, clocks;
// specs/hardware-facts.md 3) are writable only in between.
void eallow();
void edis();

// Busy-waits at least `us` microseconds (the ADIS16407's stall times between SPI words).
void delay_us(uint32_t us);

}  // namespace hal
}  // namespace mpo_fw

#endif
