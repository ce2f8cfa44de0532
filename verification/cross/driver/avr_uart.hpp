/* avr_uart.hpp (C++03, ATmega2560): records out on USART0 as "MPO <record>;" for the
 * drivers run under simavr; simavr's UART model echoes each line to stderr, where
 * cross_common.sh's run_simavr finds them, and avr_halt() ("cli; sleep") makes simavr quit
 * with status 0. */
#ifndef MPO_CROSS_AVR_UART_HPP
#define MPO_CROSS_AVR_UART_HPP

#include <avr/interrupt.h>
#include <avr/io.h>
#include <avr/sleep.h>

namespace mpo_cross {

inline void uart_put(char c) {
  while ((UCSR0A & (1 << UDRE0)) == 0) {
  }
  UDR0 = static_cast<uint8_t>(c);
}

struct UartSink {
  UartSink() { UCSR0B = static_cast<uint8_t>(1 << TXEN0); }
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

inline void avr_halt() {
  cli();
  sleep_cpu();
  for (;;) {
  }
}

}  // namespace mpo_cross

#endif
