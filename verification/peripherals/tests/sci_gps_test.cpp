// The GPS receive path end to end on the host (issue 5): the Garmin GPS 35's NMEA at 4800
// baud on the simulated SCI-A, the firmware's SCI driver polled every 20 ms (the 50 Hz loop)
// into its ring, the ring into the firmware's NMEA parser. Timing expectations are computed
// here from the bit times (8N1: 10 bits per octet), not read back from the models.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "peripherals/gps_line.hpp"
#include "peripherals/host_bus.hpp"
#include "peripherals/sci_model.hpp"
#include "target/drivers/sci_receiver.hpp"
#include "target/registers/f28335_sci.hpp"

namespace {

const std::string kRmc = "$GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,W*6A\r\n";  // 70 octets
const uint64_t kPeriodUs = 20000;  // the 50 Hz loop

struct Rig {
  mpo::sim::HostBus bus;
  mpo::sim::SciModel sci{"SCI-A"};
  mpo::sim::GpsLine gps;
  mpo_fw::OctetRing ring;
  mpo_fw::NmeaParser parser;
  explicit Rig(uint32_t line_baud = 4800, uint32_t sci_baud = 4800) : gps(line_baud) {
    bus.attach(mpo_fw::sci::kSciaBase, mpo_fw::sci::kWords, &sci);
    sci.connect(&gps);
    mpo_fw::octet_ring_clear(&ring);
    mpo_fw::sci_init(mpo_fw::sci::kSciaBase, sci_baud);
  }
  // One loop period: time passes, then the loop drains the SCI and the ring.
  bool period(uint64_t us = kPeriodUs) {
    bus.elapse_us(us);
    mpo_fw::sci_receive(mpo_fw::sci::kSciaBase, &ring);
    return mpo_fw::sci_ring_to_parser(&ring, &parser);
  }
  // The periods (1-based) in which a fix was accepted, over `periods` periods.
  std::vector<int> fix_periods(int periods, uint64_t us = kPeriodUs) {
    std::vector<int> at;
    for (int k = 1; k <= periods; ++k)
      if (period(us)) at.push_back(k);
    return at;
  }
};

}  // namespace

// TI's example: 9600 baud at LSPCLK 37.5 MHz is SCIHBAUD 0x0001, SCILBAUD 0x00E7 (487);
// hardware-facts 2: 4800 baud is BRR 976 (4797.9 baud).
TEST(SciReceiver, BaudRegisterMatchesTheDataSheetValues) {
  EXPECT_EQ(mpo_fw::sci_baud_register(37500000u, 9600u), 487);
  EXPECT_EQ(mpo_fw::sci_baud_register(37500000u, 4800u), 976);
  Rig rig;
  EXPECT_NEAR(rig.sci.configured_baud(), 4797.9, 0.05);
}

TEST(SciReceiver, TheFixReachesTheLoopInThePeriodOfItsLastOctet) {
  Rig rig;
  rig.gps.send(kRmc, 0);
  // The LF ends 70 * 10 / 4800 s = 145.8 ms after the start: inside period 8 (140-160 ms).
  const int expected = static_cast<int>(std::ceil(70 * 10 / 4800.0 / 0.020));
  EXPECT_EQ(expected, 8);
  EXPECT_EQ(rig.fix_periods(20), std::vector<int>{expected});
  EXPECT_EQ(rig.parser.last_fix().speed_centiknots, 2240);
  EXPECT_EQ(rig.parser.last_fix().course_centideg, 8440);
  EXPECT_EQ(rig.sci.overflows(), 0u);
}

TEST(SciReceiver, OneSentencePerSecondForAMinute) {
  Rig rig;
  for (int s = 0; s < 60; ++s) rig.gps.send(kRmc, static_cast<uint64_t>(s) * 1000000u);
  EXPECT_EQ(rig.fix_periods(60 * 50).size(), 60u);
  EXPECT_EQ(rig.parser.counters().garbage_octets, 0u);
}

TEST(SciReceiver, AWrongBaudRateYieldsNoFix) {
  Rig rig(4800, 9600);  // the receiver at 4800, the SCI set to 9600
  rig.gps.send(kRmc + kRmc, 0);
  EXPECT_TRUE(rig.fix_periods(30).empty());
  EXPECT_GT(rig.parser.counters().line_errors[mpo_fw::nmea_line_framing], 0u);
}

TEST(SciReceiver, FramingAndParityErrorsDropOnlyTheirSentence) {
  Rig rig;
  rig.gps.inject(10, {true, false});                 // framing error in sentence 1
  rig.gps.inject(70 + 20, {false, true});            // parity error in sentence 2
  for (int s = 0; s < 3; ++s) rig.gps.send(kRmc, static_cast<uint64_t>(s) * 1000000u);
  EXPECT_EQ(rig.fix_periods(3 * 50).size(), 1u);     // only sentence 3
  EXPECT_EQ(rig.parser.counters().rejected[mpo_fw::nmea_reject_line_error], 2u);
  EXPECT_EQ(rig.parser.counters().line_errors[mpo_fw::nmea_line_framing], 1u);
  EXPECT_EQ(rig.parser.counters().line_errors[mpo_fw::nmea_line_parity], 1u);
}

// Polled every 100 ms, 48 octets arrive per poll into a 16-word FIFO: it overflows, the
// driver reports the overrun, and no fix is ever wrong (the damaged sentences are dropped).
TEST(SciReceiver, AFifoOverrunIsCountedAndNeverYieldsAWrongFix) {
  Rig rig;
  for (int s = 0; s < 10; ++s) rig.gps.send(kRmc, static_cast<uint64_t>(s) * 1000000u);
  for (int k = 0; k < 100; ++k)
    if (rig.period(100000)) {
      EXPECT_EQ(rig.parser.last_fix().speed_centiknots, 2240);
      EXPECT_EQ(rig.parser.last_fix().course_centideg, 8440);
    }
  EXPECT_GT(rig.sci.overflows(), 0u);
  EXPECT_GT(rig.parser.counters().line_errors[mpo_fw::nmea_line_overrun], 0u);
  EXPECT_EQ(rig.parser.counters().fixes_rmc, 0u);
}
