// SCI-A/B of the F28335 as the firmware sees it (issue 5): the registers of
// target/registers/f28335_sci.hpp, a 16-word receive FIFO with per-character framing and
// parity flags and the overflow flag, fed by a serial line (SerialSource) as simulated time
// passes. A character arrives only as sent when the SCI is out of reset, receiving, 8N1 and
// within 2 % of the line's baud; otherwise it arrives damaged, with a framing error, as a
// real UART would receive a wrong-rate or wrong-format line.
#pragma once

#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "peripherals/host_bus.hpp"

namespace mpo::sim {

class SciModel;

// Whatever drives the SCI's receive line: told the time, it delivers what has arrived.
class SerialSource {
 public:
  virtual ~SerialSource() = default;
  virtual void advance(uint64_t now_us, SciModel& sci) = 0;
};

struct LineFlags {
  bool framing = false;
  bool parity = false;
};

class SciModel : public Peripheral {
 public:
  explicit SciModel(std::string name, uint32_t lspclk_hz = 37500000u);
  std::string name() const override { return name_; }
  uint16_t read(uint32_t offset) override;
  void write(uint32_t offset, uint16_t value, bool eallow) override;
  void elapse_us(uint64_t us) override;

  void connect(SerialSource* source) { source_ = source; }
  // One character off the line at `line_baud`, with injected line faults.
  void receive(uint16_t octet, uint32_t line_baud, LineFlags flags = {});

  double configured_baud() const;
  uint64_t overflows() const { return overflows_; }
  // What the SCI sent on its transmit line, octet by octet, at its configured baud.
  const std::vector<uint8_t>& transmitted() const { return transmitted_; }
  // Writes to SCITXBUF while the 16-word transmit FIFO was full (a driver defect).
  uint64_t transmit_overflows() const { return transmit_overflows_; }

 private:
  bool accepts(uint32_t line_baud) const;

  std::string name_;
  uint32_t lspclk_hz_;
  uint16_t ccr_ = 0, ctl1_ = 0, hbaud_ = 0, lbaud_ = 0, fftx_ = 0, ffrx_ = 0;
  std::deque<uint16_t> fifo_;  // SCIRXBUF words: data and SCIFFFE / SCIFFPE
  bool overflow_ = false;
  bool rx_error_ = false;
  uint64_t overflows_ = 0;
  uint64_t now_us_ = 0;
  SerialSource* source_ = nullptr;
  std::deque<uint8_t> tx_fifo_;
  std::vector<uint8_t> transmitted_;
  double tx_busy_until_us_ = 0.0;  // the shift register's current octet ends then
  uint64_t transmit_overflows_ = 0;
  void transmit_until(uint64_t now_us);
};

}  // namespace mpo::sim
