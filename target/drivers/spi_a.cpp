#include "target/drivers/spi_a.hpp"

#include "target/hal/hal.hpp"
#include "target/registers/f28335_spi.hpp"

namespace mpo_fw {

namespace {
namespace r = f28335::spi;

void spi_write(uint32_t offset, uint16_t value) { hal::write16(r::kSpiABase + offset, value); }
uint16_t spi_read(uint32_t offset) { return hal::read16(r::kSpiABase + offset); }
}  // namespace

void spi_a_init(uint16_t brr) {
  const uint16_t ccr = static_cast<uint16_t>(r::kCcrSpiChar16 | r::kCcrClkPolarity);
  // Reset first: TI's sequence (hardware-facts 1) configures with SPISWRESET = 0.
  spi_write(r::kSpiCcr, ccr);
  // Master, TALK, CLK_PHASE = 0, no interrupts (SPICTL = 0x0006 as in TI's example).
  spi_write(r::kSpiCtl, static_cast<uint16_t>(r::kCtlMasterSlave | r::kCtlTalk));
  spi_write(r::kSpiBrr, static_cast<uint16_t>(brr > r::kBrrMax ? r::kBrrMax : brr));
  // FIFO logic out of reset but disabled (SPIFFENA = 0): plain single-buffer mode.
  spi_write(r::kSpiFfTx, static_cast<uint16_t>(r::kFfTxSpiRst | r::kFfTxTxFifo));
  spi_write(r::kSpiPri, r::kPriFree);
  spi_write(r::kSpiCcr, static_cast<uint16_t>(ccr | r::kCcrSpiSwReset));
}

bool spi_a_transfer(uint16_t tx, uint16_t* rx) {
  // With 16-bit characters no justification is needed (hardware-facts 1, SPRUI07 9.3.4).
  spi_write(r::kSpiTxBuf, tx);
  for (uint32_t poll = 0; poll < kSpiAMaxPolls; ++poll) {
    if ((spi_read(r::kSpiSts) & r::kStsIntFlag) != 0u) {
      *rx = spi_read(r::kSpiRxBuf);  // also clears INT_FLAG
      return true;
    }
  }
  return false;
}

}  // namespace mpo_fw
