#include "cpu_timer1.hpp"

#include "target/drivers/cpu_timer0.hpp"
#include "target/hal/hal.hpp"
#include "target/registers/f28335_system.hpp"

namespace mpo_fw {

namespace {
void set(uint32_t offset, uint16_t v) { hal::write16(cpu_timer1::kBase + offset, v); }
}  // namespace

void cpu_timer1_start_free_running() {
  using namespace cpu_timer0;  // the same register layout and TCR bits
  set(kTcr, kTcrStop);
  set(kPrdLow, 0xFFFFu);
  set(kPrdHigh, 0xFFFFu);
  set(kTpr, 0);
  set(kTprh, 0);
  set(kTcr, static_cast<uint16_t>(kTcrStop | kTcrReload | kTcrSoft | kTcrFree | kTcrFlag));
  set(kTcr, static_cast<uint16_t>(kTcrSoft | kTcrFree));  // running, no interrupt
}

uint32_t cpu_timer1_count() { return cpu_timer_count_at(cpu_timer1::kBase); }

// The counter counts down through 2^32 values, so start - now (mod 2^32) is the cycles
// elapsed, across a reload too.
void cpu_timer1_delay_cycles(uint32_t cycles) {
  const uint32_t start = cpu_timer1_count();
  while (static_cast<uint32_t>(start - cpu_timer1_count()) < cycles) {
  }
}

}  // namespace mpo_fw
