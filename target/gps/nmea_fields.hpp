// The fields of one NMEA sentence body and their conversion to fixed point, without floats
// (DESIGN.md 6): decimal numbers to hundredths, UTC to milliseconds.
#ifndef MPO_TARGET_GPS_NMEA_FIELDS_HPP
#define MPO_TARGET_GPS_NMEA_FIELDS_HPP

#include <stdint.h>

namespace mpo_fw {

// One comma-separated field: octets (0..255), not terminated.
struct NmeaField {
  const uint16_t* text;
  unsigned length;
};

// Splits text[0, length) at commas into at most max_fields fields; returns how many the text
// holds (more than max_fields: the extra ones are counted, not stored).
unsigned nmea_split_fields(const uint16_t* text, unsigned length, NmeaField* fields, unsigned max_fields);

bool nmea_field_empty(const NmeaField& f);
// The field is exactly the one character c.
bool nmea_field_is(const NmeaField& f, uint16_t c);

// "ddd[.ddd...]" (no sign, at most 6 integer digits) to hundredths, rounded half up on the
// third decimal (exact: decimal digits, no binary fraction); false when malformed or above
// max_hundredths.
bool nmea_parse_hundredths(const NmeaField& f, int32_t max_hundredths, int32_t* hundredths);

// "hhmmss[.s[s[s]]]" to milliseconds since midnight; hh < 24, mm < 60, ss <= 60 (a leap
// second); more than three decimals are rejected.
bool nmea_parse_utc_ms(const NmeaField& f, int32_t* ms);

// '0'-'9', 'A'-'F', 'a'-'f' to 0..15; 16 otherwise.
uint16_t nmea_hex_digit(uint16_t c);

}  // namespace mpo_fw

#endif
