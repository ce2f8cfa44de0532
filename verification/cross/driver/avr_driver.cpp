/* avr_driver.cpp (C++03, ATmega2560): driver_core.hpp with the inputs from a flash array
 * (simavr has no file system). MPO_VECTOR_HEADER names the header vectors_to_header.sh
 * wrote from a vector file. Records go out on USART0 as "MPO <record>;": simavr's UART
 * model echoes each line to stderr (in colour escapes), and "cli; sleep" makes simavr quit
 * with status 0; avr_simavr.sh extracts the records (as codegen/tests/runtime_cross). */
#include <avr/pgmspace.h>

#include "avr_uart.hpp"

#include "driver_core.hpp"
#include MPO_VECTOR_HEADER

namespace {

class FlashSource {
 public:
  FlashSource() : k_(0) {}
  bool next(mpo_driver::Inputs* in) {
    if (k_ == MPO_VECTOR_SAMPLES) return false;
    int32_t f[mpo_driver::kInputFields];
    for (int i = 0; i < mpo_driver::kInputFields; ++i)
      f[i] = static_cast<int32_t>(pgm_read_dword(&mpo_vector_inputs[k_][i]));
    *in = mpo_driver::inputs_from(f);
    ++k_;
    return true;
  }

 private:
  int k_;
};

}  // namespace

int main() {
  FlashSource source;
  mpo_cross::UartSink sink;
  mpo_driver::run(source, sink);
  mpo_cross::avr_halt();
}
