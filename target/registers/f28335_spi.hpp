// SPI-A of the TMS320F28335: base address, register word offsets and bit masks.
// Every value is from specs/hardware-facts.md section 1 ("SPI-A (F28335)"), which cites
// TI's C2000Ware headers (DSP2833x_Spi.h, DSP2833x_Headers_nonBIOS.cmd) and the TRM SPRUI07.
#ifndef MPO_TARGET_REGISTERS_F28335_SPI_HPP
#define MPO_TARGET_REGISTERS_F28335_SPI_HPP

#include <stdint.h>

namespace mpo_fw {
namespace f28335 {
namespace spi {

// hardware-facts 1: "SPIA origin=0x007040 length=0x10" [V].
const uint32_t kSpiABase = 0x7040u;
const uint32_t kSpiWords = 16u;

// Word offsets, struct SPI_REGS in DSP2833x_Spi.h [V] (SPIBRR at 0x7044 and SPITXBUF at
// 0x7048 match the TRM figures).
const uint32_t kSpiCcr = 0x0u;
const uint32_t kSpiCtl = 0x1u;
const uint32_t kSpiSts = 0x2u;
const uint32_t kSpiBrr = 0x4u;
const uint32_t kSpiRxEmu = 0x6u;
const uint32_t kSpiRxBuf = 0x7u;
const uint32_t kSpiTxBuf = 0x8u;
const uint32_t kSpiDat = 0x9u;
const uint32_t kSpiFfTx = 0xAu;
const uint32_t kSpiFfRx = 0xBu;
const uint32_t kSpiFfCt = 0xCu;
const uint32_t kSpiPri = 0xFu;

// SPICCR bits [V]: SPICHAR 3:0 = character length - 1, SPILBK 4, CLKPOLARITY 6,
// SPISWRESET 7 (0 holds the SPI in reset, 1 releases it).
const uint16_t kCcrSpiCharMask = 0x000Fu;
const uint16_t kCcrSpiChar16 = 0x000Fu;
const uint16_t kCcrSpiLbk = 0x0010u;
const uint16_t kCcrClkPolarity = 0x0040u;
const uint16_t kCcrSpiSwReset = 0x0080u;

// SPICTL bits [V]: SPIINTENA 0, TALK 1, MASTER_SLAVE 2 (1 = master), CLK_PHASE 3,
// OVERRUNINTENA 4.
const uint16_t kCtlSpiIntEna = 0x0001u;
const uint16_t kCtlTalk = 0x0002u;
const uint16_t kCtlMasterSlave = 0x0004u;
const uint16_t kCtlClkPhase = 0x0008u;
const uint16_t kCtlOverrunIntEna = 0x0010u;

// SPISTS bits [V]: BUFFULL_FLAG 5, INT_FLAG 6, OVERRUN_FLAG 7. INT_FLAG clears on a read
// of SPIRXBUF or on SPISWRESET = 0 [S/V-family].
const uint16_t kStsBufFull = 0x0020u;
const uint16_t kStsIntFlag = 0x0040u;
const uint16_t kStsOverrun = 0x0080u;

// SPIFFTX bits [V]: TXFIFO 13 (0 = FIFO in reset), SPIFFENA 14, SPIRST 15.
const uint16_t kFfTxTxFifo = 0x2000u;
const uint16_t kFfTxSpiFfEna = 0x4000u;
const uint16_t kFfTxSpiRst = 0x8000u;

// SPIPRI bits [V]: FREE 4 (keep running on an emulation halt), SOFT 5.
const uint16_t kPriFree = 0x0010u;

// Baud [V] (SPRUI07 p557): SPIBRR 3..127 gives LSPCLK / (SPIBRR + 1); 0..2 give LSPCLK / 4.
const uint16_t kBrrMax = 127u;

}  // namespace spi
}  // namespace f28335
}  // namespace mpo_fw

#endif
