// NMEA 0183 receiver for the Garmin GPS 35 on SCI (issue 5, DESIGN.md 7): octets in, one at
// a time, from the SCI receive ring buffer; fixed-point fixes out, no floats, no heap.
//
// Framing: a sentence is '$', the body, '*', two hex digits of the XOR of the body (the
// characters between '$' and '*'), then CR LF or a bare LF. NMEA 0183 v3.01 section 5.3 (as
// quoted in specs/hardware-facts.md 7) ends every sentence with CR LF; a bare LF is accepted
// as well because many real receiver captures end their lines with one (a logger or capture
// tool stripped the CR; gpsd accepts both), and `mpo nmea` runs this parser on them. Nothing
// else is relaxed: the checksum stays mandatory (CR or LF before '*' is no_checksum), and
// after it only CR LF or LF may follow (CR then anything but LF, or any other octet, is
// bad_terminator; CR then '$' is truncated, as is any '$' inside a sentence). The length
// limit is the standard's 82 characters from '$' through CR LF, and it counts the terminator
// as CR LF whichever one arrived: at most 80 octets from '$' through the second checksum
// digit, so a bare-LF sentence is at most 81 octets. Every accepted or ignored sentence is
// counted by how it ended (terminated_crlf, terminated_lf). The fix is ready at the LF, i.e.
// at the sample in which the sentence's last octet arrived.
//
// Sentences used (field layouts: Garmin GPS 35LP / TracPak specifications, in
// specs/hardware-facts.md 7):
//   $--RMC,hhmmss[.sss],A|V,lat,N|S,lon,E|W,knots,course,ddmmyy,var,E|W[,mode[,nav]]
//   $--VTG,course,T,course_mag,M,knots,N,kmh,K[,mode]
// from talker GP (GPS) or GN (combined GNSS). Other sentences of GNSS talkers and Garmin's
// proprietary $P sentences are well formed but not used: counted as ignored.
//
// A fix is valid when RMC says A and its NMEA 2.3 mode (if present) is not N; a VTG carries
// validity only through its mode (A or D valid); without one it takes the validity and UTC of
// the last accepted RMC. A valid fix must carry speed and course; an invalid one may leave
// them empty (then 0). Anything else malformed is rejected with its reason and never becomes
// a fix.
#ifndef MPO_TARGET_GPS_NMEA_PARSER_HPP
#define MPO_TARGET_GPS_NMEA_PARSER_HPP

#include <stdint.h>

namespace mpo_fw {

// Why a sentence (or the octets before one) was dropped.
enum NmeaReject {
  nmea_reject_bad_checksum = 0,   // the two hex digits are not the XOR of the body
  nmea_reject_no_checksum,        // CR or LF before '*' (a sentence must carry one)
  nmea_reject_overlong,           // more than 82 characters, the terminator counted as CR LF
  nmea_reject_truncated,          // a '$' arrived before the sentence ended
  nmea_reject_bad_character,      // a control or non-ASCII octet inside the sentence
  nmea_reject_bad_terminator,     // the checksum not followed by CR LF or LF
  nmea_reject_unknown_talker,     // not a GNSS talker (GP, GN, GL, GA, GB, BD, GQ) nor $P
  nmea_reject_bad_field,          // RMC / VTG with a malformed, missing or out-of-range field
  nmea_reject_line_error,         // a framing, parity or overrun error inside the sentence
  nmea_reject_count
};

// What one octet completed.
enum NmeaEvent {
  nmea_event_none = 0,
  nmea_event_fix,       // an RMC or VTG accepted: last_fix() holds it
  nmea_event_ignored,   // a well-formed sentence that is not used
  nmea_event_rejected   // a sentence dropped: last_reject() says why
};

enum NmeaLineError { nmea_line_framing = 0, nmea_line_parity, nmea_line_overrun };

struct NmeaFix {
  uint16_t valid;            // 1: the receiver reports a valid fix
  uint16_t from_vtg;         // 0: RMC, 1: VTG
  uint16_t has_utc;          // 1: utc_ms is known (RMC, or a VTG after an RMC)
  int32_t utc_ms;            // milliseconds since 00:00:00 UTC, [0, 86401000)
  int32_t speed_centiknots;  // speed over ground, 0.01 kn, [0, 100000] (the step's input range)
  int32_t course_centideg;   // course over ground, 0.01 deg true, [0, 36000)
};

struct NmeaCounters {
  uint32_t fixes_rmc;
  uint32_t fixes_vtg;
  uint32_t ignored;
  // How each accepted or ignored sentence ended, so that `mpo nmea` shows whether a capture
  // lost its CRs: the two sum to fixes_rmc + fixes_vtg + ignored (until one saturates).
  uint32_t terminated_crlf;
  uint32_t terminated_lf;
  uint32_t rejected[nmea_reject_count];
  uint32_t garbage_octets;   // octets outside any sentence other than CR and LF
  uint32_t line_errors[3];   // framing, parity, overrun, as the SCI reported them
};

// The longest sentence: '$' through CR LF (NMEA 0183 5.3: 82 characters), also the size of the
// buffer. One that ends in a bare LF is at most 81 octets: the limit counts the same
// characters either way.
const unsigned kNmeaMaxSentence = 82u;

class NmeaParser {
 public:
  NmeaParser();

  // One received octet (0..255; higher bits are ignored).
  NmeaEvent feed(uint16_t octet);
  // A receive error the SCI flagged (SCIRXST FE / PE / OE): the sentence in progress is
  // dropped, as its octets can no longer be trusted.
  NmeaEvent line_error(NmeaLineError error);

  const NmeaFix& last_fix() const { return fix_; }
  NmeaReject last_reject() const { return reject_; }
  const NmeaCounters& counters() const { return counters_; }
  // The sentence that the last event was about: from '$' up to the octet that completed or
  // broke it (one octet per element, 0..255).
  const uint16_t* sentence() const { return text_; }
  unsigned sentence_length() const { return length_; }

 private:
  // skipping: the rest of a rejected sentence, up to its LF (its octets are not garbage).
  enum State { outside, body, checksum_high, checksum_low, want_cr_or_lf, want_lf, skipping };

  NmeaEvent start(uint16_t c);
  NmeaEvent dispatch(uint16_t c);
  NmeaEvent in_body(uint16_t c);
  NmeaEvent in_checksum(uint16_t c);
  NmeaEvent at_end(bool bare_lf);
  NmeaEvent reject(NmeaReject why);
  NmeaEvent interpret();
  NmeaEvent interpret_rmc();
  NmeaEvent interpret_vtg();
  void append(uint16_t c);

  State state_;
  uint16_t text_[kNmeaMaxSentence];
  unsigned length_;
  unsigned body_end_;     // index of '*'
  uint16_t xor_;          // running checksum of the body
  uint16_t received_;     // the checksum as received
  NmeaFix fix_;
  NmeaFix last_rmc_;
  uint16_t have_rmc_;
  NmeaReject reject_;
  NmeaCounters counters_;
};

// A short name of the reason ("bad_checksum", ...), for logs and `mpo nmea`.
const char* nmea_reject_name(NmeaReject why);

}  // namespace mpo_fw

#endif
