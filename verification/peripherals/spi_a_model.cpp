#include "peripherals/spi_a_model.hpp"

#include <stdexcept>

#include "target/registers/f28335_spi.hpp"

namespace mpo::sim {

namespace r = mpo_fw::f28335::spi;

void SpiAModel::select(bool asserted) {
  if (slave_) slave_->select(asserted);
}

uint32_t SpiAModel::sclk_hz() const {
  const uint16_t brr = regs_[r::kSpiBrr] & 0x7F;
  return brr < 3 ? lspclk_hz_ / 4 : lspclk_hz_ / (brr + 1u);  // SPRUI07 p557
}

// TI's CLK_PHASE = 0 shifts on the edge that leaves idle; standard CPHA = 0 samples on it
// (hardware-facts 1: POL = 1, PHA = 0 is mode 3). So standard CPHA = 1 - CLK_PHASE.
int SpiAModel::standard_mode() const {
  const int cpol = (regs_[r::kSpiCcr] & r::kCcrClkPolarity) ? 1 : 0;
  const int cpha = (regs_[r::kSpiCtl] & r::kCtlClkPhase) ? 0 : 1;
  return cpol * 2 + cpha;
}

uint16_t SpiAModel::read(uint32_t offset) {
  if (offset == r::kSpiRxBuf) {
    regs_[r::kSpiSts] &= static_cast<uint16_t>(~(r::kStsIntFlag | r::kStsOverrun));
    return rxbuf_;
  }
  if (offset == r::kSpiRxEmu) return rxbuf_;  // the emulation copy: no flag side effects
  return regs_[offset];
}

void SpiAModel::write(uint32_t offset, uint16_t value, bool eallow) {
  (void)eallow;  // the SPI registers are not EALLOW-protected
  if (offset == r::kSpiTxBuf || offset == r::kSpiDat) {
    transmit(value);
    return;
  }
  if (offset == r::kSpiSts || offset == r::kSpiRxBuf || offset == r::kSpiRxEmu) return;  // read-only here
  regs_[offset] = value;
  if (offset == r::kSpiCcr && !(value & r::kCcrSpiSwReset)) regs_[r::kSpiSts] = 0;  // reset clears the flags
}

void SpiAModel::transmit(uint16_t value) {
  if (regs_[r::kSpiFfTx] & r::kFfTxSpiFfEna) throw std::logic_error("SPI-A model: FIFO mode is not modelled");
  const bool released = regs_[r::kSpiCcr] & r::kCcrSpiSwReset;
  const bool master = regs_[r::kSpiCtl] & r::kCtlMasterSlave;
  if (!released || !master || hang_) {  // no SPICLK: the character never completes
    ++ignored_writes_;
    return;
  }
  const int bits = (regs_[r::kSpiCcr] & r::kCcrSpiCharMask) + 1;
  const bool talk = regs_[r::kSpiCtl] & r::kCtlTalk;
  const uint16_t mask = static_cast<uint16_t>(bits == 16 ? 0xFFFF : (1u << bits) - 1u);
  // Characters shorter than 16 bits leave SPITXBUF from the top (left-justified).
  const uint16_t mosi = talk ? value : 0xFFFF;
  uint16_t miso = 0xFFFF;  // nothing selected or driving: pulled high
  if (slave_) miso = slave_->exchange(SpiFrame{mosi, standard_mode(), bits, sclk_hz(), talk});
  if (regs_[r::kSpiSts] & r::kStsIntFlag) regs_[r::kSpiSts] |= r::kStsOverrun;  // previous word unread
  rxbuf_ = static_cast<uint16_t>(miso & mask);  // right-justified on receive
  regs_[r::kSpiSts] |= r::kStsIntFlag;
  ++frames_;
}

void SpiAModel::elapse_us(uint64_t us) {
  if (slave_) slave_->elapse_us(us);
}

}  // namespace mpo::sim
