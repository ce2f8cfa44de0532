// The [magnetometer] calibration in the step graph (codegen/step/step_inputs.cpp): the
// graph's body field, evaluated in double, equals the reference's body_inputs. (That an
// uncalibrated configuration's graph is unchanged shows in generated/: regenerating it
// changes only the generator's hash.)
#include <gtest/gtest.h>

#include "codegen/ir/evaluate_double.hpp"
#include "codegen/step/step_inputs.hpp"
#include "model/config/config.hpp"
#include "model/measurements/body_inputs.hpp"
#include "model/rotations/rotations.hpp"

using namespace mpo;
using namespace mpo::ir;

namespace {

EstimatorConfig calibrated() {
  EstimatorConfig c = load_preset("ground");
  c.mounting = dcm_from_euler(Euler{0.1, -0.2, 1.3});
  c.magnetometer.offset = Vec3(12.0, -7.0, 20.0);
  c.magnetometer.soft_iron << 1.10, 0.06, -0.03, 0.06, 0.92, 0.04, -0.03, 0.04, 1.02;
  return c;
}

}  // namespace

TEST(MagCalibrationGraph, EqualsTheReferenceBodyField) {
  const EstimatorConfig c = calibrated();
  Graph g;
  const StepInputs in = make_step_inputs(g, c);
  for (int i = 0; i < 3; ++i) g.output("mag" + std::to_string(i), in.mag(i, 0));
  SensorCounts counts;
  const int16_t samples[][3] = {{400, -200, 900}, {-1200, 700, 30}, {0, 0, 0}, {4999, -5000, 2500}};
  for (const auto& s : samples) {
    for (int i = 0; i < 3; ++i) counts.mag[i] = s[i];
    const DoubleResult r = evaluate_double(g, step_input_values(counts), {});
    const Vec3 want = body_inputs(counts, c).mag;  // mounting * S * (counts * lsb - b)
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(r.outputs.at("mag" + std::to_string(i)), want(i), 1e-10) << i;
  }
}
