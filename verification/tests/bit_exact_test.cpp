// Back to back: the generated code built for the host against the bit-true model, on the
// same integer inputs, init and then every step: every state word, counter and output at
// every sample (issue 3), on a 60 s simulated log for every configuration and on a 60 s
// slice of a BROAD trial for the *_broad ones. The first mismatch names configuration,
// sample, signal, both words and both values (bit_exact_compare.hpp).
#include <gtest/gtest.h>

#ifdef MPO_HAVE_GENERATED

#include <functional>
#include <iostream>

#include "backtoback/bit_exact_compare.hpp"
#include "codegen/config/generator_config.hpp"
#include "codegen/mathfn/math_data.hpp"
#include "codegen/mathfn/quantize.hpp"
#include "model/broad/broad_trial.hpp"
#include "test_logs.hpp"

using namespace mpo;
using namespace mpo::gentest;
using namespace mpo::verify;

namespace {

EstimatorConfig configuration(const std::string& name) {
  return codegen::load_generator_config(std::string(MPO_SOURCE_DIR) + "/codegen/configs/" + name + ".toml");
}

// Every generated configuration `select` accepts, on the log `log_for` gives it.
void expect_bit_exact(bool (*select)(const std::string&), const std::function<QuantizedLog(const EstimatorConfig&)>& log_for) {
  const auto coefficients = mathfn::quantize(mathfn::load_math_function_data(MPO_MATHFN_DATA_DIR));
  const mpo_step::math_tables tables{coefficients.sin.table(), coefficients.cos.table(), coefficients.atan.table()};
  const std::vector<GeneratedStep> steps = generated_steps();
  ASSERT_FALSE(steps.empty());
  int checked = 0;
  for (const GeneratedStep& generated : steps) {
    if (!select(generated.name)) continue;
    SCOPED_TRACE(generated.name);
    const EstimatorConfig c = configuration(generated.name);
    const ir::StepGraph s = ir::build_step_graph(c);
    const ir::StepFormats formats = ir::choose_step_formats(s, codegen::fixed_point_options(c));
    const QuantizedLog log = log_for(c);
    const BitExactRun run = compare_with_bit_true(generated, s, formats, tables, log);
    EXPECT_FALSE(run.first.found) << generated.name << " on " << log.name << ": " << run.first.message;
    std::cout << generated.name << " on " << log.name << ": bit-exact over init and " << run.steps << " steps; counters total "
              << run.saturations << (run.counters.empty() ? "" : " (" + run.counters + ")") << "\n";
    ++checked;
  }
  EXPECT_GT(checked, 0) << "no generated configuration was selected";
}

bool any(const std::string&) { return true; }

}  // namespace

TEST(BitExact, GeneratedCodeEqualsTheBitTrueModelOnA60sLog) { expect_bit_exact(any, simulated_log); }

TEST(BitExact, BroadConfigurationsEqualTheBitTrueModelOnA60sTrialSlice) {
  const std::string path = broad_trial_path();
  MPO_REQUIRE_BROAD_TRIAL(path);
  const Log trial = read_broad_trial(path);
  expect_bit_exact(is_broad, [&](const EstimatorConfig& c) { return broad_slice(trial, c); });
}

#else
TEST(BitExact, GeneratedCodeEqualsTheBitTrueModelOnA60sLog) { GTEST_SKIP() << "generated/ holds no configuration"; }
#endif
