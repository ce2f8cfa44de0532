#include "peripherals/cpu_timer_model.hpp"

#include "target/registers/f28335_system.hpp"

namespace mpo::sim {

namespace t = mpo_fw::cpu_timer0;

uint16_t CpuTimerModel::read(uint32_t offset) {
  switch (offset) {
    case t::kTimLow: return static_cast<uint16_t>(tim_ & 0xFFFFu);
    case t::kTimHigh: return static_cast<uint16_t>(tim_ >> 16);
    case t::kPrdLow: return static_cast<uint16_t>(prd_ & 0xFFFFu);
    case t::kPrdHigh: return static_cast<uint16_t>(prd_ >> 16);
    case t::kTcr: return tcr_;
    case t::kTpr: return tpr_;
    case t::kTprh: return tprh_;
    default: return 0;
  }
}

void CpuTimerModel::write(uint32_t offset, uint16_t value, bool) {
  switch (offset) {
    case t::kPrdLow: prd_ = (prd_ & 0xFFFF0000u) | value; break;
    case t::kPrdHigh: prd_ = (prd_ & 0x0000FFFFu) | (static_cast<uint32_t>(value) << 16); break;
    case t::kTpr: tpr_ = value; break;
    case t::kTprh: tprh_ = value; break;
    case t::kTcr: {
      const bool clear_flag = value & t::kTcrFlag;
      if (value & t::kTcrReload) tim_ = prd_;
      tcr_ = static_cast<uint16_t>((value & ~(t::kTcrFlag | t::kTcrReload)) | (clear_flag ? 0 : (tcr_ & t::kTcrFlag)));
      break;
    }
    default: break;
  }
}

void CpuTimerModel::elapse_us(uint64_t us) {
  if (!running()) return;
  const uint64_t divider = ((static_cast<uint32_t>(tprh_ & 0xFFu) << 8) | (tpr_ & 0xFFu)) + 1u;
  uint64_t ticks = us * cycles_per_us_ / divider;
  while (ticks > 0) {
    if (ticks <= tim_) {
      tim_ -= static_cast<uint32_t>(ticks);
      return;
    }
    ticks -= static_cast<uint64_t>(tim_) + 1u;  // down to 0, then one tick to reload
    tim_ = prd_;
    tcr_ = static_cast<uint16_t>(tcr_ | t::kTcrFlag);
    ++periods_;
  }
}

}  // namespace mpo::sim
