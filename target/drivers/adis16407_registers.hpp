// The ADIS16407 register map and burst word order, one cited entry per register.
// Citations:
//   DS-C   = ADIS16407 data sheet Rev C (ADI), p10: burst command 0x4200, burst order "as
//            in Table 8" starting SUPPLY_OUT, XGYRO_OUT, YGYRO_OUT; pipelined reads [V].
//   EZ     = ADI EngineerZone FAQ "ADIS16407 SPI communication" (ADI staff): PROD_ID at
//            0x56, value 0x4017 = 16407 [V-secondary, ADI's own forum].
//   HF6[S] = specs/hardware-facts.md 6, from two third-party ADIS16407 headers [S].
//   HF6[C] = specs/hardware-facts.md 6, inferred: GLOB_CMD at 0x42 (the burst command is a
//            read of GLOB_CMD, as 0x3E00 is on the ADIS16405), so the control block sits
//            4 bytes above the ADIS16405's (0x32..0x3E there) [C/U: not read from Table 8].
//   HF6-16405 = the ADIS16405's bit layout (Linux adis16400.c, ADI CSV), assumed for the
//            ADIS16407 [U for the ADIS16407].
// The driver and the host model (verification/peripherals/adis16407_model.*) share this
// table, so a wrong address here would not show in the host tests: check it against the
// data sheet's Table 8 before flying.
// No primary source for the control registers (GPIO_CTRL .. DIAG_STAT, GLOB_CMD) was found
// (issue 18: the project's search of ADI's documents reached the burst description and
// PROD_ID, never Table 8). So the firmware proves the map at boot instead: PROD_ID first,
// then every control register it writes (SMPL_PRD, SENS_AVG) read back, a mismatch raising
// its own telemetry fault bit (fault_imu_register_readback, bit 5) from the first frame.
#ifndef MPO_TARGET_DRIVERS_ADIS16407_REGISTERS_HPP
#define MPO_TARGET_DRIVERS_ADIS16407_REGISTERS_HPP

#include <stdint.h>

namespace mpo_fw {
namespace adis16407 {

// Addresses are the byte address of the register's low byte (even); A6:A0 of a frame.
const uint16_t kFlashCnt = 0x00u;   // HF6-16405 (FLASH_CNT 0x00 on both parts)
const uint16_t kSupplyOut = 0x02u;  // HF6[S]; first burst word per DS-C
const uint16_t kXGyroOut = 0x04u;   // HF6[S]; second burst word per DS-C
const uint16_t kYGyroOut = 0x06u;   // HF6[S]; third burst word per DS-C
const uint16_t kZGyroOut = 0x08u;   // HF6[S]
const uint16_t kXAcclOut = 0x0Au;   // HF6[S]
const uint16_t kYAcclOut = 0x0Cu;   // HF6[S]
const uint16_t kZAcclOut = 0x0Eu;   // HF6[S]
const uint16_t kXMagnOut = 0x10u;   // HF6[S]
const uint16_t kYMagnOut = 0x12u;   // HF6[S]
const uint16_t kZMagnOut = 0x14u;   // HF6[S]
const uint16_t kBaroOut = 0x16u;    // HF6[S]
const uint16_t kBaroOutL = 0x18u;   // HF6[S]
const uint16_t kTempOut = 0x1Au;    // HF6[S]
const uint16_t kAuxAdc = 0x1Cu;     // HF6 "probably 0x1C" [U]
const uint16_t kXGyroOff = 0x1Eu;   // HF6[S] (offsets XGYRO_OFF 0x1E .. ZACCL_OFF 0x28)
const uint16_t kZAcclOff = 0x28u;   // HF6[S]
const uint16_t kMagnHic = 0x2Au;    // HF6[S] (0x2A..0x2E)
const uint16_t kMagnSic = 0x30u;    // HF6[S] (0x30..0x34)
const uint16_t kGpioCtrl = 0x36u;   // HF6[C] (ADIS16405 0x32 + 4) [U]
const uint16_t kMscCtrl = 0x38u;    // HF6[C] (ADIS16405 0x34 + 4) [U]
const uint16_t kSmplPrd = 0x3Au;    // HF6[C] (ADIS16405 0x36 + 4) [U]
const uint16_t kSensAvg = 0x3Cu;    // HF6[C] (ADIS16405 0x38 + 4) [U]
const uint16_t kSlpCnt = 0x3Eu;     // HF6[C] (ADIS16405 0x3A + 4) [U]
const uint16_t kDiagStat = 0x40u;   // HF6[C] (ADIS16405 0x3C + 4) [U]
const uint16_t kGlobCmd = 0x42u;    // HF6[C], consistent with the burst command 0x4200 of DS-C
const uint16_t kLotId1 = 0x52u;     // HF6[S]
const uint16_t kLotId2 = 0x54u;     // HF6[S]
const uint16_t kProdId = 0x56u;     // EZ and HF6[S]
const uint16_t kSerialNum = 0x58u;  // HF6[S]

// PROD_ID holds the part number in binary: 16407 = 0x4017 (EZ).
const uint16_t kProdIdValue = 0x4017u;

// Frame layout (DS-C Figure 13): bit 15 R/W (1 = write), bits 14:8 A6:A0, bits 7:0 data.
// A write carries one byte, so a 16-bit write is two frames, low byte first (Linux adis.c,
// HF6 "Write protocol" [V]).
const uint16_t kFrameWrite = 0x8000u;
const uint16_t kAddressMask = 0x7Fu;

// Burst read: write 0x4200 (DS-C; not the ADIS16405's 0x3E00), then the output registers
// come out in Table 8 order. Entries 0..2 are stated in DS-C; the rest follow Table 8's
// address order as recorded in HF6 [C/U].
const uint16_t kBurstCommand = 0x4200u;
const uint16_t kBurstOrder[] = {
    kSupplyOut, kXGyroOut, kYGyroOut, kZGyroOut, kXAcclOut, kYAcclOut, kZAcclOut,
    kXMagnOut,  kYMagnOut, kZMagnOut, kBaroOut,  kBaroOutL, kTempOut,  kAuxAdc};
const unsigned kBurstLength = sizeof kBurstOrder / sizeof kBurstOrder[0];

// Output word flags (HF6 [V-family], ADIS16334/16367 data sheets): bit 15 ND = new data
// since the last read, bit 14 EA = an error/alarm flag of DIAG_STAT is set. Gyro, accel
// and mag data are 14-bit two's complement in bits 13:0 (HF6 [S]; [V] for the ADIS16405).
const uint16_t kFlagNewData = 0x8000u;
const uint16_t kFlagErrorAlarm = 0x4000u;
const uint16_t kData14Mask = 0x3FFFu;
const uint16_t kData12Mask = 0x0FFFu;

// SMPL_PRD (HF6-16405 [V for 16405]): bits 6:0 NS, bit 7 TB; fs = 1638.404 Hz / (NS + 1)
// with TB = 0. NS >= 0x0A or TB = 1 drops the SPI limit to 300 kHz.
const uint16_t kSmplPrdNsMask = 0x007Fu;
const uint16_t kSmplPrdTimeBase = 0x0080u;
const uint16_t kSmplPrdSlowNs = 0x000Au;

// SENS_AVG (HF6 [S]): bits 10:8 gyro range, 0x04 = +-300 deg/s (0.05 deg/s per LSB);
// bits 2:0 M, the Bartlett window filter has N = 2^M taps (HF6-16405 [U for 16407]).
const uint16_t kSensAvgRangeShift = 8u;
const uint16_t kSensAvgRangeMask = 0x0700u;
const uint16_t kSensAvgRange300 = 0x0004u;
const uint16_t kSensAvgTapsMask = 0x0007u;

// Timing. Start-up 210 ms (DS-C features [V]). Stall time between frames: the ADIS16407
// Table 2 was not retrieved; the ADIS16405's 9 us (fast) / 75 us (NS >= 0x0A) are
// recalled, not read [U]; Linux waits 50 us [V]. 100 us covers all of them.
const uint32_t kStartupUs = 210000u;
const uint32_t kStallUs = 100u;

}  // namespace adis16407
}  // namespace mpo_fw

#endif
