#include "peripherals/sysctrl_model.hpp"

#include "target/registers/f28335_system.hpp"

namespace mpo::sim {

namespace s = mpo_fw::sysctrl;

namespace {
constexpr unsigned kLockReads = 3;  // any small number: the firmware must wait, however long
}

uint16_t SysCtrlModel::pllsts() const {
  uint16_t v = static_cast<uint16_t>(divsel_ << s::kDivselShift);
  if (lock_reads_left_ == 0 && !lock_never_) v |= s::kPllLocks;
  if (missing_clock_) v |= s::kMissingClock;
  if (mclkoff_) v |= s::kMissingClockOff;
  return v;
}

uint16_t SysCtrlModel::register_word(uint32_t offset) const {
  switch (offset) {
    case s::kPllsts: return pllsts();
    case s::kPllcr: return pllcr_;
    case s::kHispcp: return hispcp_;
    case s::kLospcp: return lospcp_;
    case s::kPclkcr0: return pclkcr0_;
    case s::kPclkcr3: return pclkcr3_;
    case s::kWdcr: return wdcr_;
    default: return 0;
  }
}

uint16_t SysCtrlModel::read(uint32_t offset) {
  const uint16_t v = register_word(offset);
  if (offset == s::kPllsts && lock_reads_left_ > 0) --lock_reads_left_;
  return v;
}

void SysCtrlModel::write_clock(uint32_t offset, uint16_t value) {
  switch (offset) {
    case s::kPllsts: {
      const uint16_t divsel = static_cast<uint16_t>((value & s::kDivselMask) >> s::kDivselShift);
      if (divsel >= 2 && divsel != divsel_ && (lock_reads_left_ > 0 || lock_never_)) ++pll_rule_violations_;
      divsel_ = divsel;
      mclkoff_ = (value & s::kMissingClockOff) != 0;
      return;
    }
    case s::kPllcr:
      if (divsel_ != 0 || !mclkoff_) ++pll_rule_violations_;  // "DIVSEL must be 0 before PLLCR can be changed"
      pllcr_ = static_cast<uint16_t>(value & 0x000Fu);
      lock_reads_left_ = kLockReads;
      return;
    case s::kHispcp: hispcp_ = value; return;
    case s::kLospcp: lospcp_ = value; return;
    case s::kPclkcr0: pclkcr0_ = value; return;
    case s::kPclkcr3: pclkcr3_ = value; return;
    default: return;
  }
}

void SysCtrlModel::write(uint32_t offset, uint16_t value, bool eallow) {
  if (!eallow) {
    ++unprotected_writes_;
    return;
  }
  if (offset != s::kWdcr && offset != s::kWdkey) {
    write_clock(offset, value);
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
