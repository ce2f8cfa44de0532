// CPU Timer 1's delay (issue 18, target/drivers/cpu_timer1.hpp) against a counter that moves
// on by a fixed number of cycles at every read, as a free-running timer does while the CPU
// polls it: the delay returns as soon as, and not before, the cycles asked for have passed,
// also when the count wraps through 0 during the delay (start - now modulo 2^32).
#include <gtest/gtest.h>

#include <cstdint>

#include "target/drivers/cpu_timer1.hpp"
#include "target/hal/hal.hpp"

namespace {

// A down-counter at Timer 1's TIM words: every read of the high word (the first of each
// count) takes kCyclesPerRead cycles off.
struct FreeRunningCounter {
  uint32_t tim = 0;
  uint64_t cycles = 0;  // passed since the test began
  static constexpr uint32_t kCyclesPerRead = 7;
} g_counter;

}  // namespace

// The HAL for this test executable alone: firmware_tests links no simulated bus.
namespace mpo_fw {
namespace hal {
uint16_t read16(uint32_t address) {
  if (address == 0x0C09u) {  // TIM high
    g_counter.tim -= FreeRunningCounter::kCyclesPerRead;
    g_counter.cycles += FreeRunningCounter::kCyclesPerRead;
    return static_cast<uint16_t>(g_counter.tim >> 16);
  }
  if (address == 0x0C08u) return static_cast<uint16_t>(g_counter.tim & 0xFFFFu);  // TIM low
  return 0;
}
void write16(uint32_t, uint16_t) {}
void eallow() {}
void edis() {}
void delay_us(uint32_t) {}
}  // namespace hal
}  // namespace mpo_fw

namespace {

uint64_t delay_from(uint32_t start, uint32_t cycles) {
  g_counter.tim = start;
  g_counter.cycles = 0;
  mpo_fw::cpu_timer1_delay_cycles(cycles);
  return g_counter.cycles;
}

TEST(CpuTimer1, ADelayLastsAtLeastItsCyclesAndAtMostOnePollMore) {
  for (const uint32_t cycles : {0u, 1u, 150u, 31500u, 1000000u}) {
    const uint64_t took = delay_from(0x80000000u, cycles);
    EXPECT_GE(took, cycles) << cycles;
    // The start's reading and each poll's: at most two counts' worth past the target.
    EXPECT_LE(took, static_cast<uint64_t>(cycles) + 4 * FreeRunningCounter::kCyclesPerRead) << cycles;
  }
}

TEST(CpuTimer1, ADelayAcrossTheCountersWrapThroughZero) {
  const uint64_t took = delay_from(1000u, 31500u);  // 1000 cycles to 0, then on from 0xFFFFFFFF
  EXPECT_GE(took, 31500u);
  EXPECT_LE(took, 31500u + 4 * FreeRunningCounter::kCyclesPerRead);
}

}  // namespace
