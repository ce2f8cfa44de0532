#include "board_pins.hpp"

#include <stdint.h>

#include "target/hal/hal.hpp"
#include "target/registers/f28335_system.hpp"

namespace mpo_fw {

namespace {

const uint16_t kGpio19 = 0x0008u;  // bit 19 of GPA: bit 3 of the high word

// GPAMUX2, two bits per pin from GPIO16 [V: f28335-bringup 5]: GPIO16 SPISIMOA, 17
// SPISOMIA, 18 SPICLKA (mux 1); GPIO19 left a GPIO for the chip select; GPIO22 / 23 SCITXDB
// / SCIRXDB (mux 3); GPIO28 / 29 SCIRXDA / SCITXDA (mux 1, high word bits 9:8 and 11:10).
const uint16_t kMux2Low = 0xF015u, kMux2High = 0x0500u;

// GPAQSEL2 = 3 (asynchronous) on the peripheral inputs [V: f28335-bringup 5: TI sets it for
// SPI and SCI inputs; the reset default, synchronous to SYSCLKOUT, is for GPIO inputs]:
// GPIO17 SPISOMIA (bits 3:2) and GPIO23 SCIRXDB (bits 15:14) in the low word, GPIO28
// SCIRXDA (bits 25:24, the high word's 9:8).
const uint16_t kQsel2LowAsync = 0xC00Cu, kQsel2HighAsync = 0x0300u;

void write_ctrl(uint32_t offset, uint16_t value) { hal::write16(gpio::kCtrlBase + offset, value); }

}  // namespace

void board_init() {
  hal::eallow();
  // The output latch high before the pin becomes an output [V: f28335-bringup 5]: the
  // ADIS16407 never sees its chip select low while the SPI is not set up.
  board_adis_chip_select(false);
  write_ctrl(gpio::kGpamux2Low, kMux2Low);
  write_ctrl(gpio::kGpamux2High, kMux2High);
  write_ctrl(gpio::kGpaqsel2Low, kQsel2LowAsync);
  write_ctrl(gpio::kGpaqsel2High, kQsel2HighAsync);
  write_ctrl(gpio::kGpadirHigh, kGpio19);  // GPIO19 an output
  hal::edis();
}

void board_adis_chip_select(bool asserted) {
  hal::write16(gpio::kDataBase + (asserted ? gpio::kGpaclearHigh : gpio::kGpasetHigh), kGpio19);
}

}  // namespace mpo_fw
