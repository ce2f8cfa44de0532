#include "board.hpp"

#include <stdint.h>

#include "target/hal/hal.hpp"
#include "target/registers/f28335_system.hpp"

namespace mpo_fw {

namespace {

// GPIO registers [U: TI's DSP2833x_Gpio.h layout from memory, not checked here]: control
// at 0x6F80 (GPAMUX2 +8/+9, GPADIR +0xA/+0xB, 32-bit as two words, low first), data at
// 0x6FC0 (GPASET +2/+3, GPACLEAR +4/+5).
const uint32_t kGpamux2Low = gpio::kCtrlBase + 0x8u, kGpamux2High = gpio::kCtrlBase + 0x9u;
const uint32_t kGpadirHigh = gpio::kCtrlBase + 0xBu;
const uint32_t kGpasetHigh = 0x6FC3u, kGpaclearHigh = 0x6FC5u;
const uint16_t kGpio19 = 0x0008u;  // bit 19 of GPA: bit 3 of the high word

// PCLKCR0 [U: bit positions from memory]: SPIAENCLK 8, SCIAENCLK 10, SCIBENCLK 11.
const uint16_t kPclkcr0SpiSciAB = 0x0D00u;

}  // namespace

void board_init() {
  hal::eallow();
  hal::write16(sysctrl::kBase + sysctrl::kPclkcr0, kPclkcr0SpiSciAB);
  // GPIO16 SPISIMOA, 17 SPISOMIA, 18 SPICLKA (mux 1, hardware-facts 1 [V]); GPIO19 left a
  // GPIO for the chip select; GPIO22 / 23 SCITXDB / SCIRXDB (mux 3 [U]); GPIO28 / 29
  // SCIRXDA / SCITXDA (mux 1, hardware-facts 2 [V]).
  hal::write16(kGpamux2Low, 0xF015u);
  hal::write16(kGpamux2High, 0x0500u);
  hal::write16(kGpadirHigh, kGpio19);  // GPIO19 an output
  hal::edis();
  board_adis_chip_select(false);
}

void board_adis_chip_select(bool asserted) { hal::write16(asserted ? kGpaclearHigh : kGpasetHigh, kGpio19); }

}  // namespace mpo_fw
