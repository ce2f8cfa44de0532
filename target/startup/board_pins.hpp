// The board's pins (issues 5, 18): the GPIO mux for SPI-A, SCI-A and SCI-B, asynchronous
// input qualification on their inputs, and the ADIS16407's chip select as a GPIO output
// that never glitches low at boot. Portable (HAL only), so the host checks the order of its
// writes (verification/peripherals/tests/startup_sequence_test.cpp).
#ifndef MPO_TARGET_STARTUP_BOARD_PINS_HPP
#define MPO_TARGET_STARTUP_BOARD_PINS_HPP

namespace mpo_fw {

// After device_init (GPIOINENCLK must be on for the qualification to act).
void board_init();
// The ADIS16407's chip select (Adis16407ChipSelect): GPIO19 driven low while asserted.
void board_adis_chip_select(bool asserted);

}  // namespace mpo_fw

#endif
