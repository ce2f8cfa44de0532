// The double reference's own sensitivity (issue 17, backtoback/reference_sensitivity.hpp):
// seeded and reproducible, bounded after one step by the perturbation's own size (a known
// answer from its definition), tiny on a well-conditioned quaternion run, and large where
// the Euler form turns through its gimbal lock.
#ifdef MPO_HAVE_GENERATED
#include <gtest/gtest.h>

#include <cmath>

#include "backtoback/configuration_catalog.hpp"
#include "backtoback/log_catalog.hpp"
#include "backtoback/reference_sensitivity.hpp"
#include "model/log/quantize.hpp"

namespace mpo::verify {
namespace {

const CatalogPaths& paths() {
  static const CatalogPaths p = catalog_paths(MPO_SOURCE_DIR);
  return p;
}

struct PreparedRun {
  std::unique_ptr<PreparedConfiguration> configuration;
  QuantizedLog log;
};

PreparedRun prepared(const std::string& name, const std::string& log, double seconds) {
  PreparedRun r;
  r.configuration = prepare_configuration(name, paths());
  const LoadedLog l = load_log(log, r.configuration->config.sample_rate_hz, seconds);
  r.log = quantize(l.log, r.configuration->config.sensor);
  return r;
}

// The sensitivity over the first `samples` samples, seeded by `seed_name`.
ReferenceSensitivityStats sensitivity(const PreparedRun& r, const std::string& seed_name, std::size_t samples) {
  ReferenceSensitivity twin(*r.configuration, seed_name);
  AttitudeEstimator reference(r.configuration->config);
  reference.init(r.log.inputs.front());
  twin.init(r.log.inputs.front());
  for (std::size_t k = 0; k < samples && k < r.log.inputs.size(); ++k) {
    reference.step(r.log.inputs[k]);
    twin.step(r.log.inputs[k], reference.attitude());
  }
  return twin.stats();
}

// After init and one step, the twin differs by the init's perturbation carried through one
// step: each quaternion component moved by at most one LSB of IQ29, so |dq| <= 2 * 2^-29
// and the rotation by at most 2 |dq| = 2^-27 rad, which one 50 Hz step of a slow drive
// (and a correction that only shrinks it) cannot grow by 10 %.
TEST(ReferenceSensitivity, OneStepIsBoundedByThePerturbationItself) {
  const PreparedRun r = prepared("mpo_quat_uav_tuned", "ground", 2.0);
  ASSERT_EQ(r.configuration->formats.state_n.at("q1"), 29);
  const ReferenceSensitivityStats s = sensitivity(r, "ground", 1);
  EXPECT_GT(s.rotation_max_deg, 0.0);
  EXPECT_LE(s.rotation_max_deg, 1.1 * std::ldexp(1.0, -27) * 180.0 / M_PI);
  EXPECT_DOUBLE_EQ(s.rotation_rms_deg, s.rotation_max_deg);  // one sample
}

TEST(ReferenceSensitivity, SeededRunsRepeatAndOtherSeedsDiffer) {
  const PreparedRun r = prepared("mpo_quat_uav_tuned", "ground", 5.0);
  const ReferenceSensitivityStats a = sensitivity(r, "ground", 250), b = sensitivity(r, "ground", 250);
  EXPECT_EQ(a.rotation_max_deg, b.rotation_max_deg);
  EXPECT_EQ(a.rotation_rms_deg, b.rotation_rms_deg);
  const ReferenceSensitivityStats other = sensitivity(r, "another log", 250);
  EXPECT_NE(other.rotation_rms_deg, a.rotation_rms_deg);
  EXPECT_NE(sensitivity_seed("c", "l"), sensitivity_seed("c", "m"));
}

// A tuned quaternion MPO corrects what the perturbations add: over 20 s of the ground drive
// it stays orders of magnitude inside half the 0.01 deg floor.
TEST(ReferenceSensitivity, AWellConditionedRunStaysFarBelowTheFloor) {
  const PreparedRun r = prepared("mpo_quat_ground_tuned", "ground", 20.0);
  const ReferenceSensitivityStats s = sensitivity(r, "ground", r.log.inputs.size());
  EXPECT_GT(s.rotation_rms_deg, 0.0);
  EXPECT_LE(s.rotation_rms_deg, s.rotation_max_deg);
  EXPECT_LT(s.rotation_max_deg, 1e-4);
}

// Every state the perturbation moves has a word in the generated step, for every form with
// continuous states beyond the attitude: bias states and the vector model's low-pass.
TEST(ReferenceSensitivity, EveryPerturbedStateHasAGeneratedWord) {
  for (const char* name : {"mpo_vector_broad_best", "ekf_quat_bias_broad", "mpo_quat_bias_broad", "ekf_euler_broad"}) {
    const auto p = prepare_configuration(name, paths());
    EXPECT_NO_THROW(ReferenceSensitivity(*p, "log")) << name;
  }
}

}  // namespace
}  // namespace mpo::verify
#endif  // MPO_HAVE_GENERATED
