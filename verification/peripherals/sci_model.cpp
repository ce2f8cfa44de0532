#include "peripherals/sci_model.hpp"

#include <cmath>

#include "target/registers/f28335_sci.hpp"

namespace mpo::sim {

namespace sci = mpo_fw::sci;

namespace {
const std::size_t kFifoDepth = 16;  // the 5-bit RXFFST field (hardware-facts 1)
}

SciModel::SciModel(std::string name, uint32_t lspclk_hz) : name_(std::move(name)), lspclk_hz_(lspclk_hz) {}

double SciModel::configured_baud() const {
  const unsigned brr = (static_cast<unsigned>(hbaud_) << 8) | lbaud_;
  return brr == 0 ? lspclk_hz_ / 16.0 : lspclk_hz_ / ((brr + 1.0) * 8.0);
}

bool SciModel::accepts(uint32_t line_baud) const {
  const bool eight_n_one = (ccr_ & (sci::kSciccrCharMask | sci::kSciccrParityEnable | sci::kSciccrTwoStopBits)) == 0x0007u;
  return eight_n_one && std::abs(configured_baud() / line_baud - 1.0) <= 0.02;
}

void SciModel::receive(uint16_t octet, uint32_t line_baud, LineFlags flags) {
  if (!(ctl1_ & sci::kScictl1SwReset) || !(ctl1_ & sci::kScictl1RxEnable)) return;  // in reset or not receiving
  uint16_t word = static_cast<uint16_t>(octet & 0xFFu);
  if (!accepts(line_baud)) {
    word = static_cast<uint16_t>(((octet * 37u) ^ 0x5Au) & 0xFFu);  // a mis-sampled character
    flags.framing = true;
  }
  if (flags.framing) word = static_cast<uint16_t>(word | sci::kScirxbufFraming);
  if (flags.parity) word = static_cast<uint16_t>(word | sci::kScirxbufParity);
  if (flags.framing || flags.parity) rx_error_ = true;
  if (fifo_.size() >= kFifoDepth) {
    overflow_ = true;
    ++overflows_;
    return;
  }
  fifo_.push_back(word);
}

uint16_t SciModel::read(uint32_t offset) {
  switch (offset) {
    case sci::kSciccr: return ccr_;
    case sci::kScictl1: return ctl1_;
    case sci::kScihbaud: return hbaud_;
    case sci::kScilbaud: return lbaud_;
    case sci::kScirxst: return static_cast<uint16_t>(rx_error_ ? sci::kScirxstRxError | sci::kScirxstFraming : 0u);
    case sci::kScirxbuf: {
      if (fifo_.empty()) return 0;
      const uint16_t w = fifo_.front();
      fifo_.pop_front();
      return w;
    }
    case sci::kSciffTx: return static_cast<uint16_t>((fftx_ & ~sci::kSciffTxStatusMask) | (tx_fifo_.size() << 8));
    case sci::kSciffRx:
      return static_cast<uint16_t>((ffrx_ & 0x3FFFu & ~sci::kSciffRxStatusMask) | (fifo_.size() << sci::kSciffRxStatusShift) |
                                   (overflow_ ? sci::kSciffRxOverflow : 0u));
    default: return 0;
  }
}

void SciModel::write(uint32_t offset, uint16_t value, bool) {
  switch (offset) {
    case sci::kSciccr: ccr_ = value; break;
    case sci::kScictl1:
      ctl1_ = value;
      if (!(value & sci::kScictl1SwReset)) rx_error_ = false;  // SWRESET = 0 clears the flags
      break;
    case sci::kScihbaud: hbaud_ = value; break;
    case sci::kScilbaud: lbaud_ = value; break;
    case sci::kSciffTx: fftx_ = value; break;
    case sci::kScitxbuf:
      if (!(ctl1_ & sci::kScictl1SwReset) || !(ctl1_ & sci::kScictl1TxEnable)) break;  // in reset: lost
      if (tx_fifo_.size() >= kFifoDepth) {
        ++transmit_overflows_;
        break;
      }
      if (tx_fifo_.empty() && tx_busy_until_us_ < static_cast<double>(now_us_)) tx_busy_until_us_ = static_cast<double>(now_us_);
      tx_fifo_.push_back(static_cast<uint8_t>(value & 0xFFu));
      break;
    case sci::kSciffRx:
      if (value & sci::kSciffRxOverflowClear) overflow_ = false;
      if (!(value & 0x2000u)) fifo_.clear();  // RXFIFORESET = 0 empties the FIFO
      ffrx_ = static_cast<uint16_t>(value & ~sci::kSciffRxOverflowClear);
      break;
    default: break;
  }
}

// Each octet leaves the shift register 10 bit times (8N1) after the previous one.
void SciModel::transmit_until(uint64_t now_us) {
  const double octet_us = 10.0 * 1e6 / configured_baud();
  while (!tx_fifo_.empty() && tx_busy_until_us_ + octet_us <= static_cast<double>(now_us)) {
    tx_busy_until_us_ += octet_us;
    transmitted_.push_back(tx_fifo_.front());
    tx_fifo_.pop_front();
  }
}

void SciModel::elapse_us(uint64_t us) {
  now_us_ += us;
  transmit_until(now_us_);
  if (source_) source_->advance(now_us_, *this);
}

}  // namespace mpo::sim
