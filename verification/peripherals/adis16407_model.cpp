#include "peripherals/adis16407_model.hpp"

#include <stdexcept>
#include <string>

#include "target/drivers/adis16407_registers.hpp"

namespace mpo::sim {

namespace a = mpo_fw::adis16407;

namespace {
// DOUT after a write frame is "not defined" (DS-C Figure 13 note 2): a fixed pattern here.
constexpr uint16_t kUndefined = 0x5A5A;
constexpr uint16_t kFloating = 0xFFFF;

bool writable(uint16_t address) {
  return (address >= a::kXGyroOff && address <= a::kSlpCnt) || address == a::kGlobCmd;
}

bool is_output(uint16_t address) { return address >= a::kSupplyOut && address <= a::kAuxAdc; }

// Sampled one SCLK edge late: every bit moves up one place, a 1 (idle high) shifts in.
uint16_t late(uint16_t word) { return static_cast<uint16_t>((word << 1) | 1u); }
}  // namespace

Adis16407Model::Adis16407Model() : prod_id_(a::kProdIdValue) {
  // Defaults: the ADIS16405's (hardware-facts 6, psas header [S]), assumed for the 16407.
  regs_[a::kMscCtrl] = 0x0006;
  regs_[a::kSmplPrd] = 0x0001;
  regs_[a::kSensAvg] = 0x0402;
}

void Adis16407Model::set_sample(const Counts& counts) {
  for (const auto* axes : {&counts.gyro, &counts.accel, &counts.mag})
    for (int16_t c : *axes)
      if (c < -8192 || c > 8191) throw std::invalid_argument("ADIS16407 model: count " + std::to_string(c) + " is not 14-bit");
  counts_ = counts;
  new_data_ = true;
}

uint16_t Adis16407Model::reg(uint16_t address) const {
  const auto it = regs_.find(static_cast<uint16_t>(address & 0x7E));
  return it == regs_.end() ? 0 : it->second;
}

bool Adis16407Model::slow_sampling() const {
  const uint16_t smpl = reg(a::kSmplPrd);
  return (smpl & a::kSmplPrdTimeBase) || (smpl & a::kSmplPrdNsMask) >= a::kSmplPrdSlowNs;
}

// ADIS16405 figures, recalled not read (hardware-facts 6, stall time [U]).
uint32_t Adis16407Model::stall_us() const { return slow_sampling() ? 75 : 9; }

uint16_t Adis16407Model::flags() const {
  uint16_t f = 0;
  if (new_data_ && !missing_nd_) f |= a::kFlagNewData;
  if (diag_stat_ != 0) f |= a::kFlagErrorAlarm;
  return f;
}

uint16_t Adis16407Model::output_word(uint16_t address) const {
  uint16_t data = 0;
  const int axis = (address - a::kXGyroOut) / 2 % 3;
  if (address == a::kSupplyOut) data = supply_ & a::kData12Mask;
  else if (address >= a::kXGyroOut && address <= a::kZGyroOut) data = static_cast<uint16_t>(counts_.gyro[axis]);
  else if (address >= a::kXAcclOut && address <= a::kZAcclOut) data = static_cast<uint16_t>(counts_.accel[axis]);
  else if (address >= a::kXMagnOut && address <= a::kZMagnOut) data = static_cast<uint16_t>(counts_.mag[axis]);
  return static_cast<uint16_t>(flags() | (data & a::kData14Mask));
}

uint16_t Adis16407Model::read_register(uint16_t address) {
  address = static_cast<uint16_t>(address & 0x7E);
  if (is_output(address)) {
    const uint16_t word = output_word(address);
    new_data_ = false;
    return word;
  }
  if (address == a::kProdId) return prod_id_;
  if (address == a::kDiagStat) {
    const uint16_t value = diag_stat_;
    diag_stat_ = 0;  // the error flags clear on read (ADIS16405 behaviour, assumed)
    ++diag_stat_reads_;
    return value;
  }
  return reg(address);
}

void Adis16407Model::write_byte(uint16_t address7, uint16_t byte) {
  const uint16_t address = static_cast<uint16_t>(address7 & 0x7E);
  if (ignore_writes_ || !writable(address)) return;
  uint16_t& value = regs_[address];
  value = (address7 & 1u) ? static_cast<uint16_t>((value & 0x00FF) | (byte << 8))
                          : static_cast<uint16_t>((value & 0xFF00) | byte);
}

void Adis16407Model::select(bool asserted) {
  selected_ = asserted;
  if (!asserted) in_burst_ = false;  // raising CS ends a burst
}

void Adis16407Model::start_burst() {
  for (unsigned i = 0; i < a::kBurstLength; ++i) burst_[i] = output_word(a::kBurstOrder[i]);
  new_data_ = false;
  in_burst_ = true;
  burst_index_ = 0;
  ++bursts_;
}

uint16_t Adis16407Model::burst_word(const SpiFrame& frame) {
  uint16_t word = burst_[burst_index_++];
  if (burst_index_ == a::kBurstLength) in_burst_ = false;
  if (frame.sclk_hz > 1000000u) {  // burst limit, DS-C Table 7 footnote
    ++bad_frames_;
    word = static_cast<uint16_t>((word >> 1) | 0x8000u);
  }
  if (frame.standard_mode == 3) return word;
  ++bad_frames_;
  return late(word);
}

// Decodes one received frame, returns the pipelined answer of the previous one.
uint16_t Adis16407Model::command(uint16_t received) {
  const uint16_t answer = pending_;
  const uint16_t address7 = static_cast<uint16_t>((received >> 8) & a::kAddressMask);
  if (received & a::kFrameWrite) {
    write_byte(address7, received & 0x00FF);
    pending_ = kUndefined;
  } else if ((address7 & 0x7E) == a::kGlobCmd) {
    start_burst();
    pending_ = kUndefined;
  } else {
    pending_ = read_register(address7);
  }
  return answer;
}

uint16_t Adis16407Model::exchange(const SpiFrame& frame) {
  if (!selected_) return kFloating;  // DOUT is high-impedance while CS is high
  if (bus_ == Bus::kStuckOnes) return 0xFFFF;
  if (bus_ == Bus::kStuckZeros) return 0x0000;
  ++frames_;
  const bool stalled = !in_burst_ && any_frame_ && now_us_ - last_frame_us_ < stall_us();
  last_frame_us_ = now_us_;
  any_frame_ = true;
  if (frame.bits != 16) {  // the part shifts 16 bits per frame; a short frame is lost
    ++bad_frames_;
    in_burst_ = false;
    return kFloating;
  }
  if (in_burst_) return burst_word(frame);
  const bool mode3 = frame.standard_mode == 3;
  if (!mode3) ++bad_frames_;
  const uint32_t limit = slow_sampling() ? 300000u : 2000000u;
  uint16_t answer = 0;
  if (stalled || frame.sclk_hz > limit) {
    ++(stalled ? stall_violations_ : bad_frames_);
    answer = static_cast<uint16_t>((pending_ >> 1) | 0x8000u);  // the command is lost
    pending_ = kUndefined;
  } else {
    const uint16_t received = mode3 ? frame.mosi : static_cast<uint16_t>(frame.mosi << 1);
    answer = command(frame.talk ? received : kFloating);
  }
  return mode3 ? answer : late(answer);
}

}  // namespace mpo::sim
