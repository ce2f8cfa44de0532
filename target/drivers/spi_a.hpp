// SPI-A as the master of the ADIS16407 (issue 5; specs/hardware-facts.md 1 and 6):
// standard SPI mode 3, 16-bit characters, MSB first, plain (non-FIFO) mode, polled.
//
// Chip select: not SPISTEA. Whether SPISTEA stays low between back-to-back words (which the
// ADIS16407 burst needs) is unverified (hardware-facts 1, [U]), so the ADIS16407 driver
// drives chip select itself through a hook (adis16407.hpp) that the board code wires to a
// GPIO output. The GPIO mux of SPISIMOA/SPISOMIA/SPICLKA and PCLKCR0.SPIAENCLK are set by
// the board's start-up code, not here.
#ifndef MPO_TARGET_DRIVERS_SPI_A_HPP
#define MPO_TARGET_DRIVERS_SPI_A_HPP

#include <stdint.h>

#include "target/registers/f28335_system.hpp"  // kLspclkHz

namespace mpo_fw {


// SPIBRR = 37: 37.5 MHz / 38 = 0.987 MHz, within the ADIS16407's burst-read limit of
// 1 MHz (data sheet Rev C p10, footnote to Table 7) and so also within its 2 MHz limit
// for register access. One clock serves both, so the driver never switches the baud rate.
const uint16_t kSpiABrrAdis = 37u;

// Poll bound for one transfer. A 16-bit frame at 0.987 MHz lasts 16.2 us = 2430 SYSCLK
// cycles; a poll of SPISTS costs at least ~4 cycles, so about 600 polls complete a frame.
// 4096 leaves a margin of about 7 at this clock (and still covers SPIBRR = 127, 2048
// polls); beyond it the transfer is reported failed instead of hanging.
const uint32_t kSpiAMaxPolls = 4096u;

// Configures SPI-A with the module held in reset (SPISWRESET = 0) and then releases it:
// 16-bit characters, CLKPOLARITY = 1 with CLK_PHASE = 0 (standard mode 3 in TI's naming,
// hardware-facts 1), master, TALK, FIFO disabled, interrupts off, baud from `brr`.
void spi_a_init(uint16_t brr);

// One blocking 16-bit full-duplex transfer: writes SPITXBUF, polls INT_FLAG in SPISTS at
// most kSpiAMaxPolls times, reads SPIRXBUF into *rx. Returns false (and leaves *rx
// untouched) if the frame did not complete.
bool spi_a_transfer(uint16_t tx, uint16_t* rx);

}  // namespace mpo_fw

#endif
