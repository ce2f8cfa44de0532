// SCI-A / SCI-B register words and bits of the F28335 (specs/hardware-facts.md 2: addresses
// from TI's DSP2833x_Headers_nonBIOS.cmd, offsets and bits from DSP2833x_Sci.h [V]).
#ifndef MPO_TARGET_REGISTERS_F28335_SCI_HPP
#define MPO_TARGET_REGISTERS_F28335_SCI_HPP

#include <stdint.h>

namespace mpo_fw {
namespace sci {

const uint32_t kSciaBase = 0x7050u;
const uint32_t kScibBase = 0x7750u;
const uint32_t kWords = 16u;

// Word offsets.
const uint32_t kSciccr = 0x0u;
const uint32_t kScictl1 = 0x1u;
const uint32_t kScihbaud = 0x2u;
const uint32_t kScilbaud = 0x3u;
const uint32_t kScictl2 = 0x4u;
const uint32_t kScirxst = 0x5u;
const uint32_t kScirxemu = 0x6u;
const uint32_t kScirxbuf = 0x7u;
const uint32_t kScitxbuf = 0x9u;
const uint32_t kSciffTx = 0xAu;
const uint32_t kSciffRx = 0xBu;
const uint32_t kSciffct = 0xCu;
const uint32_t kScipri = 0xFu;

// SCICCR: SCICHAR 2:0 (length - 1), PARITYENA 5, PARITY 6 (1 even), STOPBITS 7 (1: two).
const uint16_t kSciccrCharMask = 0x0007u;
const uint16_t kSciccrParityEnable = 0x0020u;
const uint16_t kSciccrEvenParity = 0x0040u;
const uint16_t kSciccrTwoStopBits = 0x0080u;
// SCICTL1: RXENA 0, TXENA 1, SWRESET 5 (0 holds the SCI in reset), RXERRINTENA 6.
const uint16_t kScictl1RxEnable = 0x0001u;
const uint16_t kScictl1TxEnable = 0x0002u;
const uint16_t kScictl1SwReset = 0x0020u;
// SCIRXST: PE 2, OE 3, FE 4, BRKDT 5, RXRDY 6, RXERROR 7.
const uint16_t kScirxstParity = 0x0004u;
const uint16_t kScirxstOverrun = 0x0008u;
const uint16_t kScirxstFraming = 0x0010u;
const uint16_t kScirxstBreak = 0x0020u;
const uint16_t kScirxstRxError = 0x0080u;
// SCIRXBUF with the FIFO: RXDT 7:0, SCIFFPE 14, SCIFFFE 15 (per character).
const uint16_t kScirxbufData = 0x00FFu;
const uint16_t kScirxbufParity = 0x4000u;
const uint16_t kScirxbufFraming = 0x8000u;
// SCIFFTX: SCIFFENA 14, SCIRST 15, TXFIFOXRESET 13, TXFFINTCLR 6.
const uint16_t kSciffTxInit = 0xE040u;  // TI's FIFO init (Example_2833xSci_Echoback.c)
const uint16_t kSciffTxStatusMask = 0x1F00u;  // TXFFST 12:8: words waiting in the FIFO
const uint16_t kSciffTxStatusShift = 8u;
const unsigned kFifoWords = 16u;
// SCIFFRX: RXFFST 12:8 (words in the FIFO), RXFIFORESET 13, RXFFOVRCLR 14, RXFFOVF 15.
const uint16_t kSciffRxInit = 0x204Fu;  // TI's FIFO init: out of reset, interrupt level 15
const uint16_t kSciffRxStatusShift = 8u;
const uint16_t kSciffRxStatusMask = 0x1F00u;
const uint16_t kSciffRxOverflowClear = 0x4000u;
const uint16_t kSciffRxOverflow = 0x8000u;

}  // namespace sci
}  // namespace mpo_fw

#endif
