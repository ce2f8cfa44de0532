// Trap mode (issue 3, "in trap mode nothing overflows"): generated/ built a second time
// with MPO_FIXED_TRAP, where every overflow calls mpo_fixed_trap() instead of counting
// (designed saturations, the clamps into proven or declared ranges, still only count). Every configuration runs init and each step of its 60 s simulated
// log (and the *_broad ones a 60 s BROAD trial slice) without an overflow; inputs far
// beyond the declared ranges are saturated into them, not overflowed; and a trap does fire
// in this build on the runtime's own overflow.
#include <gtest/gtest.h>

#ifndef MPO_FIXED_TRAP
#error "this test must be compiled with -DMPO_FIXED_TRAP, like the generated library it links"
#endif

#include <cmath>
#include <cstdint>
#include <iostream>
#include <sstream>
#include <string>

#include "backtoback/generated_steps.hpp"
#include "common/mpo_fixed.hpp"  // the runtime copy the generated code uses
#include "../tests/test_logs.hpp"
#include "model/broad/broad_trial.hpp"
#include "model/config/config.hpp"

namespace {

// What the handler records: how many traps, and where the first one fired.
struct TrapRecord {
  long count = 0;
  std::string first;  // configuration, log and sample of the first trap
};
TrapRecord g_traps;
std::string g_where;  // set by the test before every call into generated code

}  // namespace

void mpo_fixed_trap() {
  if (g_traps.count++ == 0) g_traps.first = g_where;
}

using namespace mpo;
using namespace mpo::gentest;
using namespace mpo::verify;

namespace {

EstimatorConfig configuration(const std::string& name) {
  return load_config(std::string(MPO_SOURCE_DIR) + "/codegen/configs/" + name + ".toml");
}

// What one run in trap mode found.
struct TrapTally {
  long overflows = 0;
  std::string first;  // where the first overflow trapped
};

// Init and every step of `log`.
TrapTally traps_over(const GeneratedStep& generated, const QuantizedLog& log) {
  g_traps = TrapRecord{};
  TrapTally t;
  g_where = generated.name + " on " + log.name + ", init";
  generated.init(log.inputs.front());
  t.overflows = g_traps.count;
  for (size_t k = 0; k < log.inputs.size(); ++k) {
    g_where = generated.name + " on " + log.name + ", sample " + std::to_string(k);
    const long before = g_traps.count;
    generated.step(log.inputs[k]);
    const long fired = g_traps.count - before;
    if (fired > 0 && t.overflows == 0) t.first = g_where;
    t.overflows += fired;
  }
  if (t.overflows > 0 && t.first.empty()) t.first = g_traps.first;
  return t;
}

void expect_no_overflow(const GeneratedStep& generated, const EstimatorConfig& c, const QuantizedLog& log) {
  (void)c;
  const TrapTally t = traps_over(generated, log);
  EXPECT_EQ(t.overflows, 0) << "first overflow trap: " << t.first;
  std::cout << generated.name << " on " << log.name << ": " << log.inputs.size() << " steps, " << t.overflows
            << " overflow traps\n";
}

}  // namespace

TEST(TrapMode, NoConfigurationOverflowsOnItsA60sLog) {
  const std::vector<GeneratedStep> steps = generated_steps();
  ASSERT_FALSE(steps.empty());
  for (const GeneratedStep& generated : steps) {
    const EstimatorConfig c = configuration(generated.name);
    expect_no_overflow(generated, c, simulated_log(c));
  }
}

TEST(TrapMode, NoBroadConfigurationOverflowsOnA60sTrialSlice) {
  const std::string path = broad_trial_path();
  MPO_REQUIRE_BROAD_TRIAL(path);
  const Log trial = read_broad_trial(path);
  int checked = 0;
  for (const GeneratedStep& generated : generated_steps()) {
    if (!is_broad(generated.name)) continue;
    const EstimatorConfig c = configuration(generated.name);
    expect_no_overflow(generated, c, broad_slice(trial, c));
    ++checked;
  }
  EXPECT_GT(checked, 0);
}

// Full-scale counts on every axis, far outside the declared sensor ranges the formats were
// chosen for: the step saturates them into those ranges first (counted, as designed
// saturations count), so nothing overflows and the range proofs the emitted code rests on
// still hold. Unexpected-overflow counter 0, the saturation sum above 0 at that sample.
TEST(TrapMode, InputsBeyondTheDeclaredRangesAreSaturatedNotOverflowed) {
  for (const GeneratedStep& generated : generated_steps()) {
    QuantizedLog log = simulated_log(configuration(generated.name));
    log.inputs.resize(2);
    for (int i = 0; i < 3; ++i) {
      log.inputs[1].gyro[i] = INT16_MAX;
      log.inputs[1].accel[i] = INT16_MAX;
      log.inputs[1].mag[i] = INT16_MIN;
    }
    log.name = "a full-scale sample";
    const TrapTally t = traps_over(generated, log);
    EXPECT_EQ(t.overflows, 0) << generated.name << ", first at " << t.first;
    generated.init(log.inputs[0]);
    generated.step(log.inputs[0]);
    const std::vector<int32_t> quiet = generated.step(log.inputs[0]);
    const std::vector<int32_t> loud = generated.step(log.inputs[1]);
    EXPECT_GT(loud.back(), quiet.back()) << generated.name << ": the input saturations are counted";
  }
}

// That a trap does fire in this build: the runtime's own sum of two words past INT32_MAX.
TEST(TrapMode, AnOverflowTraps) {
  g_traps = TrapRecord{};
  g_where = "mpo_fixed::add";
  uint16_t counter = 0;
  EXPECT_EQ(mpo_fixed::add(mpo_fixed::kMax, 1, &counter), mpo_fixed::kMax);
  EXPECT_EQ(g_traps.count, 1);
  EXPECT_EQ(g_traps.first, "mpo_fixed::add");
}
