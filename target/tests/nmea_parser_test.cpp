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
const std::string kRmcBody = "GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,W";

// The same bytes as a capture tool that strips CRs would log them.
std::string without_cr(const std::string& bytes) {
  std::string out;
  for (char c : bytes)
    if (c != '\r') out += c;
  return out;
}

// Published examples and field forms: fixes from RMC and VTG, valid and not, sentences that
// are ignored, and ones that are rejected for their checksum, talker or fields.
std::string mixed_sentences() {
  return std::string(kRmc) + "$GPVTG,054.7,T,034.4,M,005.5,N,010.2,K*48\r\n" +
         "$GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,*47\r\n" + "$PGRME,15.0,M,45.0,M,25.0,M*1C\r\n" +
         "$GPRMC,225446,A,4916.45,N,12311.12,W,000.5,054.7,191194,020.3,E*68\r\n" +
         with_checksum("GNRMC,235959.125,A,,,,,12.345,359.99,010100,,,A") + with_checksum("GPRMC,123519,V,,,,,,,230394,,") +
         with_checksum("GPVTG,054.7,T,034.4,M,005.5,N,010.2,K,N") +
         "$GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,W*6B\r\n" +
         with_checksum("IIRMC,123519,A,,,,,022.4,084.4,230394,,") + with_checksum("GPRMC,1235,A,,,,,022.4,084.4,230394,,");
}

void expect_same_fixes(const std::vector<NmeaFix>& a, const std::vector<NmeaFix>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].valid, b[i].valid) << i;
    EXPECT_EQ(a[i].from_vtg, b[i].from_vtg) << i;
    EXPECT_EQ(a[i].has_utc, b[i].has_utc) << i;
    EXPECT_EQ(a[i].utc_ms, b[i].utc_ms) << i;
    EXPECT_EQ(a[i].speed_centiknots, b[i].speed_centiknots) << i;
    EXPECT_EQ(a[i].course_centideg, b[i].course_centideg) << i;
  }
}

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
  const std::string& body = kRmcBody;
  EXPECT_EQ(only_reject("$" + body + "*6B\r\n"), nmea_reject_bad_checksum);
  EXPECT_EQ(only_reject("$" + body + "*G0\r\n"), nmea_reject_bad_checksum);
  EXPECT_EQ(only_reject("$" + body + "\r\n"), nmea_reject_no_checksum);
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

TEST(NmeaParser, BareLfSentencesGiveTheSameFixesAsCrLf) {
  NmeaParser crlf;
  NmeaParser lf;
  const Fed a = feed(crlf, mixed_sentences());
  const Fed b = feed(lf, without_cr(mixed_sentences()));
  ASSERT_EQ(a.fixes.size(), 6u);  // 4 RMC, 2 VTG
  expect_same_fixes(a.fixes, b.fixes);
  EXPECT_EQ(a.events, b.events);
  EXPECT_EQ(a.rejects, b.rejects);
  const NmeaCounters& c = crlf.counters();
  const NmeaCounters& d = lf.counters();
  EXPECT_EQ(c.fixes_rmc, d.fixes_rmc);
  EXPECT_EQ(c.fixes_vtg, d.fixes_vtg);
  EXPECT_EQ(c.ignored, d.ignored);
  EXPECT_EQ(c.garbage_octets, d.garbage_octets);
  for (unsigned r = 0; r < nmea_reject_count; ++r) EXPECT_EQ(c.rejected[r], d.rejected[r]) << nmea_reject_name(NmeaReject(r));
}

TEST(NmeaParser, TheBareLfFixIsReadyAtTheLf) {
  NmeaParser p;
  const std::string s = without_cr(kRmc);
  for (size_t i = 0; i + 1 < s.size(); ++i) EXPECT_EQ(p.feed(static_cast<uint16_t>(s[i])), nmea_event_none) << i;
  EXPECT_EQ(p.feed('\n'), nmea_event_fix);
  EXPECT_EQ(p.last_fix().speed_centiknots, 2240);
}

TEST(NmeaParser, LineEndsAreCountedByKindForAcceptedAndIgnoredSentences) {
  NmeaParser crlf;
  feed(crlf, mixed_sentences());
  const NmeaCounters& c = crlf.counters();
  EXPECT_EQ(c.fixes_rmc + c.fixes_vtg + c.ignored, 8u);  // 6 fixes, GGA and PGRME ignored
  EXPECT_EQ(c.terminated_crlf, 8u);                      // the 3 rejected ones are not counted
  EXPECT_EQ(c.terminated_lf, 0u);
  NmeaParser lf;
  feed(lf, without_cr(mixed_sentences()));
  EXPECT_EQ(lf.counters().terminated_crlf, 0u);
  EXPECT_EQ(lf.counters().terminated_lf, 8u);
}

TEST(NmeaParser, CrLfAndBareLfMixInOneStream) {
  NmeaParser p;
  const std::string vtg = "$GPVTG,054.7,T,034.4,M,005.5,N,010.2,K*48\r\n";
  const std::string gga = "$GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,*47\r\n";
  const Fed f = feed(p, std::string(kRmc) + without_cr(vtg) + without_cr(kRmc) + gga + without_cr(gga) + vtg);
  ASSERT_EQ(f.fixes.size(), 4u);
  EXPECT_TRUE(f.rejects.empty());
  EXPECT_EQ(f.fixes[1].speed_centiknots, 550);
  EXPECT_EQ(f.fixes[2].speed_centiknots, 2240);
  EXPECT_EQ(f.fixes[3].utc_ms, f.fixes[2].utc_ms);  // the VTG after a bare-LF RMC takes its time
  EXPECT_EQ(p.counters().terminated_crlf, 3u);
  EXPECT_EQ(p.counters().terminated_lf, 3u);
  EXPECT_EQ(p.counters().ignored, 2u);
  EXPECT_EQ(p.counters().garbage_octets, 0u);
}

TEST(NmeaParser, OtherLineEndsAreRejectedAndTheChecksumStaysMandatory) {
  struct Case {
    const char* end;  // what follows the body of kRmc
    NmeaReject why;
  };
  const Case cases[] = {
      {"*6A\r\r\n", nmea_reject_bad_terminator},  // CR CR LF
      {"*6A\rX\n", nmea_reject_bad_terminator},    // CR, then neither LF nor '$'
      {"*6AX\n", nmea_reject_bad_terminator},
      {"*6A \n", nmea_reject_bad_terminator},
      {"\n", nmea_reject_no_checksum},  // a bare LF ends a sentence only after a checksum
      {"\r", nmea_reject_no_checksum},
      {"*\n", nmea_reject_bad_checksum},
      {"*6\n", nmea_reject_bad_checksum},
      {"*6B\n", nmea_reject_bad_checksum},
  };
  for (const Case& c : cases) EXPECT_EQ(only_reject("$" + kRmcBody + c.end), c.why) << ::testing::PrintToString(c.end);
}

TEST(NmeaParser, TheNextSentenceIsReadAfterARejectedLineEnd) {
  // CR then '$': the sentence never ended, as with any '$' inside one.
  NmeaParser p;
  Fed f = feed(p, "$" + kRmcBody + "*6A\r" + without_cr(kRmc));
  EXPECT_EQ(f.rejects, (std::vector<NmeaReject>{nmea_reject_truncated}));
  EXPECT_EQ(f.fixes.size(), 1u);
  // CR CR LF: the stray LF ends the rejected sentence and is not garbage.
  f = feed(p, "$" + kRmcBody + "*6A\r\r\n" + without_cr(kRmc));
  EXPECT_EQ(f.rejects, (std::vector<NmeaReject>{nmea_reject_bad_terminator}));
  EXPECT_EQ(f.fixes.size(), 1u);
  f = feed(p, "$" + kRmcBody + "*6B\n" + "$" + kRmcBody + "\r" + without_cr(kRmc));
  EXPECT_EQ(f.rejects, (std::vector<NmeaReject>{nmea_reject_bad_checksum, nmea_reject_no_checksum}));
  EXPECT_EQ(f.fixes.size(), 1u);
  EXPECT_EQ(p.counters().garbage_octets, 0u);
  EXPECT_EQ(p.counters().terminated_lf, 3u);  // the accepted ones only
  EXPECT_EQ(p.counters().terminated_crlf, 0u);
}

TEST(NmeaParser, TheLengthLimitCountsABareLfAsCrLf) {
  // '$' + 76 + '*' + 2 hex = 80 octets before the line end: 82 with CR LF, the most allowed.
  const std::string longest = with_checksum("GPTXT," + std::string(70, 'A'));
  ASSERT_EQ(longest.size(), kNmeaMaxSentence);
  const std::string too_long = with_checksum("GPTXT," + std::string(71, 'A'));
  NmeaParser crlf;
  Fed f = feed(crlf, longest);
  EXPECT_EQ(f.events, (std::vector<NmeaEvent>{nmea_event_ignored}));
  NmeaParser lf;
  f = feed(lf, without_cr(longest));
  EXPECT_EQ(f.events, (std::vector<NmeaEvent>{nmea_event_ignored}));
  EXPECT_EQ(lf.sentence_length(), kNmeaMaxSentence - 1u);
  EXPECT_EQ(only_reject(too_long), nmea_reject_overlong);
  EXPECT_EQ(only_reject(without_cr(too_long)), nmea_reject_overlong);  // 81 octets, but 83 with CR LF
  // The rejected sentence ended at its LF: the next one is read and nothing is garbage.
  NmeaParser next;
  f = feed(next, without_cr(too_long) + without_cr(kRmc));
  EXPECT_EQ(f.fixes.size(), 1u);
  EXPECT_EQ(next.counters().garbage_octets, 0u);
}
