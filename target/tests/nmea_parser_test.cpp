// The firmware's NMEA parser (target/gps/) on sentences with known fields, and on every
// malformed case issue 5 lists. The literal sentences are published examples (the NMEA
// 0183 examples reproduced in most NMEA references, e.g. "$GPRMC,123519,A,4807.038,N,..."
// and "$GPVTG,054.7,T,034.4,M,005.5,N,010.2,K"; Garmin's $PGRME example); their
// checksums are as published, and equal the XOR of their bodies (checked here by the
// test's own XOR).
#include <gtest/gtest.h>

#include <cctype>
#include <string>
#include <vector>

#include "target/gps/nmea_parser.hpp"

using namespace mpo_fw;

namespace {

// The XOR checksum, written independently of the parser.
std::string with_checksum(const std::string& body) {
  unsigned x = 0;
  for (char c : body) x ^= static_cast<unsigned char>(c);
  const char* hex = "0123456789ABCDEF";
  return "$" + body + "*" + hex[(x >> 4) & 0xF] + hex[x & 0xF] + "\r\n";
}

struct Fed {
  std::vector<NmeaEvent> events;
  std::vector<NmeaFix> fixes;
  std::vector<NmeaReject> rejects;
};

Fed feed(NmeaParser& p, const std::string& bytes) {
  Fed out;
  for (char c : bytes) {
    const NmeaEvent e = p.feed(static_cast<uint16_t>(static_cast<unsigned char>(c)));
    if (e == nmea_event_none) continue;
    out.events.push_back(e);
    if (e == nmea_event_fix) out.fixes.push_back(p.last_fix());
    if (e == nmea_event_rejected) out.rejects.push_back(p.last_reject());
  }
  return out;
}

NmeaReject only_reject(const std::string& bytes) {
  NmeaParser p;
  const Fed f = feed(p, bytes);
  EXPECT_TRUE(f.fixes.empty()) << bytes;
  EXPECT_EQ(f.rejects.size(), 1u) << bytes;
  return f.rejects.empty() ? nmea_reject_count : f.rejects.front();
}

const char* const kRmc = "$GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,W*6A\r\n";

}  // namespace

TEST(NmeaParser, PublishedRmcExample) {
  EXPECT_EQ(with_checksum("GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,W"), kRmc);
  NmeaParser p;
  const Fed f = feed(p, kRmc);
  ASSERT_EQ(f.fixes.size(), 1u);
  const NmeaFix& fix = f.fixes[0];
  EXPECT_EQ(fix.valid, 1);
  EXPECT_EQ(fix.from_vtg, 0);
  EXPECT_EQ(fix.has_utc, 1);
  EXPECT_EQ(fix.utc_ms, ((12 * 60 + 35) * 60 + 19) * 1000);  // 12:35:19
  EXPECT_EQ(fix.speed_centiknots, 2240);                      // 22.4 kn
  EXPECT_EQ(fix.course_centideg, 8440);                       // 84.4 deg
  EXPECT_EQ(p.counters().fixes_rmc, 1u);
}

TEST(NmeaParser, TheFixIsReadyAtTheLastOctet) {
  NmeaParser p;
  const std::string s = kRmc;
  for (size_t i = 0; i + 1 < s.size(); ++i) EXPECT_EQ(p.feed(static_cast<uint16_t>(s[i])), nmea_event_none) << i;
  EXPECT_EQ(p.feed('\n'), nmea_event_fix);
}

TEST(NmeaParser, PublishedVtgExampleTakesTheLastRmcsValidityAndTime) {
  NmeaParser p;
  const Fed f = feed(p, std::string(kRmc) + "$GPVTG,054.7,T,034.4,M,005.5,N,010.2,K*48\r\n");
  ASSERT_EQ(f.fixes.size(), 2u);
  const NmeaFix& vtg = f.fixes[1];
  EXPECT_EQ(vtg.from_vtg, 1);
  EXPECT_EQ(vtg.valid, 1);  // NMEA 2.0 VTG: no mode, the RMC said A
  EXPECT_EQ(vtg.utc_ms, f.fixes[0].utc_ms);
  EXPECT_EQ(vtg.speed_centiknots, 550);  // 5.5 kn
  EXPECT_EQ(vtg.course_centideg, 5470);  // 54.7 deg true (not the magnetic 34.4)
}

TEST(NmeaParser, VtgWithoutAnRmcOrWithModeN) {
  NmeaParser p;
  Fed f = feed(p, "$GPVTG,054.7,T,034.4,M,005.5,N,010.2,K*48\r\n");
  ASSERT_EQ(f.fixes.size(), 1u);
  EXPECT_EQ(f.fixes[0].valid, 0);  // nothing says the fix is valid
  EXPECT_EQ(f.fixes[0].has_utc, 0);
  f = feed(p, std::string(kRmc) + with_checksum("GPVTG,054.7,T,034.4,M,005.5,N,010.2,K,N"));
  ASSERT_EQ(f.fixes.size(), 2u);
  EXPECT_EQ(f.fixes[1].valid, 0);  // NMEA 2.3 mode N: not valid
  f = feed(p, with_checksum("GPVTG,054.7,T,034.4,M,005.5,N,010.2,K,D"));
  ASSERT_EQ(f.fixes.size(), 1u);
  EXPECT_EQ(f.fixes[0].valid, 1);  // differential
}

TEST(NmeaParser, MoreRmcExamplesAndFieldForms) {
  NmeaParser p;
  // Published examples: 0.5 kn at 54.7 deg; a course printed as 360.0 is 0.
  Fed f = feed(p, "$GPRMC,225446,A,4916.45,N,12311.12,W,000.5,054.7,191194,020.3,E*68\r\n"
                  "$GPRMC,081836,A,3751.65,S,14507.36,E,000.0,360.0,130998,011.3,E*62\r\n");
  ASSERT_EQ(f.fixes.size(), 2u);
  EXPECT_EQ(f.fixes[0].speed_centiknots, 50);
  EXPECT_EQ(f.fixes[0].course_centideg, 5470);
  EXPECT_EQ(f.fixes[0].utc_ms, ((22 * 60 + 54) * 60 + 46) * 1000);
  EXPECT_EQ(f.fixes[1].course_centideg, 0);
  // Fractional seconds, NMEA 2.3 mode A, a combined-GNSS talker, lowercase checksum digits,
  // three decimals rounded half up (12.345 kn -> 1235), 999.9 kn (Garmin's maximum).
  std::string lower = with_checksum("GNRMC,235959.125,A,,,,,12.345,359.99,010100,,,A");
  lower[lower.size() - 4] = static_cast<char>(std::tolower(lower[lower.size() - 4]));
  lower[lower.size() - 3] = static_cast<char>(std::tolower(lower[lower.size() - 3]));
  f = feed(p, lower + with_checksum("GPRMC,000000,A,,,,,999.9,0.0,010100,,"));
  ASSERT_EQ(f.fixes.size(), 2u) << lower;
  EXPECT_EQ(f.fixes[0].utc_ms, 86399125);
  EXPECT_EQ(f.fixes[0].speed_centiknots, 1235);
  EXPECT_EQ(f.fixes[0].course_centideg, 35999);
  EXPECT_EQ(f.fixes[1].speed_centiknots, 99990);
}

TEST(NmeaParser, InvalidFixesMayHaveEmptyMotionFields) {
  NmeaParser p;
  Fed f = feed(p, with_checksum("GPRMC,123519,V,,,,,,,230394,,"));
  ASSERT_EQ(f.fixes.size(), 1u);
  EXPECT_EQ(f.fixes[0].valid, 0);
  EXPECT_EQ(f.fixes[0].speed_centiknots, 0);
  // A says valid, mode N says otherwise: not valid.
  f = feed(p, with_checksum("GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,W,N"));
  ASSERT_EQ(f.fixes.size(), 1u);
  EXPECT_EQ(f.fixes[0].valid, 0);
}

TEST(NmeaParser, UnusedSentencesAreIgnoredNotRejected) {
  NmeaParser p;
  const Fed f = feed(p, "$GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,*47\r\n"
                        "$PGRME,15.0,M,45.0,M,25.0,M*1C\r\n" +
                            with_checksum("GLGSV,1,1,00"));
  EXPECT_TRUE(f.fixes.empty());
  EXPECT_TRUE(f.rejects.empty());
  EXPECT_EQ(p.counters().ignored, 3u);
}

TEST(NmeaParser, EachMalformedCaseIsRejectedWithItsReason) {
  const std::string body = "GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,W";
  EXPECT_EQ(only_reject("$" + body + "*6B\r\n"), nmea_reject_bad_checksum);
  EXPECT_EQ(only_reject("$" + body + "*G0\r\n"), nmea_reject_bad_checksum);
  EXPECT_EQ(only_reject("$" + body + "\r\n"), nmea_reject_no_checksum);
  EXPECT_EQ(only_reject("$" + body + "*6A\n"), nmea_reject_bad_terminator);
  EXPECT_EQ(only_reject("$" + body + "*6AX\r\n"), nmea_reject_bad_terminator);
  EXPECT_EQ(only_reject("$GPRMC," + std::string(90, '1') + "*00\r\n"), nmea_reject_overlong);
  std::string control = "$" + body + "*6A\r\n";
  control[20] = '\x01';
  EXPECT_EQ(only_reject(control), nmea_reject_bad_character);
  std::string high = "$" + body + "*6A\r\n";
  high[20] = static_cast<char>(0xC3);
  EXPECT_EQ(only_reject(high), nmea_reject_bad_character);
  EXPECT_EQ(only_reject(with_checksum("IIRMC,123519,A,,,,,022.4,084.4,230394,,")), nmea_reject_unknown_talker);
  EXPECT_EQ(only_reject(with_checksum("G")), nmea_reject_unknown_talker);
  const char* const bad_fields[] = {
      "GPRMC,123519,A,,,,,,084.4,230394,,",           // valid without speed
      "GPRMC,123519,A,,,,,022.4,,230394,,",           // valid without course
      "GPRMC,123519,A,,,,,22.4.1,084.4,230394,,",     // not a number
      "GPRMC,123519,A,,,,,-22.4,084.4,230394,,",      // a sign
      "GPRMC,123519,A,,,,,1000.01,084.4,230394,,",    // above the step's 1000 kn
      "GPRMC,123519,A,,,,,022.4,360.01,230394,,",     // beyond a full circle
      "GPRMC,123519,A,,,,,022.,084.4,230394,,",       // a point without decimals
      "GPRMC,1235,A,,,,,022.4,084.4,230394,,",        // short time
      "GPRMC,243519,A,,,,,022.4,084.4,230394,,",      // hour 24
      "GPRMC,123519.1234,A,,,,,022.4,084.4,230394,,", // four decimals of a second
      "GPRMC,123519,X,,,,,022.4,084.4,230394,,",      // status neither A nor V
      "GPRMC,123519,A,,,,,022.4,084.4,230394",        // too few fields
      "GPRMC,123519,A,,,,,022.4,084.4,230394,,,A,V,X",  // too many
      "GPVTG,054.7,T,034.4,M,005.5,K,010.2,N",        // unit letters swapped
      "GPVTG,054.7,034.4,005.5,010.2",                // the NMEA 1.5 form without units
  };
  for (const char* b : bad_fields) EXPECT_EQ(only_reject(with_checksum(b)), nmea_reject_bad_field) << b;
}

TEST(NmeaParser, ATruncatedSentenceDoesNotLoseTheNextOne) {
  NmeaParser p;
  const Fed f = feed(p, std::string("$GPRMC,1235") + kRmc);
  ASSERT_EQ(f.rejects.size(), 1u);
  EXPECT_EQ(f.rejects[0], nmea_reject_truncated);
  ASSERT_EQ(f.fixes.size(), 1u);
  EXPECT_EQ(f.fixes[0].speed_centiknots, 2240);
}

TEST(NmeaParser, LineErrorsDropTheSentenceInProgress) {
  NmeaParser p;
  const std::string s = kRmc;
  feed(p, s.substr(0, 30));
  EXPECT_EQ(p.line_error(nmea_line_parity), nmea_event_rejected);
  EXPECT_EQ(p.last_reject(), nmea_reject_line_error);
  Fed f = feed(p, s.substr(30));  // the rest of the damaged sentence: skipped, not garbage
  EXPECT_TRUE(f.events.empty());
  EXPECT_EQ(p.counters().garbage_octets, 0u);
  EXPECT_EQ(p.line_error(nmea_line_framing), nmea_event_none);  // between sentences
  EXPECT_EQ(p.line_error(nmea_line_overrun), nmea_event_none);
  f = feed(p, s);
  EXPECT_EQ(f.fixes.size(), 1u);
  EXPECT_EQ(p.counters().line_errors[nmea_line_parity], 1u);
  EXPECT_EQ(p.counters().line_errors[nmea_line_framing], 1u);
  EXPECT_EQ(p.counters().line_errors[nmea_line_overrun], 1u);
  EXPECT_EQ(p.counters().rejected[nmea_reject_line_error], 1u);
}

TEST(NmeaParser, GarbageIsCountedAndSkipped) {
  NmeaParser p;
  const Fed f = feed(p, std::string("\x00\xFFxyz\r\n", 7) + kRmc + "noise" + kRmc);
  EXPECT_EQ(f.fixes.size(), 2u);
  EXPECT_TRUE(f.rejects.empty());
  EXPECT_EQ(p.counters().garbage_octets, 5u + 5u);  // 00 FF x y z, n o i s e (CR LF are not)
}

TEST(NmeaParser, TheSentenceAccessorShowsWhatWasRejected) {
  NmeaParser p;
  const Fed f = feed(p, "$GPXXX*00\r\n");
  ASSERT_EQ(f.rejects.size(), 1u);
  std::string text;
  for (unsigned i = 0; i < p.sentence_length(); ++i) text += static_cast<char>(p.sentence()[i]);
  EXPECT_EQ(text, "$GPXXX*00\r\n");
  EXPECT_STREQ(nmea_reject_name(p.last_reject()), "bad_checksum");
}
