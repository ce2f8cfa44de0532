// `mpo nmea FILE [--csv]` end to end (issue 5): the firmware's parser over a capture file.
// Expected speeds are hand-converted: 1 kn = 1852 / 3600 m/s, so 22.4 kn = 11.5236 m/s and
// 5.5 kn = 2.8294 m/s.
#include <gtest/gtest.h>

#include <string>

#include "cli_test_support.hpp"

using mpo::clitest::CliRun;
using mpo::clitest::contains;
using mpo::clitest::lines_of;
using mpo::clitest::run_mpo;
using mpo::clitest::TempDir;
using mpo::clitest::write_text;

namespace {

const std::string kCapture =
    "$GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,W*6A\r\n"
    "$GPVTG,054.7,T,034.4,M,005.5,N,010.2,K*48\r\n"
    "noise$GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,W*6B\r\n"
    "$GPRMC,123520,V,,,,,,,230394,,*39\r\n";

}  // namespace

TEST(CliNmea, CsvPrintsOnlyTheAcceptedFixes) {
  TempDir dir("cli_nmea");
  write_text(dir.path() / "capture.nmea", kCapture);
  const CliRun run = run_mpo({"nmea", "--csv", (dir.path() / "capture.nmea").string()});
  ASSERT_EQ(run.exit_code, 0) << run.describe();
  EXPECT_EQ(lines_of(run.out), (std::vector<std::string>{"utc,valid,speed_mps,course_deg", "123519.000,1,11.524,84.400",
                                                          "123519.000,1,2.829,54.700", "123520.000,0,0.000,0.000"}));
}

TEST(CliNmea, ReportPrintsRejectionsWithReasonsAndTheCounters) {
  TempDir dir("cli_nmea");
  write_text(dir.path() / "capture.nmea", kCapture);
  const CliRun run = run_mpo({"nmea", (dir.path() / "capture.nmea").string()});
  ASSERT_EQ(run.exit_code, 0) << run.describe();
  EXPECT_TRUE(contains(run.out, "fix RMC at octet 69: utc 123519.000, valid, speed 22.40 kn (11.524 m/s), course 84.40 deg"))
      << run.out;
  EXPECT_TRUE(contains(run.out, "(bad_checksum): $GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,W*6B\\r\\n"))
      << run.out;
  EXPECT_TRUE(contains(run.out, "counters: fixes RMC 2, VTG 1; ignored sentences 0; garbage octets 5")) << run.out;
  EXPECT_TRUE(contains(run.out, "rejected: bad_checksum 1 ")) << run.out;
}

TEST(CliNmea, AMissingFileIsRefusedNamingIt) {
  const CliRun run = run_mpo({"nmea", "/nonexistent/capture.nmea"});
  EXPECT_FALSE(run.signaled) << run.describe();
  EXPECT_NE(run.exit_code, 0);
  EXPECT_TRUE(contains(run.err, "/nonexistent/capture.nmea")) << run.describe();
}

TEST(CliNmea, BinaryNoiseIsCountedNotFatal) {
  TempDir dir("cli_nmea");
  std::string noise;
  for (int i = 0; i < 4096; ++i) noise += static_cast<char>((i * 37 + 11) & 0xFF);
  write_text(dir.path() / "noise.bin", noise + kCapture);
  const CliRun run = run_mpo({"nmea", "--csv", (dir.path() / "noise.bin").string()});
  ASSERT_EQ(run.exit_code, 0) << run.describe();
  EXPECT_TRUE(contains(run.out, "123519.000,1,11.524,84.400")) << run.out;
}
