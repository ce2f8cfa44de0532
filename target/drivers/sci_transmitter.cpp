#include "sci_transmitter.hpp"

#include "target/hal/hal.hpp"
#include "target/registers/f28335_sci.hpp"

namespace mpo_fw {

namespace {
const uint16_t kMask = 0x00FFu;
unsigned used(const SciTxRing* r) { return static_cast<unsigned>((r->head - r->tail) & kMask); }
}  // namespace

void sci_tx_clear(SciTxRing* ring) {
  ring->head = 0;
  ring->tail = 0;
  ring->dropped_frames = 0;
}

bool sci_tx_queue(SciTxRing* ring, const uint16_t* octets, unsigned count) {
  if (used(ring) + count > kMask) {  // one slot stays free to tell full from empty
    if (ring->dropped_frames != 0xFFFFFFFFUL) ++ring->dropped_frames;
    return false;
  }
  for (unsigned i = 0; i < count; ++i) {
    ring->entries[ring->head] = static_cast<uint16_t>(octets[i] & 0x00FFu);
    ring->head = static_cast<uint16_t>((ring->head + 1u) & kMask);
  }
  return true;
}

unsigned sci_transmit_pump(uint32_t base, SciTxRing* ring) {
  const uint16_t status = hal::read16(base + sci::kSciffTx);
  unsigned waiting = static_cast<unsigned>((status & sci::kSciffTxStatusMask) >> sci::kSciffTxStatusShift);
  unsigned moved = 0;
  while (waiting < sci::kFifoWords && ring->tail != ring->head) {
    hal::write16(base + sci::kScitxbuf, ring->entries[ring->tail]);
    ring->tail = static_cast<uint16_t>((ring->tail + 1u) & kMask);
    ++waiting;
    ++moved;
  }
  return moved;
}

}  // namespace mpo_fw
