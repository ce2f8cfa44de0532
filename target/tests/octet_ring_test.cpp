// The SCI paths' ring (target/drivers/octet_ring): 256 slots hold 255 entries, in order,
// across the wrap; a push into a full ring writes nothing.
#include <gtest/gtest.h>

#include "target/drivers/octet_ring.hpp"

TEST(OctetRing, HoldsTwoHundredFiftyFiveInOrderAcrossTheWrap) {
  mpo_fw::OctetRing r;
  mpo_fw::octet_ring_clear(&r);
  uint16_t out = 0;
  EXPECT_FALSE(mpo_fw::octet_ring_pop(&r, &out));
  for (unsigned round = 0; round < 3; ++round) {  // three fills move head and tail past the wrap
    for (unsigned i = 0; i < 255; ++i) EXPECT_TRUE(mpo_fw::octet_ring_push(&r, static_cast<uint16_t>(i + round)));
    EXPECT_EQ(mpo_fw::octet_ring_used(&r), 255u);
    EXPECT_FALSE(mpo_fw::octet_ring_push(&r, 999));
    for (unsigned i = 0; i < 255; ++i) {
      ASSERT_TRUE(mpo_fw::octet_ring_pop(&r, &out));
      EXPECT_EQ(out, i + round);
    }
    EXPECT_EQ(mpo_fw::octet_ring_used(&r), 0u);
  }
  mpo_fw::octet_ring_count_drop(&r);
  EXPECT_EQ(r.dropped, 1u);
}
