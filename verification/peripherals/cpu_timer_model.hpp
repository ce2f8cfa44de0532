// CPU Timer 0 (specs/hardware-facts.md 3): TIM counts down once per (TDDR + 1) SYSCLKOUT
// cycles from PRD; at 0 it reloads and sets TIF. Time passes in whole microseconds
// (150 cycles each at 150 MHz).
#pragma once

#include <cstdint>

#include "peripherals/host_bus.hpp"

namespace mpo::sim {

class CpuTimerModel : public Peripheral {
 public:
  explicit CpuTimerModel(uint32_t sysclk_hz = 150000000u) : cycles_per_us_(sysclk_hz / 1000000u) {}
  std::string name() const override { return "CPU Timer 0"; }
  uint16_t read(uint32_t offset) override;
  void write(uint32_t offset, uint16_t value, bool eallow) override;
  void elapse_us(uint64_t us) override;

  uint32_t period_register() const { return prd_; }
  bool running() const { return !(tcr_ & 0x0010u); }
  uint64_t periods() const { return periods_; }

 private:
  uint32_t cycles_per_us_;
  uint32_t tim_ = 0xFFFFFFFFu, prd_ = 0xFFFFFFFFu;
  uint16_t tcr_ = 0x0010u, tpr_ = 0, tprh_ = 0;
  uint64_t periods_ = 0;
};

}  // namespace mpo::sim
