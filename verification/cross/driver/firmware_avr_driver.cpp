/* firmware_avr_driver.cpp (C++03, ATmega2560): firmware_core.hpp over a capture held in
 * flash (MPO_CAPTURE_HEADER, written by firmware_simavr.sh), records out on USART0 as
 * "MPO <record>;" as avr_driver.cpp does; "cli; sleep" ends the simavr run. */
#include <avr/interrupt.h>
#include <avr/io.h>
#include <avr/pgmspace.h>
#include <avr/sleep.h>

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

void uart_put(char c) {
  while ((UCSR0A & (1 << UDRE0)) == 0) {
  }
  UDR0 = static_cast<uint8_t>(c);
}

struct UartSink {
  void begin() {
    uart_put('M');
    uart_put('P');
    uart_put('O');
    uart_put(' ');
  }
  void put(char c) { uart_put(c); }
  void end() {
    uart_put(';');
    uart_put('\n');
  }
};

}  // namespace

int main() {
  UCSR0B = static_cast<uint8_t>(1 << TXEN0);
  FlashSource source;
  UartSink sink;
  mpo_cross::run_firmware_core(source, sink);
  cli();
  sleep_cpu();
  for (;;) {
  }
}
