#include "nmea_parser.hpp"

#include "nmea_fields.hpp"

namespace mpo_fw {

namespace {

const unsigned kMaxFields = 16;
const int32_t kMaxSpeedCentiknots = 100000;  // the step's input range (1000 kn)
const int32_t kFullCircleCentideg = 36000;

// Saturating, so that a counter read after years of running is at worst pinned.
void count(uint32_t* c) {
  if (*c != 0xFFFFFFFFUL) ++*c;
}

bool is_printable(uint16_t c) { return c >= 0x20 && c <= 0x7E; }

bool talker_is(const uint16_t* t, char a, char b) { return t[0] == static_cast<uint16_t>(a) && t[1] == static_cast<uint16_t>(b); }

// GNSS talkers of NMEA 0183 v4.1: GP GPS, GN combined, GL GLONASS, GA Galileo, GB / BD
// BeiDou, GQ QZSS.
bool is_gnss_talker(const uint16_t* t) {
  return talker_is(t, 'G', 'P') || talker_is(t, 'G', 'N') || talker_is(t, 'G', 'L') || talker_is(t, 'G', 'A') ||
         talker_is(t, 'G', 'B') || talker_is(t, 'B', 'D') || talker_is(t, 'G', 'Q');
}

bool type_is(const uint16_t* t, const char* name) {
  return t[0] == static_cast<uint16_t>(name[0]) && t[1] == static_cast<uint16_t>(name[1]) && t[2] == static_cast<uint16_t>(name[2]);
}

// Course in hundredths of a degree, [0, 36000): 360.00 (some receivers print it) is 0.
bool parse_course(const NmeaField& f, int32_t* course) {
  int32_t c = 0;
  if (!nmea_parse_hundredths(f, kFullCircleCentideg, &c)) return false;
  *course = c == kFullCircleCentideg ? 0 : c;
  return true;
}

// Speed and course of a valid fix are required; of an invalid one they may be empty (0).
bool parse_motion(const NmeaField& speed, const NmeaField& course, bool valid, NmeaFix* fix) {
  fix->speed_centiknots = 0;
  fix->course_centideg = 0;
  if (!valid && nmea_field_empty(speed) && nmea_field_empty(course)) return true;
  return nmea_parse_hundredths(speed, kMaxSpeedCentiknots, &fix->speed_centiknots) &&
         parse_course(course, &fix->course_centideg);
}

// NMEA 2.3 mode indicator: A autonomous, D differential valid; E estimated, M manual, S
// simulator, N not valid are not a measured fix.
bool mode_is_valid(const NmeaField& mode) { return nmea_field_is(mode, 'A') || nmea_field_is(mode, 'D'); }

NmeaFix empty_fix() {
  NmeaFix f;
  f.valid = 0;
  f.from_vtg = 0;
  f.has_utc = 0;
  f.utc_ms = 0;
  f.speed_centiknots = 0;
  f.course_centideg = 0;
  return f;
}

}  // namespace

NmeaParser::NmeaParser()
    : state_(outside), length_(0), body_end_(0), xor_(0), received_(0), fix_(empty_fix()), last_rmc_(empty_fix()),
      have_rmc_(0), reject_(nmea_reject_bad_checksum) {
  counters_.fixes_rmc = counters_.fixes_vtg = counters_.ignored = counters_.garbage_octets = 0;
  counters_.terminated_crlf = counters_.terminated_lf = 0;
  for (unsigned i = 0; i < nmea_reject_count; ++i) counters_.rejected[i] = 0;
  for (unsigned i = 0; i < 3; ++i) counters_.line_errors[i] = 0;
}

void NmeaParser::append(uint16_t c) {
  if (length_ < kNmeaMaxSentence) text_[length_++] = c;
}

NmeaEvent NmeaParser::reject(NmeaReject why) {
  reject_ = why;
  count(&counters_.rejected[why]);
  state_ = skipping;
  return nmea_event_rejected;
}

NmeaEvent NmeaParser::line_error(NmeaLineError error) {
  count(&counters_.line_errors[error]);
  if (state_ == outside) return nmea_event_none;
  return reject(nmea_reject_line_error);
}

NmeaEvent NmeaParser::start(uint16_t c) {
  if (c == '$') {
    length_ = 0;
    xor_ = 0;
    append(c);
    state_ = body;
  } else if (c != '\r' && c != '\n') {
    count(&counters_.garbage_octets);
  }
  return nmea_event_none;
}

NmeaEvent NmeaParser::feed(uint16_t octet) {
  const uint16_t c = static_cast<uint16_t>(octet & 0xFFu);
  if (state_ == outside) return start(c);
  if (state_ == skipping) {
    if (c == '$') return start(c);
    if (c == '\n') state_ = outside;
    return nmea_event_none;
  }
  if (c == '$') {  // a new sentence before this one ended: drop it, keep the new one
    const NmeaEvent e = reject(nmea_reject_truncated);
    start(c);
    return e;
  }
  if (length_ >= kNmeaMaxSentence) return reject(nmea_reject_overlong);
  append(c);
  const NmeaEvent e = dispatch(c);
  if (state_ == skipping && c == '\n') state_ = outside;  // the rejected sentence ended here
  return e;
}

NmeaEvent NmeaParser::dispatch(uint16_t c) {
  switch (state_) {
    case body:
      return in_body(c);
    case checksum_high:
    case checksum_low:
      return in_checksum(c);
    case want_cr_or_lf:
      if (c == '\n') {
        // A bare LF (a capture that lost its CR): the CR it stands for still counts towards
        // the 82, so that the limit means the same characters as with CR LF.
        if (length_ > kNmeaMaxSentence - 1u) return reject(nmea_reject_overlong);
        return at_end(true);
      }
      if (c != '\r') return reject(nmea_reject_bad_terminator);
      state_ = want_lf;
      return nmea_event_none;
    case want_lf:
      if (c != '\n') return reject(nmea_reject_bad_terminator);
      return at_end(false);
    default:
      return reject(nmea_reject_truncated);
  }
}

NmeaEvent NmeaParser::in_body(uint16_t c) {
  if (c == '*') {
    body_end_ = length_ - 1;
    state_ = checksum_high;
    return nmea_event_none;
  }
  if (c == '\r' || c == '\n') return reject(nmea_reject_no_checksum);
  if (!is_printable(c)) return reject(nmea_reject_bad_character);
  xor_ = static_cast<uint16_t>(xor_ ^ c);
  return nmea_event_none;
}

NmeaEvent NmeaParser::in_checksum(uint16_t c) {
  const uint16_t digit = nmea_hex_digit(c);
  if (digit > 15) return reject(nmea_reject_bad_checksum);
  if (state_ == checksum_high) {
    received_ = static_cast<uint16_t>(digit << 4);
    state_ = checksum_low;
    return nmea_event_none;
  }
  received_ = static_cast<uint16_t>(received_ | digit);
  state_ = want_cr_or_lf;
  return nmea_event_none;
}

NmeaEvent NmeaParser::at_end(bool bare_lf) {
  const NmeaEvent e = received_ != xor_ ? reject(nmea_reject_bad_checksum) : interpret();
  if (e == nmea_event_fix || e == nmea_event_ignored)
    count(bare_lf ? &counters_.terminated_lf : &counters_.terminated_crlf);
  state_ = outside;
  return e;
}

// The body is text_[1, body_end_): talker (2), type (3), then ",field,...".
NmeaEvent NmeaParser::interpret() {
  const uint16_t* t = text_ + 1;
  const unsigned n = body_end_ - 1;
  if (n >= 1 && t[0] == 'P') {  // proprietary ($PGRME, $PGRMT, ...)
    count(&counters_.ignored);
    return nmea_event_ignored;
  }
  if (n < 5 || !is_gnss_talker(t)) return reject(nmea_reject_unknown_talker);
  const bool position_talker = talker_is(t, 'G', 'P') || talker_is(t, 'G', 'N');
  if (position_talker && type_is(t + 2, "RMC")) return interpret_rmc();
  if (position_talker && type_is(t + 2, "VTG")) return interpret_vtg();
  count(&counters_.ignored);
  return nmea_event_ignored;
}

NmeaEvent NmeaParser::interpret_rmc() {
  NmeaField f[kMaxFields];
  // Fields after the address: 1 UTC ... 11 variation E/W, [12 mode], [13 navigation status].
  const unsigned count_with_address = nmea_split_fields(text_ + 1, body_end_ - 1, f, kMaxFields);
  if (count_with_address < 12 || count_with_address > 14 || f[0].length != 5) return reject(nmea_reject_bad_field);
  NmeaFix fix = empty_fix();
  if (!nmea_parse_utc_ms(f[1], &fix.utc_ms)) return reject(nmea_reject_bad_field);
  fix.has_utc = 1;
  if (!nmea_field_is(f[2], 'A') && !nmea_field_is(f[2], 'V')) return reject(nmea_reject_bad_field);
  bool valid = nmea_field_is(f[2], 'A');
  if (count_with_address >= 13 && nmea_field_is(f[12], 'N')) valid = false;
  if (!parse_motion(f[7], f[8], valid, &fix)) return reject(nmea_reject_bad_field);
  fix.valid = valid ? 1 : 0;
  fix_ = fix;
  last_rmc_ = fix;
  have_rmc_ = 1;
  count(&counters_.fixes_rmc);
  return nmea_event_fix;
}

NmeaEvent NmeaParser::interpret_vtg() {
  NmeaField f[kMaxFields];
  // 1 course T, 2 'T', 3 magnetic course, 4 'M', 5 knots, 6 'N', 7 km/h, 8 'K', [9 mode].
  const unsigned count_with_address = nmea_split_fields(text_ + 1, body_end_ - 1, f, kMaxFields);
  if (count_with_address < 9 || count_with_address > 10 || f[0].length != 5) return reject(nmea_reject_bad_field);
  if (!nmea_field_is(f[2], 'T') || !nmea_field_is(f[4], 'M') || !nmea_field_is(f[6], 'N') || !nmea_field_is(f[8], 'K'))
    return reject(nmea_reject_bad_field);
  NmeaFix fix = empty_fix();
  fix.from_vtg = 1;
  bool valid = have_rmc_ != 0 && last_rmc_.valid != 0;
  if (count_with_address == 10) valid = mode_is_valid(f[9]);
  if (have_rmc_) {
    fix.has_utc = 1;
    fix.utc_ms = last_rmc_.utc_ms;
  }
  if (!parse_motion(f[5], f[1], valid, &fix)) return reject(nmea_reject_bad_field);
  fix.valid = valid ? 1 : 0;
  fix_ = fix;
  count(&counters_.fixes_vtg);
  return nmea_event_fix;
}

const char* nmea_reject_name(NmeaReject why) {
  switch (why) {
    case nmea_reject_bad_checksum: return "bad_checksum";
    case nmea_reject_no_checksum: return "no_checksum";
    case nmea_reject_overlong: return "overlong";
    case nmea_reject_truncated: return "truncated";
    case nmea_reject_bad_character: return "bad_character";
    case nmea_reject_bad_terminator: return "bad_terminator";
    case nmea_reject_unknown_talker: return "unknown_talker";
    case nmea_reject_bad_field: return "bad_field";
    case nmea_reject_line_error: return "line_error";
    default: return "unknown";
  }
}

}  // namespace mpo_fw
