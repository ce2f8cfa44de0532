#include "octet_ring.hpp"

namespace mpo_fw {

namespace {
const uint16_t kMask = 0x00FFu;
}

void octet_ring_clear(OctetRing* ring) {
  ring->head = 0;
  ring->tail = 0;
  ring->dropped = 0;
}

unsigned octet_ring_used(const OctetRing* ring) { return static_cast<unsigned>((ring->head - ring->tail) & kMask); }

bool octet_ring_push(OctetRing* ring, uint16_t entry) {
  const uint16_t next = static_cast<uint16_t>((ring->head + 1u) & kMask);
  if (next == ring->tail) return false;
  ring->entries[ring->head] = entry;
  ring->head = next;
  return true;
}

bool octet_ring_pop(OctetRing* ring, uint16_t* entry) {
  if (ring->tail == ring->head) return false;
  *entry = ring->entries[ring->tail];
  ring->tail = static_cast<uint16_t>((ring->tail + 1u) & kMask);
  return true;
}

void octet_ring_count_drop(OctetRing* ring) {
  if (ring->dropped != 0xFFFFFFFFUL) ++ring->dropped;
}

}  // namespace mpo_fw
