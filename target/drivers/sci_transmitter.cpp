#include "sci_transmitter.hpp"

#include "target/hal/hal.hpp"
#include "target/registers/f28335_sci.hpp"

namespace mpo_fw {

bool sci_tx_queue(OctetRing* ring, const uint16_t* octets, unsigned count) {
  if (octet_ring_used(ring) + count > kOctetRingCapacity) {
    octet_ring_count_drop(ring);
    return false;
  }
  for (unsigned i = 0; i < count; ++i) octet_ring_push(ring, static_cast<uint16_t>(octets[i] & 0x00FFu));
  return true;
}

unsigned sci_transmit_pump(uint32_t base, OctetRing* ring) {
  const uint16_t status = hal::read16(base + sci::kSciffTx);
  unsigned waiting = static_cast<unsigned>((status & sci::kSciffTxStatusMask) >> sci::kSciffTxStatusShift);
  unsigned moved = 0;
  uint16_t octet = 0;
  while (waiting < sci::kFifoWords && octet_ring_pop(ring, &octet)) {
    hal::write16(base + sci::kScitxbuf, octet);
    ++waiting;
    ++moved;
  }
  return moved;
}

}  // namespace mpo_fw
