#ifndef MPO_TARGET_TELEMETRY_CRC16_HPP
#define MPO_TARGET_TELEMETRY_CRC16_HPP

// CRC-16/CCITT-FALSE (FRAME.md, "CRC"): poly 0x1021, init 0xFFFF, no reflection, xorout 0.
// Catalogue check value: the CRC of the ASCII octets "123456789" is 0x29B1.
// Octets are held one per uint16_t (CHAR_BIT is 16 on the C28x); only the low 8 bits of
// each element are used.
#include <stdint.h>

namespace mpo_fw {

const uint16_t kCrc16Init = 0xFFFFu;

// The register after one more octet: feed octets in stream order, starting from kCrc16Init.
uint16_t crc16_update(uint16_t crc, uint16_t octet);

// The CRC of count octets, octets[0] first.
uint16_t crc16(const uint16_t* octets, unsigned count);

}  // namespace mpo_fw

#endif
