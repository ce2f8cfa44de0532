// A small verify run built by hand for the report's tests: 2 configurations (one tuned with
// the floors, one paper preset), 2 logs (a synthetic test and a BROAD trial), 4 runs, with
// one bit-exact mismatch (ekf_euler_test on uav) and one quantization floor exceeded
// (mpo_quat_test_tuned on the BROAD trial): exactly two failing checks; and one warning
// (saturations of the paper preset on the BROAD trial).
#pragma once

#include <filesystem>
#include <string>

#include "backtoback/verify_result.hpp"
#include "testing/temp_dir.hpp"

namespace mpo::report::test {

verify::VerifyRun make_fixture();

using ::mpo::testing::read_text;
using ::mpo::testing::TempDir;

}  // namespace mpo::report::test
