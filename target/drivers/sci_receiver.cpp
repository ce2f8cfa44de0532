#include "sci_receiver.hpp"

#include "target/hal/hal.hpp"
#include "target/registers/f28335_sci.hpp"

namespace mpo_fw {

namespace {

void push(OctetRing* ring, uint16_t entry) {
  if (!octet_ring_push(ring, entry)) octet_ring_count_drop(ring);
}

uint16_t reg(uint32_t base, uint32_t offset) { return hal::read16(base + offset); }
void set_reg(uint32_t base, uint32_t offset, uint16_t value) { hal::write16(base + offset, value); }

}  // namespace

uint16_t sci_baud_register(uint32_t lspclk_hz, uint32_t baud) {
  const uint32_t divisor = static_cast<uint32_t>(8u) * baud;
  const uint32_t brr = (lspclk_hz + divisor / 2u) / divisor - 1u;
  return brr > 0xFFFFu ? static_cast<uint16_t>(0xFFFFu) : static_cast<uint16_t>(brr);
}

void sci_init(uint32_t base, uint32_t baud) {
  const uint16_t brr = sci_baud_register(kLspclkHz, baud);
  set_reg(base, sci::kSciccr, 0x0007u);  // 8 data bits, one stop bit, no parity
  set_reg(base, sci::kScictl1, static_cast<uint16_t>(sci::kScictl1RxEnable | sci::kScictl1TxEnable));  // in reset
  set_reg(base, sci::kScihbaud, static_cast<uint16_t>(brr >> 8));
  set_reg(base, sci::kScilbaud, static_cast<uint16_t>(brr & 0x00FFu));
  set_reg(base, sci::kSciffTx, sci::kSciffTxInit);
  set_reg(base, sci::kSciffRx, sci::kSciffRxInit);
  set_reg(base, sci::kSciffct, 0x0000u);
  set_reg(base, sci::kScictl1,
          static_cast<uint16_t>(sci::kScictl1RxEnable | sci::kScictl1TxEnable | sci::kScictl1SwReset));  // released
}

unsigned sci_receive(uint32_t base, OctetRing* ring) {
  const uint16_t fifo = reg(base, sci::kSciffRx);
  const unsigned waiting = static_cast<unsigned>((fifo & sci::kSciffRxStatusMask) >> sci::kSciffRxStatusShift);
  for (unsigned i = 0; i < waiting; ++i) {
    const uint16_t word = reg(base, sci::kScirxbuf);
    if ((word & sci::kScirxbufFraming) != 0u)
      push(ring, static_cast<uint16_t>(kRingLineError | nmea_line_framing));
    else if ((word & sci::kScirxbufParity) != 0u)
      push(ring, static_cast<uint16_t>(kRingLineError | nmea_line_parity));
    else
      push(ring, static_cast<uint16_t>(word & sci::kScirxbufData));
  }
  if ((fifo & sci::kSciffRxOverflow) != 0u) {
    push(ring, static_cast<uint16_t>(kRingLineError | nmea_line_overrun));
    set_reg(base, sci::kSciffRx, static_cast<uint16_t>(sci::kSciffRxInit | sci::kSciffRxOverflowClear));
  }
  if ((reg(base, sci::kScirxst) & sci::kScirxstRxError) != 0u) {
    const uint16_t enabled = static_cast<uint16_t>(sci::kScictl1RxEnable | sci::kScictl1TxEnable);
    set_reg(base, sci::kScictl1, enabled);  // SWRESET = 0 clears the error flags
    set_reg(base, sci::kScictl1, static_cast<uint16_t>(enabled | sci::kScictl1SwReset));
  }
  return waiting;
}

bool sci_ring_to_parser(OctetRing* ring, NmeaParser* parser) {
  bool fix = false;
  uint16_t entry = 0;
  while (octet_ring_pop(ring, &entry)) {
    const NmeaEvent e = (entry & kRingLineError) != 0u
                            ? parser->line_error(static_cast<NmeaLineError>(entry & 0x0003u))
                            : parser->feed(entry);
    if (e == nmea_event_fix) fix = true;
  }
  return fix;
}

}  // namespace mpo_fw
