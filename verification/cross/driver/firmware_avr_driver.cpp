/* firmware_avr_driver.cpp (C++03, ATmega2560): firmware_core.hpp over a capture held in
 * flash (MPO_CAPTURE_HEADER, written by firmware_simavr.sh), records out on USART0 as
 * "MPO <record>;" as avr_driver.cpp does; "cli; sleep" ends the simavr run. */
#include <avr/pgmspace.h>

#include "avr_uart.hpp"

#include "firmware_core.hpp"
#include MPO_CAPTURE_HEADER

namespace {

class FlashSource {
 public:
  FlashSource() : k_(0) {}
  bool next(uint16_t* octet) {
    if (k_ == mpo_capture_octets) return false;
    *octet = pgm_read_byte(&mpo_capture[k_]);
    ++k_;
    return true;
  }

 private:
  uint32_t k_;
};

}  // namespace

int main() {
  FlashSource source;
  mpo_cross::UartSink sink;
  mpo_cross::run_firmware_core(source, sink);
  mpo_cross::avr_halt();
}
