// A configuration tied to the board (issue 18): the firmware built for a configuration whose
// sample rate is not the loop's, or whose sensor scales or full scales are not the ADIS16407
// driver's, does not compile. The generated header exports what it was generated for
// (codegen/generate/generator.cpp: sample_rate_millihz, *_lsb_micro_*, *_full_scale_counts);
// each check is a C++03 static assertion (an array of size -1 when it fails) whose name
// says which value differs, e.g. "mpo_vector_broad_best_sample_rate_is_not_the_loop_rate".
// `mpo firmware-run` refuses the same mismatches with both values in its message
// (verification/peripherals/firmware_dispatch.cpp).
#ifndef MPO_TARGET_LOOP_BOARD_CHECK_HPP
#define MPO_TARGET_LOOP_BOARD_CHECK_HPP

#include "target/drivers/adis16407.hpp"
#include "target/loop/firmware_loop.hpp"

#define MPO_BOARD_ASSERT(NS, what, holds) typedef char NS##_##what[(holds) ? 1 : -1];

// The full scale in counts as the configuration loader computes it (model/config/config.cpp:
// round(range / LSB)), in thousandths so that it stays within 32 bits (the driver's LSBs are
// whole thousandths of their units).
#define MPO_BOARD_LSB_MILLI(lsb_micro) ((lsb_micro) / 1000UL)
#define MPO_BOARD_FULL_SCALE(range, lsb_micro) \
  static_cast<int32_t>(((range) * 1000UL + MPO_BOARD_LSB_MILLI(lsb_micro) / 2UL) / MPO_BOARD_LSB_MILLI(lsb_micro))

#define MPO_CHECK_BOARD(NS)                                                                                          \
  MPO_BOARD_ASSERT(NS, sample_rate_is_not_the_loop_rate, NS::sample_rate_millihz == mpo_fw::kLoopRateHz * 1000UL)    \
  MPO_BOARD_ASSERT(NS, gyro_lsb_is_not_the_adis16407_drivers, NS::gyro_lsb_micro_dps == mpo_fw::kAdisGyroLsbMicroDps) \
  MPO_BOARD_ASSERT(NS, accel_lsb_is_not_the_adis16407_drivers,                                                      \
                   NS::accel_lsb_micro_mg == mpo_fw::kAdisAccelLsbMicroMg)                                          \
  MPO_BOARD_ASSERT(NS, mag_lsb_is_not_the_adis16407_drivers,                                                        \
                   NS::mag_lsb_micro_mgauss == mpo_fw::kAdisMagLsbMicroMgauss)                                      \
  MPO_BOARD_ASSERT(NS, gyro_full_scale_is_not_the_adis16407_drivers,                                                \
                   NS::gyro_full_scale_counts ==                                                                    \
                       MPO_BOARD_FULL_SCALE(mpo_fw::kAdisGyroRangeDps, mpo_fw::kAdisGyroLsbMicroDps))               \
  MPO_BOARD_ASSERT(NS, accel_full_scale_is_not_the_adis16407_drivers,                                               \
                   NS::accel_full_scale_counts ==                                                                   \
                       MPO_BOARD_FULL_SCALE(mpo_fw::kAdisAccelRangeMg, mpo_fw::kAdisAccelLsbMicroMg))               \
  MPO_BOARD_ASSERT(NS, mag_full_scale_is_not_the_adis16407_drivers,                                                 \
                   NS::mag_full_scale_counts ==                                                                     \
                       MPO_BOARD_FULL_SCALE(mpo_fw::kAdisMagRangeMgauss, mpo_fw::kAdisMagLsbMicroMgauss))

#endif
