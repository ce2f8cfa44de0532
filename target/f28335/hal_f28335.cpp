// target/hal/hal.hpp on the F28335 (issue 5). UNTESTED HERE: TI's cl2000 is not installable
// on this project's machines (DESIGN.md 6); the host build never compiles this folder.
// Peripheral frames are 16-bit words at their documented addresses (registers/*.hpp);
// pointers are 32 bits on the C28x (SPRU514, specs/hardware-facts.md 4).
#include "target/hal/hal.hpp"

namespace mpo_fw {
namespace hal {

uint16_t read16(uint32_t address) { return *reinterpret_cast<volatile uint16_t*>(address); }

void write16(uint32_t address, uint16_t value) { *reinterpret_cast<volatile uint16_t*>(address) = value; }

// The macros of TI's DSP2833x_Device.h, as the instructions they stand for.
void eallow() { __asm(" EALLOW"); }
void edis() { __asm(" EDIS"); }

// At least `us` microseconds at SYSCLKOUT = 150 MHz: each iteration of the volatile loop
// takes at least one cycle, so 150 iterations are at least 1 us (longer in practice, which
// only lengthens the ADIS16407's stall times, never shortens them).
void delay_us(uint32_t us) {
  for (uint32_t u = 0; u < us; ++u)
    for (volatile uint16_t i = 0; i < 150u; ++i) {
    }
}

}  // namespace hal
}  // namespace mpo_fw
