// The GPS receive path on SCI (issue 5, DESIGN.md 7): 8N1 at a configurable baud (4800 by
// default, the Garmin GPS 35's; specs/hardware-facts.md 7), the 16-word receive FIFO
// drained into a ring buffer by sci_receive() (from the SCI receive interrupt, or from the
// 50 Hz loop: at 4800 baud the FIFO holds 33 ms of data, more than one 20 ms period), and
// the ring drained into the NMEA parser by the loop. Receive errors travel through the
// ring in order with the octets, so the parser drops exactly the damaged sentence.
#ifndef MPO_TARGET_DRIVERS_SCI_RECEIVER_HPP
#define MPO_TARGET_DRIVERS_SCI_RECEIVER_HPP

#include <stdint.h>

#include "target/drivers/octet_ring.hpp"
#include "target/gps/nmea_parser.hpp"
#include "target/registers/f28335_system.hpp"  // kLspclkHz

namespace mpo_fw {


// BRR = LSPCLK / (8 baud) - 1, rounded to nearest (4800 baud: 976, 4797.9 baud, -0.04 %).
uint16_t sci_baud_register(uint32_t lspclk_hz, uint32_t baud);

// Ring entries: an octet in bits 7:0, or a receive error (kRingLineError | NmeaLineError).
// A full ring drops the newest entry and counts it in `dropped`: a lost octet damages one
// sentence, which the parser's checksum or framing then rejects.
const uint16_t kRingLineError = 0x8000u;

// 8N1 at `baud`, FIFO enabled, released from reset.
void sci_init(uint32_t base, uint32_t baud);

// Moves every received character out of the FIFO into the ring, with its framing or parity
// flag (SCIFFFE / SCIFFPE) as a line-error entry in place of the octet; a FIFO overflow
// (RXFFOVF) becomes an overrun entry and is cleared; a latched receive error (RXERROR, e.g.
// a break) is cleared by a software reset of the SCI. Returns the characters moved.
unsigned sci_receive(uint32_t base, OctetRing* ring);

// Feeds the ring to the parser; returns true when at least one fix was accepted (the newest
// is parser->last_fix()).
bool sci_ring_to_parser(OctetRing* ring, NmeaParser* parser);

}  // namespace mpo_fw

#endif
