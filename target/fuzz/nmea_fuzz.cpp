// libFuzzer target of the firmware's NMEA parser (issue 5): any byte stream, with receive
// errors injected where an input byte says so, must never crash, hang or trip a sanitizer,
// every fix it accepts must be one the step can take (the ranges the header states), and
// the line-end counters must account for exactly the sentences accepted or ignored, none of
// them longer than the 82-character limit (81 octets when it ended in a bare LF).
// Built and run by .ci/fuzz.sh with clang's -fsanitize=fuzzer,address,undefined.
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "target/gps/nmea_parser.hpp"

namespace {

void require(bool ok) {
  if (!ok) std::abort();
}

void check_fix(const mpo_fw::NmeaFix& f) {
  require(f.valid <= 1 && f.from_vtg <= 1 && f.has_utc <= 1);
  require(f.speed_centiknots >= 0 && f.speed_centiknots <= 100000);
  require(f.course_centideg >= 0 && f.course_centideg < 36000);
  require(!f.has_utc || (f.utc_ms >= 0 && f.utc_ms < 86401000));
}

// A well-formed sentence ends in LF; with CR LF it may use all 82 octets, with a bare LF one
// fewer, as the limit counts the terminator as CR LF.
void check_sentence(const mpo_fw::NmeaParser& p) {
  const unsigned n = p.sentence_length();
  require(n >= 2 && p.sentence()[n - 1] == '\n');
  const bool crlf = p.sentence()[n - 2] == '\r';
  require(n <= mpo_fw::kNmeaMaxSentence - (crlf ? 0u : 1u));
}

void check_counters(const mpo_fw::NmeaCounters& c) {
  const uint64_t ends = uint64_t(c.terminated_crlf) + c.terminated_lf;
  require(ends == uint64_t(c.fixes_rmc) + c.fixes_vtg + c.ignored);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  mpo_fw::NmeaParser parser;
  // The first byte chooses a receive-error marker: an octet equal to it, if followed by
  // 0, 1 or 2, is a framing, parity or overrun error instead of data.
  const unsigned marker = size > 0 ? data[0] : 0x100;
  for (size_t i = size > 0 ? 1 : 0; i < size; ++i) {
    mpo_fw::NmeaEvent e;
    if (data[i] == marker && i + 1 < size && data[i + 1] < 3) {
      e = parser.line_error(static_cast<mpo_fw::NmeaLineError>(data[i + 1]));
      ++i;
    } else {
      e = parser.feed(data[i]);
    }
    require(parser.sentence_length() <= mpo_fw::kNmeaMaxSentence);
    if (e == mpo_fw::nmea_event_fix) check_fix(parser.last_fix());
    if (e == mpo_fw::nmea_event_fix || e == mpo_fw::nmea_event_ignored) check_sentence(parser);
    check_counters(parser.counters());
    if (e == mpo_fw::nmea_event_rejected) require(parser.last_reject() < mpo_fw::nmea_reject_count);
  }
  return 0;
}
