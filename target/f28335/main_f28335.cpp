// The firmware's start-up on the F28335 (issue 5). UNTESTED HERE: TI's cl2000 is not
// installable on this project's machines; verification/cross/scripts/firmware_cross.sh
// compiles this file for the avr-g++ and arm-none-eabi-g++ proxies, and the host runs the
// same loop against simulated peripherals (verification/peripherals/).
//
// The configuration flown is chosen at build time: -DMPO_CONFIG=<name>
// -DMPO_CONFIG_HEADER='"<name>/<name>.hpp"' with generated/ on the include path. The loop
// is polled on CPU Timer 0's flag (no interrupt needed at 50 Hz: the wait loop also moves
// the SCI FIFOs), so the PIE vector table is left as the boot ROM set it.
#include MPO_CONFIG_HEADER

#include "target/f28335/board.hpp"
#include "target/loop/firmware_loop.hpp"
#include "target/loop/generated_estimator.hpp"
#include "target/registers/f28335_sci.hpp"

MPO_FIRMWARE_ESTIMATOR(FlownEstimator, MPO_CONFIG)

namespace {

const mpo_fw::LoopConfig kConfig = {
    mpo_fw::sci::kSciaBase, 4800u,    // the Garmin GPS 35's default (hardware-facts 7)
    mpo_fw::sci::kScibBase, 115200u,  // telemetry: a 36-octet frame in 3.1 ms
    &mpo_fw::board_adis_chip_select,
    25u,                              // 0.5 s of prediction on the held gyro before fault_imu_lost
    100u};                            // poll the FIFOs every 100 us while waiting

mpo_fw::FirmwareLoop<FlownEstimator> g_loop(kConfig);  // static storage: no heap, no guard

}  // namespace

int main() {
  mpo_fw::board_init();
  g_loop.boot();
  for (;;) g_loop.period();
}
