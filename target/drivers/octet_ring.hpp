// A ring of 256 16-bit entries for the SCI paths (issue 5): one producer and one consumer
// (an interrupt or the wait loop, and the 50 Hz loop). One slot stays free so that full and
// empty differ; the index arithmetic wraps by masking, no division. `dropped` counts what
// did not fit, in the unit its user states (received entries, or whole telemetry frames).
#ifndef MPO_TARGET_DRIVERS_OCTET_RING_HPP
#define MPO_TARGET_DRIVERS_OCTET_RING_HPP

#include <stdint.h>

namespace mpo_fw {

struct OctetRing {
  uint16_t entries[256];
  uint16_t head;  // next write
  uint16_t tail;  // next read
  uint32_t dropped;
};

const unsigned kOctetRingCapacity = 255u;  // entries it can hold

void octet_ring_clear(OctetRing* ring);
unsigned octet_ring_used(const OctetRing* ring);
// False, and nothing written, when the ring is full.
bool octet_ring_push(OctetRing* ring, uint16_t entry);
bool octet_ring_pop(OctetRing* ring, uint16_t* entry);
// Counts one more dropped unit, saturating.
void octet_ring_count_drop(OctetRing* ring);

}  // namespace mpo_fw

#endif
