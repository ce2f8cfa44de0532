// The F28335 start-up (issue 18, target/startup/) on the host: every register write and CPU
// operation recorded in order by the bus, checked against TI's documented sequence
// (../shared/specs/f28335-bringup.md): the watchdog first, the PLL rules (DIVSEL 0 before
// PLLCR, MCLKOFF around it, the lock awaited before DIVSEL = 2), the flash wait states
// written only from RAM after the ramfuncs copy, EALLOW around every protected register,
// the PIE cleared before and enabled after its vectors, and a chip select that never
// glitches low. The expected values come from the fact sheet, not from the code under test.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <string>
#include <vector>

#include "peripherals/host_bus.hpp"
#include "peripherals/register_file_model.hpp"
#include "peripherals/sysctrl_model.hpp"
#include "target/hal/cpu.hpp"
#include "target/registers/f28335_system.hpp"
#include "target/startup/board_pins.hpp"
#include "target/startup/device_init.hpp"

namespace mpo::sim {
namespace {

// Addresses as the fact sheet gives them (f28335-bringup 1-5), independent of the registers header.
constexpr uint32_t kWdcr = 0x7029, kPllsts = 0x7011, kPllcr = 0x7021, kLospcp = 0x701B, kPclkcr0 = 0x701C,
                   kPclkcr3 = 0x7020;
constexpr uint32_t kFopt = 0x0A80, kFbankwait = 0x0A86, kFotpwait = 0x0A87;
constexpr uint32_t kPiectrl = 0x0CE0, kVectors = 0x0D00;
constexpr uint32_t kGpioCtrl = 0x6F80, kGpioData = 0x6FC0;

struct Board {
  HostBus bus;
  SysCtrlModel sys;
  RegisterFileModel pie{"PIE", 0x120, 0x20};  // control 0x0CE0-0x0CFF, vectors (protected) 0x0D00-0x0DFF
  RegisterFileModel flash{"flash", 8, 0};
  RegisterFileModel gpio_ctrl{"GPIO control", 0x40, 0};
  RegisterFileModel gpio_data{"GPIO data", 0x20, 0x20};
  RegisterFileModel timer1{"CPU Timer 1", 8, 8};
  Board() {
    bus.attach(0x7010, 32, &sys);
    bus.attach(0x0CE0, 0x120, &pie);
    bus.attach(0x0A80, 8, &flash);
    bus.attach(kGpioCtrl, 0x40, &gpio_ctrl);
    bus.attach(kGpioData, 0x20, &gpio_data);
    bus.attach(0x0C08, 8, &timer1);
    bus.record_trace(true);
  }
  const std::vector<BusEvent>& trace() const { return bus.trace(); }
};

using Match = std::function<bool(const BusEvent&)>;

Match write_to(uint32_t address) {
  return [address](const BusEvent& e) { return e.kind == BusEvent::write && e.address == address; };
}
Match write_in(uint32_t from, uint32_t to) {
  return [from, to](const BusEvent& e) { return e.kind == BusEvent::write && e.address >= from && e.address < to; };
}
Match cpu(const std::string& name) {
  return [name](const BusEvent& e) { return e.kind == BusEvent::cpu && e.operation == name; };
}

// Index of the first / last event matching, -1 when none.
long first(const std::vector<BusEvent>& t, const Match& m) {
  const auto it = std::find_if(t.begin(), t.end(), m);
  return it == t.end() ? -1 : static_cast<long>(it - t.begin());
}
long last(const std::vector<BusEvent>& t, const Match& m) {
  for (long i = static_cast<long>(t.size()) - 1; i >= 0; --i)
    if (m(t[static_cast<std::size_t>(i)])) return i;
  return -1;
}
std::vector<long> all(const std::vector<BusEvent>& t, const Match& m) {
  std::vector<long> out;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (m(t[i])) out.push_back(static_cast<long>(i));
  return out;
}

TEST(StartupSequence, TheWatchdogIsDisabledFirstUnderEallow) {
  Board b;
  ASSERT_EQ(mpo_fw::device_init(), mpo_fw::startup_ok);
  const auto& t = b.trace();
  ASSERT_FALSE(t.empty());
  EXPECT_EQ(t.front().kind, BusEvent::write);
  EXPECT_EQ(t.front().address, kWdcr);
  EXPECT_EQ(t.front().value, 0x0068u);  // WDDIS with WDCHK = 101
  EXPECT_TRUE(t.front().eallow);
  EXPECT_FALSE(b.sys.watchdog_enabled());
}

TEST(StartupSequence, ThePllFollowsTisRulesAndGives150MHz) {
  Board b;
  ASSERT_EQ(mpo_fw::device_init(), mpo_fw::startup_ok);
  const auto& t = b.trace();
  const long pllcr = first(t, write_to(kPllcr));
  ASSERT_GE(pllcr, 0);
  EXPECT_EQ(all(t, write_to(kPllcr)).size(), 1u);
  EXPECT_EQ(t[static_cast<std::size_t>(pllcr)].value, 10u);
  // DIVSEL (PLLSTS bits 8:7) was 0 and MCLKOFF (bit 6) set by the last PLLSTS write before PLLCR.
  const auto before = std::find_if(t.rbegin() + static_cast<long>(t.size()) - pllcr, t.rend(), write_to(kPllsts));
  ASSERT_NE(before, t.rend());
  EXPECT_EQ(before->value & 0x0180u, 0u);
  EXPECT_NE(before->value & 0x0040u, 0u);
  // The lock (PLLLOCKS, bit 0) read before DIVSEL is raised to 2 and before MCLKOFF clears.
  long locked = -1;
  for (std::size_t i = static_cast<std::size_t>(pllcr); i < t.size() && locked < 0; ++i)
    if (t[i].kind == BusEvent::read && t[i].address == kPllsts && (t[i].value & 1u)) locked = static_cast<long>(i);
  ASSERT_GT(locked, pllcr);
  const long divsel2 = first(t, [](const BusEvent& e) { return e.kind == BusEvent::write && e.address == kPllsts && ((e.value >> 7) & 3u) == 2u; });
  EXPECT_GT(divsel2, locked);
  for (long i : all(t, write_to(kPllsts))) {
    if (i > pllcr && !(t[static_cast<std::size_t>(i)].value & 0x0040u)) {
      EXPECT_GT(i, locked);
    }
  }
  EXPECT_EQ(b.sys.pll_rule_violations(), 0u);
  // SYSCLKOUT = OSCCLK x PLLCR.DIV / 2 for DIVSEL = 2 (f28335-bringup 2), with the 30 MHz crystal.
  const uint16_t pllsts = b.sys.register_word(1);
  ASSERT_EQ((pllsts >> 7) & 3u, 2u);
  const uint32_t sysclk = 30000000UL * b.sys.register_word(17) / 2u;
  EXPECT_EQ(sysclk, 150000000UL);
  EXPECT_EQ(sysclk, mpo_fw::kSysclkHz);  // what every baud rate and period assumes
  EXPECT_EQ(sysclk / (2u * b.sys.register_word(kLospcp - 0x7010)), mpo_fw::kLspclkHz);  // LSPCLK = SYSCLKOUT / (2 LOSPCP)
}

TEST(StartupSequence, EveryProtectedRegisterIsWrittenUnderEallow) {
  Board b;
  ASSERT_EQ(mpo_fw::device_init(), mpo_fw::startup_ok);
  mpo_fw::board_init();
  int protected_writes = 0;
  for (const BusEvent& e : b.trace()) {
    if (e.kind != BusEvent::write) continue;
    const bool is_protected = (e.address >= 0x7010 && e.address < 0x7030) || (e.address >= 0x0A80 && e.address < 0x0A88) ||
                              (e.address >= kVectors && e.address < 0x0E00) || (e.address >= kGpioCtrl && e.address < 0x6FC0);
    if (!is_protected) continue;
    ++protected_writes;
    EXPECT_TRUE(e.eallow) << "write of 0x" << std::hex << e.value << " to 0x" << e.address << " outside EALLOW";
  }
  EXPECT_GT(protected_writes, 256);  // the vectors alone are 256 words
  EXPECT_EQ(b.sys.unprotected_writes() + b.pie.unprotected_writes() + b.flash.unprotected_writes() +
                b.gpio_ctrl.unprotected_writes(),
            0u);
  EXPECT_FALSE(b.bus.eallow());  // EDIS at the end
}

TEST(StartupSequence, FlashWaitStatesAreSetOnlyFromRamAfterTheRamfuncsCopy) {
  Board b;
  ASSERT_EQ(mpo_fw::device_init(), mpo_fw::startup_ok);
  const auto& t = b.trace();
  const long copy = first(t, cpu("copy_ramfuncs")), begin = first(t, cpu("run_from_ram begin")),
             end = first(t, cpu("run_from_ram end"));
  ASSERT_GE(copy, 0);
  ASSERT_GT(begin, copy);
  ASSERT_GT(end, begin);
  const std::vector<long> flash_writes = all(t, write_in(0x0A80, 0x0A88));
  ASSERT_EQ(flash_writes.size(), 5u);
  for (long i : flash_writes) {
    EXPECT_GT(i, begin);
    EXPECT_LT(i, end);
  }
  const long settle = first(t, cpu("flash_pipeline_settle"));
  EXPECT_GT(settle, flash_writes.back());
  EXPECT_LT(settle, end);
  // TI's InitFlash values at 150 MHz (f28335-bringup 3).
  EXPECT_EQ(b.flash.word(kFopt - 0x0A80), 0x0001u);
  EXPECT_EQ(b.flash.word(kFbankwait - 0x0A80), 0x0505u);
  EXPECT_EQ(b.flash.word(kFotpwait - 0x0A80), 8u);
  EXPECT_EQ(b.flash.word(4), 0x01FFu);
  EXPECT_EQ(b.flash.word(5), 0x01FFu);
  // ... and only once the PLL runs at 150 MHz: after the DIVSEL = 2 write.
  EXPECT_GT(begin, last(t, write_to(kPllsts)));
}

TEST(StartupSequence, ThePieIsClearedBeforeAndEnabledAfterEveryVectorPointsAtTheDefaultHandler) {
  Board b;
  ASSERT_EQ(mpo_fw::device_init(), mpo_fw::startup_ok);
  const auto& t = b.trace();
  const long dint = first(t, cpu("disable_interrupts"));
  ASSERT_GE(dint, 0);
  EXPECT_LT(dint, first(t, write_in(kPiectrl, 0x0E00)));
  EXPECT_EQ(t[static_cast<std::size_t>(first(t, write_to(kPiectrl)))].value, 0u);  // ENPIE off first
  for (uint32_t a = 0x0CE2; a < 0x0CE2 + 24; ++a) {  // PIEIER1..12 and PIEIFR1..12
    ASSERT_GE(first(t, write_to(a)), 0) << std::hex << a;
    EXPECT_EQ(b.pie.word(a - 0x0CE0), 0u);
  }
  EXPECT_GE(first(t, cpu("clear_cpu_interrupts")), 0);
  const uint32_t handler = mpo_fw::hal::default_isr_address();
  for (uint32_t v = 0; v < 128; ++v) {
    ASSERT_EQ(b.pie.word(0x20 + 2 * v), handler & 0xFFFFu) << v;
    ASSERT_EQ(b.pie.word(0x20 + 2 * v + 1), handler >> 16) << v;
  }
  const long enable = last(t, write_to(kPiectrl));
  EXPECT_EQ(t[static_cast<std::size_t>(enable)].value & 1u, 1u);
  EXPECT_GT(enable, last(t, write_in(kVectors, 0x0E00)));
}

TEST(StartupSequence, PeripheralClocksAndPinsAreSetAndTheChipSelectNeverGlitchesLow) {
  Board b;
  ASSERT_EQ(mpo_fw::device_init(), mpo_fw::startup_ok);
  mpo_fw::board_init();
  const auto& t = b.trace();
  const uint16_t pclkcr0 = b.sys.register_word(kPclkcr0 - 0x7010), pclkcr3 = b.sys.register_word(kPclkcr3 - 0x7010);
  EXPECT_EQ(pclkcr0 & 0x0D00u, 0x0D00u);  // SPI-A b8, SCI-A b10, SCI-B b11
  EXPECT_EQ(pclkcr3 & 0x2300u, 0x2300u);  // CPU Timers 0 b8 and 1 b9, GPIOINENCLK b13
  // GPIO19 (GPA bit 19: the high words' bit 3): its latch set (GPASET) before it becomes an
  // output (GPADIR), and never cleared (GPACLEAR) during start-up.
  const long set = first(t, [](const BusEvent& e) { return e.kind == BusEvent::write && e.address == kGpioData + 3 && (e.value & 8u); });
  const long dir = first(t, [](const BusEvent& e) { return e.kind == BusEvent::write && e.address == kGpioCtrl + 0xB && (e.value & 8u); });
  ASSERT_GE(set, 0);
  ASSERT_GE(dir, 0);
  EXPECT_LT(set, dir);
  EXPECT_EQ(first(t, write_to(kGpioData + 5)), -1);
  // Asynchronous qualification (QSEL = 3) on SPISOMIA (GPIO17), SCIRXDB (GPIO23) and SCIRXDA
  // (GPIO28): GPAQSEL2 two bits per pin from GPIO16, after the GPIO input clock is on.
  const uint32_t qsel2 = b.gpio_ctrl.word(4) | (static_cast<uint32_t>(b.gpio_ctrl.word(5)) << 16);
  for (unsigned pin : {17u, 23u, 28u}) EXPECT_EQ((qsel2 >> (2 * (pin - 16))) & 3u, 3u) << "GPIO" << pin;
  EXPECT_LT(first(t, write_to(kPclkcr3)), first(t, write_in(kGpioCtrl + 4, kGpioCtrl + 6)));
  // The mux: GPIO16-18 SPI-A (1), GPIO28/29 SCI-A (1), GPIO22/23 SCI-B (3), GPIO19 a GPIO (0).
  const uint32_t mux2 = b.gpio_ctrl.word(8) | (static_cast<uint32_t>(b.gpio_ctrl.word(9)) << 16);
  for (const auto& [pin, mux] : std::vector<std::pair<unsigned, unsigned>>{{16, 1}, {17, 1}, {18, 1}, {19, 0}, {22, 3}, {23, 3}, {28, 1}, {29, 1}})
    EXPECT_EQ((mux2 >> (2 * (pin - 16))) & 3u, mux) << "GPIO" << pin;
}

// hal::delay_us counts Timer 1's SYSCLKOUT cycles on the chip: it runs free through the whole
// 32-bit range (PRD 0xFFFFFFFF, no prescaler), without an interrupt, started once its clock
// is on and the PLL runs at 150 MHz.
TEST(StartupSequence, CpuTimer1RunsFreeForDelaysOnceThePllRuns) {
  Board b;
  ASSERT_EQ(mpo_fw::device_init(), mpo_fw::startup_ok);
  const auto& t = b.trace();
  EXPECT_EQ(b.timer1.word(2), 0xFFFFu);  // PRD low
  EXPECT_EQ(b.timer1.word(3), 0xFFFFu);  // PRD high
  EXPECT_EQ(b.timer1.word(6), 0u);       // TPR
  EXPECT_EQ(b.timer1.word(7), 0u);       // TPRH
  const uint16_t tcr = b.timer1.word(4);
  EXPECT_EQ(tcr & 0x0010u, 0u);  // TSS clear: running
  EXPECT_EQ(tcr & 0x4000u, 0u);  // TIE clear: no interrupt
  const long start = last(t, write_to(0x0C08 + 4));
  EXPECT_GT(start, first(t, write_to(kPclkcr3)));
  EXPECT_GT(start, last(t, write_to(kPllsts)));
}

TEST(StartupSequence, LimpModeStopsBeforeThePllIsTouched) {
  Board b;
  b.sys.set_missing_clock(true);
  EXPECT_EQ(mpo_fw::device_init(), mpo_fw::startup_limp_mode);
  EXPECT_EQ(first(b.trace(), write_to(kPllcr)), -1);
  EXPECT_EQ(first(b.trace(), write_in(0x0A80, 0x0A88)), -1);  // nothing after the PLL either
  EXPECT_FALSE(b.bus.eallow());
}

TEST(StartupSequence, APllThatNeverLocksIsAFaultAndDivselStaysLow) {
  Board b;
  b.sys.set_lock_never(true);
  EXPECT_EQ(mpo_fw::device_init(), mpo_fw::startup_pll_no_lock);
  EXPECT_EQ((b.sys.register_word(1) >> 7) & 3u, 0u);  // never raised to /2 without a lock
  EXPECT_EQ(b.sys.register_word(1) & 0x0040u, 0u);    // MCLKOFF cleared again
  EXPECT_EQ(b.sys.pll_rule_violations(), 0u);
  EXPECT_FALSE(b.bus.eallow());
}

}  // namespace
}  // namespace mpo::sim
