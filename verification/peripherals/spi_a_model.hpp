// A register model of the F28335's SPI-A (specs/hardware-facts.md 1) as a bus master, for
// the host build of the firmware (issue 5). Writing SPITXBUF/SPIDAT clocks one character
// into the attached slave and latches the slave's answer in SPIRXBUF with INT_FLAG set,
// but only as the real module would: nothing moves while SPISWRESET = 0 or in slave mode.
// The electrical facts of the frame (SPI mode in the standard numbering, character length,
// SCLK, TALK) go to the slave, which decides whether it understood. FIFO mode is not
// modelled and throws.
#pragma once

#include <cstdint>
#include <string>

#include "peripherals/host_bus.hpp"

namespace mpo::sim {

// What the wires carried during one character.
struct SpiFrame {
  uint16_t mosi;       // as the slave would sample it if it used the master's mode
  int standard_mode;   // 0..3, CPOL * 2 + CPHA in the Motorola numbering
  int bits;            // character length
  uint32_t sclk_hz;
  bool talk;           // TALK = 0: SPISIMO is not driven
};

class SpiSlave {
 public:
  virtual ~SpiSlave() = default;
  virtual void select(bool asserted) = 0;
  // One character while selected; returns what the slave drives on MISO.
  virtual uint16_t exchange(const SpiFrame& frame) = 0;
  virtual void elapse_us(uint64_t us) { (void)us; }
};

class SpiAModel : public Peripheral {
 public:
  static constexpr uint32_t kBase = 0x7040;
  static constexpr uint32_t kWords = 16;

  explicit SpiAModel(uint32_t lspclk_hz = 37500000u) : lspclk_hz_(lspclk_hz) {}

  void attach(SpiSlave* slave) { slave_ = slave; }
  // The chip-select line as the board's GPIO drives it (the driver's hook calls this).
  void select(bool asserted);
  // Fault injection: frames never complete (a dead clock), to test bounded waits.
  void set_hang(bool on) { hang_ = on; }

  std::string name() const override { return "SPI-A"; }
  uint16_t read(uint32_t offset) override;
  void write(uint32_t offset, uint16_t value, bool eallow) override;
  void elapse_us(uint64_t us) override;

  uint32_t sclk_hz() const;
  int standard_mode() const;
  uint64_t frames() const { return frames_; }
  uint64_t ignored_writes() const { return ignored_writes_; }

 private:
  void transmit(uint16_t value);

  uint32_t lspclk_hz_;
  uint16_t regs_[kWords] = {};
  uint16_t rxbuf_ = 0;
  SpiSlave* slave_ = nullptr;
  bool hang_ = false;
  uint64_t frames_ = 0;
  uint64_t ignored_writes_ = 0;
};

}  // namespace mpo::sim
