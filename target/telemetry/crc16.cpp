#include "target/telemetry/crc16.hpp"

namespace mpo_fw {

// Byte at a time without a table (256 words of ROM saved): for the polynomial 0x1021 the
// eight shift-and-xor steps of one octet fold into x = top ^ octet, x ^= x >> 4, and
// crc = (crc << 8) ^ (x << 12) ^ (x << 5) ^ x. Every intermediate is masked to 16 bits so
// the result is the same with a 16-bit int (C28x, AVR) and a 32-bit int (host).
uint16_t crc16_update(uint16_t crc, uint16_t octet) {
  uint16_t x = static_cast<uint16_t>(((crc >> 8) ^ octet) & 0xFFu);
  x = static_cast<uint16_t>(x ^ (x >> 4));
  const uint16_t shifted = static_cast<uint16_t>((crc << 8) & 0xFFFFu);
  const uint16_t x12 = static_cast<uint16_t>((x << 12) & 0xFFFFu);
  const uint16_t x5 = static_cast<uint16_t>((x << 5) & 0xFFFFu);
  return static_cast<uint16_t>(shifted ^ x12 ^ x5 ^ x);
}

uint16_t crc16(const uint16_t* octets, unsigned count) {
  uint16_t crc = kCrc16Init;
  for (unsigned i = 0; i < count; ++i) crc = crc16_update(crc, octets[i]);
  return crc;
}

}  // namespace mpo_fw
