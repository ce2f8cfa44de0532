// The simulated bus behind the host HAL: addresses reach the peripheral that owns them, at
// their word offset; unmapped addresses, overlaps and EALLOW state are reported.
#include <gtest/gtest.h>

#include <map>
#include <stdexcept>

#include "peripherals/host_bus.hpp"
#include "target/hal/hal.hpp"

namespace {

class Recorder : public mpo::sim::Peripheral {
 public:
  std::string name() const override { return "recorder"; }
  uint16_t read(uint32_t offset) override { return words[offset]; }
  void write(uint32_t offset, uint16_t value, bool eallow) override {
    words[offset] = value;
    last_eallow = eallow;
  }
  void elapse_us(uint64_t us) override { elapsed += us; }
  std::map<uint32_t, uint16_t> words;
  bool last_eallow = false;
  uint64_t elapsed = 0;
};

}  // namespace

TEST(HostBus, TheHalReachesThePeripheralAtItsOffset) {
  mpo::sim::HostBus bus;
  Recorder r;
  bus.attach(0x7050, 16, &r);
  mpo_fw::hal::write16(0x7059, 0x1234);
  EXPECT_EQ(r.words[9], 0x1234);
  r.words[5] = 0x00C0;
  EXPECT_EQ(mpo_fw::hal::read16(0x7055), 0x00C0);
  mpo_fw::hal::eallow();
  mpo_fw::hal::write16(0x7050, 1);
  EXPECT_TRUE(r.last_eallow);
  mpo_fw::hal::edis();
  mpo_fw::hal::write16(0x7050, 1);
  EXPECT_FALSE(r.last_eallow);
  mpo_fw::hal::delay_us(75);
  EXPECT_EQ(r.elapsed, 75u);
  EXPECT_EQ(bus.now_us(), 75u);
}

TEST(HostBus, UnmappedAndOverlappingAreErrors) {
  mpo::sim::HostBus bus;
  Recorder a, b;
  bus.attach(0x7040, 16, &a);
  EXPECT_THROW(bus.attach(0x704F, 2, &b), std::logic_error);
  try {
    mpo_fw::hal::read16(0x7750);
    FAIL() << "an unmapped read must throw";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("0x7750"), std::string::npos) << e.what();
  }
}
