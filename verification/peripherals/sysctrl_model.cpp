#include "peripherals/sysctrl_model.hpp"

#include "target/registers/f28335_system.hpp"

namespace mpo::sim {

namespace s = mpo_fw::sysctrl;

uint16_t SysCtrlModel::read(uint32_t offset) { return offset == s::kWdcr ? wdcr_ : 0; }

void SysCtrlModel::write(uint32_t offset, uint16_t value, bool eallow) {
  if (offset != s::kWdcr && offset != s::kWdkey) return;
  if (!eallow) {
    ++unprotected_writes_;
    return;
  }
  if (offset == s::kWdkey) {
    if (value == s::kWdKey1) {
      key_armed_ = true;
    } else if (value == s::kWdKey2 && key_armed_) {
      since_service_us_ = 0;
      ++services_;
      key_armed_ = false;
    } else {
      key_armed_ = false;
    }
    return;
  }
  wdcr_ = value;
  if (((value >> 3) & 0x7u) != 0x5u) {  // a wrong WDCHK resets the chip at once
    ++resets_;
    return;
  }
  enabled_ = !(value & 0x0040u);
  const unsigned prescale = value & 0x7u;  // WDCLK / 1 for 000 and 001, else / 2^(WDPS - 1)
  const uint64_t divide = prescale <= 1 ? 1u : (1u << (prescale - 1));
  timeout_us_ = 512u * 256u * divide * 1000000u / 30000000u;
  since_service_us_ = 0;
}

void SysCtrlModel::elapse_us(uint64_t us) {
  if (!enabled_) return;
  since_service_us_ += us;
  if (since_service_us_ > timeout_us_) {
    ++resets_;
    since_service_us_ = 0;
  }
}

}  // namespace mpo::sim
