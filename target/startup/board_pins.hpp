// The board's start-up (issue 5), F28335 only and UNTESTED HERE (cl2000 is not installable):
// peripheral clocks on, the GPIO mux for SPI-A, SCI-A and SCI-B, and the ADIS16407's
// chip-select line as a GPIO output.
#ifndef MPO_TARGET_F28335_BOARD_HPP
#define MPO_TARGET_F28335_BOARD_HPP

namespace mpo_fw {

void board_init();
// The ADIS16407's chip select (Adis16407ChipSelect): GPIO19 driven low while asserted.
void board_adis_chip_select(bool asserted);

}  // namespace mpo_fw

#endif
