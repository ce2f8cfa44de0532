// A model of the ADIS16407 on the SPI-A model (issue 5), answering only what the real part
// answers (data sheet Rev C p10 and the register table target/drivers/adis16407_registers.hpp):
// mode 3, 16-bit frames, SCLK <= 2 MHz (<= 1 MHz in a burst, <= 300 kHz with slow
// sampling), pipelined reads (a read's answer comes in the next frame), one-byte writes,
// the burst started by a read of GLOB_CMD (0x4200; the ADIS16405's 0x3E00 is just a read
// of SLP_CNT here), and the stall time between frames outside a burst.
//
// Wrong use answers wrongly, deterministically: a frame in another SPI mode is sampled
// one bit late both ways (command and answer shifted left by one); a frame of other than
// 16 bits is ignored and answered 0xFFFF; a too-fast clock or a stall violation loses the
// command and answers garbage. Each is counted. Not modelled: the gyro range's effect on
// the counts (the test serves counts at the configured range), GLOB_CMD actions, alarms,
// the barometer and temperature values (served as 0).
#pragma once

#include <array>
#include <cstdint>
#include <map>

#include "peripherals/spi_a_model.hpp"

namespace mpo::sim {

class Adis16407Model : public SpiSlave {
 public:
  enum class Bus { kOk, kStuckZeros, kStuckOnes };
  struct Counts {
    std::array<int16_t, 3> gyro{}, accel{}, mag{};
  };

  Adis16407Model();

  // A new sample (14-bit counts, range checked): sets ND until it is read.
  void set_sample(const Counts& counts);
  void set_supply(uint16_t counts12) { supply_ = counts12; }
  void set_prod_id(uint16_t id) { prod_id_ = id; }
  // Nonzero flags set EA in every output word until DIAG_STAT is read (which clears them).
  void set_diag_stat(uint16_t flags) { diag_stat_ = flags; }
  void set_missing_nd(bool on) { missing_nd_ = on; }  // ND stays clear even on new data
  void set_bus(Bus bus) { bus_ = bus; }
  void set_ignore_writes(bool on) { ignore_writes_ = on; }

  // Register contents as the part holds them (for checking what the driver wrote).
  uint16_t reg(uint16_t address) const;

  uint64_t frames() const { return frames_; }
  uint64_t bursts() const { return bursts_; }
  uint64_t stall_violations() const { return stall_violations_; }
  uint64_t bad_frames() const { return bad_frames_; }
  uint64_t diag_stat_reads() const { return diag_stat_reads_; }

  void select(bool asserted) override;
  uint16_t exchange(const SpiFrame& frame) override;
  void elapse_us(uint64_t us) override { now_us_ += us; }

 private:
  bool slow_sampling() const;
  uint32_t stall_us() const;
  uint16_t flags() const;
  uint16_t output_word(uint16_t address) const;
  uint16_t read_register(uint16_t address);
  void write_byte(uint16_t address7, uint16_t byte);
  void start_burst();
  uint16_t burst_word(const SpiFrame& frame);
  uint16_t command(uint16_t received);

  std::map<uint16_t, uint16_t> regs_;  // writable and identification registers
  Counts counts_;
  uint16_t supply_ = 0x0814;           // ~5.0 V at 2.418 mV per LSB
  uint16_t prod_id_;
  uint16_t diag_stat_ = 0;
  bool new_data_ = false;
  bool missing_nd_ = false;
  bool ignore_writes_ = false;
  Bus bus_ = Bus::kOk;

  bool selected_ = false;
  bool in_burst_ = false;
  std::array<uint16_t, 14> burst_{};
  unsigned burst_index_ = 0;
  uint16_t pending_ = 0;  // the answer the next frame carries
  uint64_t now_us_ = 0;
  uint64_t last_frame_us_ = 0;
  bool any_frame_ = false;

  uint64_t frames_ = 0, bursts_ = 0, stall_violations_ = 0, bad_frames_ = 0, diag_stat_reads_ = 0;
};

}  // namespace mpo::sim
