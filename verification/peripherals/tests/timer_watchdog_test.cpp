// CPU Timer 0 and the watchdog drivers against their models (issue 5).
#include <gtest/gtest.h>

#include "peripherals/cpu_timer_model.hpp"
#include "peripherals/host_bus.hpp"
#include "peripherals/sysctrl_model.hpp"
#include "target/drivers/cpu_timer0.hpp"
#include "target/drivers/watchdog.hpp"
#include "target/registers/f28335_system.hpp"

TEST(CpuTimer0, FiftyHertzAtOneHundredFiftyMegahertz) {
  // hardware-facts 3: 3,000,000 cycles per period, PRD = 2,999,999 (ConfigCpuTimer(150, 20000)).
  EXPECT_EQ(mpo_fw::cpu_timer0_period_register(150000000u, 50u), 2999999u);
  mpo::sim::HostBus bus;
  mpo::sim::CpuTimerModel timer;
  bus.attach(mpo_fw::cpu_timer0::kBase, 8, &timer);
  mpo_fw::cpu_timer0_start(mpo_fw::kSysclkHz, 50);
  EXPECT_TRUE(timer.running());
  EXPECT_EQ(timer.period_register(), 2999999u);
  int elapsed = 0;
  for (int ms = 1; ms <= 1000; ++ms) {
    bus.elapse_us(1000);
    if (mpo_fw::cpu_timer0_period_elapsed()) ++elapsed;
  }
  EXPECT_EQ(elapsed, 50);
  EXPECT_FALSE(mpo_fw::cpu_timer0_period_elapsed());  // TIF was cleared
}

TEST(CpuTimer0, CyclesBetweenReadings) {
  mpo::sim::HostBus bus;
  mpo::sim::CpuTimerModel timer;
  bus.attach(mpo_fw::cpu_timer0::kBase, 8, &timer);
  mpo_fw::cpu_timer0_start(mpo_fw::kSysclkHz, 50);
  bus.elapse_us(1000);
  const uint32_t before = mpo_fw::cpu_timer0_count();
  bus.elapse_us(37);  // 37 us = 5550 cycles
  EXPECT_EQ(mpo_fw::cpu_timer0_cycles_between(before, mpo_fw::cpu_timer0_count(), 2999999u), 5550u);
  EXPECT_EQ(mpo_fw::cpu_timer0_cycles_between(10u, 2999990u, 2999999u), 20u);  // across the reload
}

TEST(Watchdog, ServicedEachPeriodItNeverFires) {
  mpo::sim::HostBus bus;
  mpo::sim::SysCtrlModel sys;
  bus.attach(mpo_fw::sysctrl::kBase, 32, &sys);
  mpo_fw::watchdog_enable();
  EXPECT_TRUE(sys.watchdog_enabled());
  for (int k = 0; k < 500; ++k) {  // 10 s of 50 Hz periods
    bus.elapse_us(20000);
    mpo_fw::watchdog_service();
  }
  EXPECT_EQ(sys.watchdog_resets(), 0u);
  EXPECT_EQ(sys.services(), 500u);
  EXPECT_EQ(sys.unprotected_writes(), 0u);
  bus.elapse_us(mpo_fw::sysctrl::kWatchdogTimeoutUs + 1000);  // a stalled loop
  EXPECT_EQ(sys.watchdog_resets(), 1u);
}

TEST(Watchdog, WithoutEallowTheKeyIsLost) {
  mpo::sim::HostBus bus;
  mpo::sim::SysCtrlModel sys;
  bus.attach(mpo_fw::sysctrl::kBase, 32, &sys);
  mpo_fw::watchdog_enable();
  bus.write(mpo_fw::sysctrl::kBase + mpo_fw::sysctrl::kWdkey, 0x55);
  bus.write(mpo_fw::sysctrl::kBase + mpo_fw::sysctrl::kWdkey, 0xAA);
  EXPECT_EQ(sys.services(), 0u);
  EXPECT_EQ(sys.unprotected_writes(), 2u);
}
