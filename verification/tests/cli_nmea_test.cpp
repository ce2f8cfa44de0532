// `mpo nmea FILE [--csv]` end to end (issue 5): the firmware's parser over a capture file.
// Expected speeds are hand-converted: 1 kn = 1852 / 3600 m/s, so 22.4 kn = 11.5236 m/s and
// 5.5 kn = 2.8294 m/s.
#include <gtest/gtest.h>

#include <regex>
#include <string>
#include <vector>

#include "cli_test_support.hpp"

using mpo::clitest::CliRun;
using mpo::clitest::contains;
using mpo::clitest::lines_of;
using mpo::clitest::read_text;
using mpo::clitest::run_mpo;
using mpo::clitest::TempDir;
using mpo::clitest::write_text;

namespace {

const std::string kCapture =
    "$GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,W*6A\r\n"
    "$GPVTG,054.7,T,034.4,M,005.5,N,010.2,K*48\r\n"
    "noise$GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,W*6B\r\n"
    "$GPRMC,123520,V,,,,,,,230394,,*39\r\n";

// The committed GPS 35 capture that the cross-compiled parser is run on (CR LF throughout):
// fixes, ignored sentences, garbage and most kinds of rejection.
const std::string kCommittedCapture = MPO_SOURCE_DIR "/verification/cross/data/gps35_capture.nmea";

// What a logger that strips CRs would have written.
std::string without_cr(const std::string& bytes) {
  std::string out;
  for (char c : bytes)
    if (c != '\r') out += c;
  return out;
}

// The report with what the CRs alone change taken out: octet offsets, and the rejected
// sentences' text (it runs up to the octet that broke the sentence, which may be the CR).
// The reasons and the line-end counts are left in, the latter to be compared apart.
std::string without_offsets(const std::string& report) {
  const std::string no_text = std::regex_replace(report, std::regex(R"((rejected at octet [0-9]+ \([a-z_]+\)): .*)"), "$1");
  return std::regex_replace(no_text, std::regex("at octet [0-9]+"), "at octet");
}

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
  EXPECT_TRUE(contains(run.out, "\nline ends: CR LF 3, LF 0\n")) << run.out;
}

// The floor of issue 18: a capture whose CRs were stripped gives the same fixes.
TEST(CliNmea, BareLfLineEndsGiveTheSameFixesAsCrLf) {
  TempDir dir("cli_nmea");
  const std::vector<std::string> captures = {read_text(kCommittedCapture), kCapture};
  for (size_t k = 0; k < captures.size(); ++k) {
    const std::string& crlf = captures[k];
    ASSERT_NE(crlf.find("\r\n"), std::string::npos) << k;
    const auto crlf_path = dir.path() / ("crlf" + std::to_string(k) + ".nmea");
    const auto lf_path = dir.path() / ("lf" + std::to_string(k) + ".nmea");
    write_text(crlf_path, crlf);
    write_text(lf_path, without_cr(crlf));
    const CliRun csv_crlf = run_mpo({"nmea", "--csv", crlf_path.string()});
    const CliRun csv_lf = run_mpo({"nmea", "--csv", lf_path.string()});
    ASSERT_EQ(csv_crlf.exit_code, 0) << csv_crlf.describe();
    ASSERT_EQ(csv_lf.exit_code, 0) << csv_lf.describe();
    EXPECT_GT(lines_of(csv_crlf.out).size(), 1u) << k;  // some fixes, not only the header
    EXPECT_EQ(csv_lf.out, csv_crlf.out) << k;

    const CliRun report_crlf = run_mpo({"nmea", crlf_path.string()});
    const CliRun report_lf = run_mpo({"nmea", lf_path.string()});
    ASSERT_EQ(report_crlf.exit_code, 0) << report_crlf.describe();
    ASSERT_EQ(report_lf.exit_code, 0) << report_lf.describe();
    // Same fixes, rejections and counters; only the line-end counts trade places.
    std::smatch ends;
    ASSERT_TRUE(std::regex_search(report_crlf.out, ends, std::regex("line ends: CR LF ([0-9]+), LF 0\n"))) << report_crlf.out;
    EXPECT_NE(ends[1].str(), "0") << k;
    std::string expected = without_offsets(report_crlf.out);
    expected.replace(expected.find(ends[0].str()), ends[0].length(), "line ends: CR LF 0, LF " + ends[1].str() + "\n");
    EXPECT_EQ(without_offsets(report_lf.out), expected) << k;
  }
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
