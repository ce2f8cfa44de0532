#include "nmea_fields.hpp"

namespace mpo_fw {

namespace {

bool is_digit(uint16_t c) { return c >= '0' && c <= '9'; }
int32_t digit_value(uint16_t c) { return static_cast<int32_t>(c) - static_cast<int32_t>('0'); }

// Digits text[from, to) as a number; false if any is not a digit or there are none.
bool parse_digits(const uint16_t* text, unsigned from, unsigned to, int32_t* value) {
  if (from >= to) return false;
  int32_t v = 0;
  for (unsigned i = from; i < to; ++i) {
    if (!is_digit(text[i])) return false;
    v = v * 10 + digit_value(text[i]);
  }
  *value = v;
  return true;
}

unsigned find_point(const NmeaField& f) {
  for (unsigned i = 0; i < f.length; ++i)
    if (f.text[i] == '.') return i;
  return f.length;
}

}  // namespace

unsigned nmea_split_fields(const uint16_t* text, unsigned length, NmeaField* fields, unsigned max_fields) {
  unsigned count = 0;
  unsigned begin = 0;
  for (unsigned i = 0; i <= length; ++i) {
    if (i < length && text[i] != ',') continue;
    if (count < max_fields) {
      fields[count].text = text + begin;
      fields[count].length = i - begin;
    }
    ++count;
    begin = i + 1;
  }
  return count;
}

bool nmea_field_empty(const NmeaField& f) { return f.length == 0; }

bool nmea_field_is(const NmeaField& f, uint16_t c) { return f.length == 1 && f.text[0] == c; }

bool nmea_parse_hundredths(const NmeaField& f, int32_t max_hundredths, int32_t* hundredths) {
  const unsigned point = find_point(f);
  if (point == 0 || point > 6) return false;
  int32_t whole = 0;
  if (!parse_digits(f.text, 0, point, &whole)) return false;
  int32_t fraction = 0;  // hundredths from the first two decimals
  int32_t round_up = 0;  // the third decimal, half up
  for (unsigned i = point + 1; i < f.length; ++i) {
    if (!is_digit(f.text[i])) return false;
    const unsigned place = i - point;  // 1: tenths, 2: hundredths, 3: thousandths
    if (place == 1) fraction += 10 * digit_value(f.text[i]);
    if (place == 2) fraction += digit_value(f.text[i]);
    if (place == 3) round_up = digit_value(f.text[i]) >= 5 ? 1 : 0;
  }
  if (point + 1 == f.length) return false;  // "12." has no decimals after its point
  const int32_t value = whole * 100 + fraction + round_up;
  if (value > max_hundredths) return false;
  *hundredths = value;
  return true;
}

bool nmea_parse_utc_ms(const NmeaField& f, int32_t* ms) {
  const unsigned point = find_point(f);
  if (point != 6 || f.length > 10 || f.length == 7) return false;
  int32_t hh = 0, mm = 0, ss = 0;
  if (!parse_digits(f.text, 0, 2, &hh) || !parse_digits(f.text, 2, 4, &mm) || !parse_digits(f.text, 4, 6, &ss))
    return false;
  if (hh > 23 || mm > 59 || ss > 60) return false;
  static const int32_t kPlace[3] = {100, 10, 1};  // ms per tenth, hundredth, thousandth
  int32_t millis = 0;
  for (unsigned i = 7; i < f.length; ++i) {
    if (!is_digit(f.text[i])) return false;
    millis += kPlace[i - 7] * digit_value(f.text[i]);
  }
  *ms = ((hh * 60 + mm) * 60 + ss) * 1000 + millis;
  return true;
}

uint16_t nmea_hex_digit(uint16_t c) {
  if (c >= '0' && c <= '9') return static_cast<uint16_t>(c - '0');
  if (c >= 'A' && c <= 'F') return static_cast<uint16_t>(c - 'A' + 10);
  if (c >= 'a' && c <= 'f') return static_cast<uint16_t>(c - 'a' + 10);
  return 16;
}

}  // namespace mpo_fw
