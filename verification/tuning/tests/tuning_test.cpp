// `mpo tune`'s parts (issue 6): the Halton starts and the unit-box coordinates against
// hand-computed values, the folds, the written configuration read back by the loader,
// and the search itself improving a deliberately bad tuning on a BROAD recording.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>

#include "model/broad/broad_trial.hpp"
#include "tuning/cross_validation.hpp"
#include "tuning/ipopt_tuner.hpp"
#include "tuning/tuned_config_file.hpp"

using namespace mpo;
using namespace mpo::tuning;

namespace {

std::string write_vector_config(const std::string& name) {
  const std::string path = ::testing::TempDir() + "/" + name + ".toml";
  std::ofstream f(path);
  f << "base = \"broad_tuned\"\nname = \"" << name << "\"\n[estimator]\nkind = \"mpo\"\nform = \"quat\"\n"
    << "model = \"vector\"\n[vector]\nNp = 4\n[vector.tilt]\nR = 1e-6\n[vector.heading]\nR = 4e-5\n";
  return path;
}

}  // namespace

// Radical inverses: base 2 gives 1/2, 1/4, 3/4; base 3 gives 1/3, 2/3, 1/9.
TEST(Tuning, HaltonPointsAreRadicalInverses) {
  const std::vector<double> expected[] = {{0.5, 1.0 / 3}, {0.25, 2.0 / 3}, {0.75, 1.0 / 9}};
  for (int i = 1; i <= 3; ++i) {
    const std::vector<double> u = halton_point(i, 2);
    EXPECT_DOUBLE_EQ(u[0], expected[i - 1][0]);
    EXPECT_DOUBLE_EQ(u[1], expected[i - 1][1]);
  }
}

TEST(Tuning, LogScaleCoordinatesSpanTheDecades) {
  TunableParameter p;
  p.lo = 1e-8;
  p.hi = 1e-2;
  p.log_scale = true;
  EXPECT_DOUBLE_EQ(p.value_at(0.0), 1e-8);
  EXPECT_NEAR(p.value_at(0.5), 1e-5, 1e-18);
  EXPECT_NEAR(p.coordinate_of(1e-4), 4.0 / 6.0, 1e-12);
  EXPECT_EQ(p.coordinate_of(1.0), 1.0);  // clamped into the box
}

TEST(Tuning, EveryLogIsValidatedOnceAndNeverTunedOnThere) {
  const std::vector<Fold> folds = make_folds(9, 3);
  std::multiset<size_t> validated;
  for (const Fold& f : folds) {
    EXPECT_EQ(f.validate.size(), 3u);
    EXPECT_EQ(f.tune.size(), 6u);
    for (size_t v : f.validate) {
      validated.insert(v);
      for (size_t t : f.tune) EXPECT_NE(v, t);
    }
  }
  for (size_t i = 0; i < 9; ++i) EXPECT_EQ(validated.count(i), 1u);
  EXPECT_THROW(make_folds(2, 3), std::invalid_argument);
}

TEST(Tuning, WrittenConfigurationLoadsWithTheTunedValues) {
  const std::string source = write_vector_config("tune_source");
  const EstimatorConfig config = load_config(source);
  const std::vector<TunableParameter> params =
      select_parameters(config, {"vector.heading.R", "vector.rest_gyro_dps", "vector.accel_tau_s"});
  const std::vector<double> values{3.25e-7, 1.5, 4.75};
  const std::string out = ::testing::TempDir() + "/tuned.toml";
  write_tuned_config(out, tuned_config_text(source, "tuned_x", params, values, "# test\n"));
  const EstimatorConfig tuned = load_config(out);
  EXPECT_EQ(tuned.name, "tuned_x");
  EXPECT_EQ(tuned.model, ObservationModel::vector);
  EXPECT_DOUBLE_EQ(tuned.vector.heading.R, 3.25e-7);
  EXPECT_DOUBLE_EQ(tuned.vector.rest_gyro, 1.5 * kDegToRad);
  EXPECT_DOUBLE_EQ(tuned.vector.accel_tau, 4.75);
  EXPECT_DOUBLE_EQ(tuned.vector.tilt.R, 1e-6);        // kept from the source
  EXPECT_DOUBLE_EQ(tuned.sample_rate_hz, config.sample_rate_hz);  // from the base
  EXPECT_FALSE(std::filesystem::exists(out + ".check.toml"));
}

TEST(Tuning, UnknownParameterIsNamed) {
  const EstimatorConfig config = load_config(write_vector_config("tune_unknown"));
  try {
    select_parameters(config, {"vector.tilt.Q"});
    FAIL() << "accepted an unknown key";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("vector.tilt.Q"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("vector.tilt.R"), std::string::npos);  // lists the known ones
  }
}

// The paper's MPO with bias states tunes their weight, mpo.Q_bias, written back where the
// loader reads it; without bias states the key is not offered.
TEST(Tuning, PaperMpoWithBiasStatesTunesTheBiasWeight) {
  const std::string source = std::string(MPO_SOURCE_DIR) + "/codegen/configs/mpo_quat_bias_broad.toml";
  const EstimatorConfig config = load_config(source);
  ASSERT_TRUE(config.mpo.bias);
  const std::vector<TunableParameter> params = select_parameters(config, {"mpo.Q_bias", "mpo.quat.R"});
  const std::string out = ::testing::TempDir() + "/tuned_bias.toml";
  write_tuned_config(out, tuned_config_text(source, "tuned_bias", params, {2.5e-6, 4e-5}, "# test\n"));
  const EstimatorConfig tuned = load_config(out);
  EXPECT_TRUE(tuned.mpo.bias);
  EXPECT_DOUBLE_EQ(tuned.mpo.Q_bias, 2.5e-6);
  EXPECT_DOUBLE_EQ(tuned.mpo.R_quat[3], 4e-5);
  EstimatorConfig plain = config;
  plain.mpo.bias = false;
  EXPECT_THROW(select_parameters(plain, {"mpo.Q_bias"}), std::invalid_argument);
}

// From a tuning that trusts every noisy sample (R = 1e-11, correction time constants of
// about 3 ms), Ipopt must find a clearly better
// one on a BROAD trial; its reported value is the objective of the returned config.
TEST(Tuning, IpoptImprovesABadTuningOnBroad) {
  const std::string trial = std::string(MPO_BROAD_DIR) + "/05_undisturbed_slow_rotation_with_breaks_B.hdf5";
  if (!std::filesystem::exists(trial)) {
    if (std::getenv("CI")) FAIL() << "BROAD trial missing under CI: " << trial;
    GTEST_SKIP() << "BROAD data not present";
  }
  const Log log = read_broad_trial(trial);
  EstimatorConfig config = load_config(write_vector_config("tune_bad"));
  config.vector.heading.R = 1e-11;
  config.vector.tilt.R = 1e-11;
  const TuningObjective objective({log}, config, Metric::total, 1);
  const std::vector<TunableParameter> params = select_parameters(config, {"vector.heading.R", "vector.tilt.R"});
  TunerOptions options;
  options.starts = 1;
  options.max_iterations = 6;
  const TuningResult r = tune(config, params, objective, options);
  EXPECT_LT(r.value, 0.7 * r.initial_value) << r.initial_value << " -> " << r.value;
  EXPECT_DOUBLE_EQ(r.value, objective.value(r.config));
  EXPECT_GT(r.config.vector.heading.R, 1e-11);
}

// The generated step's scores (its bit-true model) and the double reference's are two
// implementations of one estimator: on a BROAD trial they agree within the 0.01 deg the
// fixed point is held to, and they are not the same numbers (the fixed point was run).
TEST(Tuning, GeneratedStepScoresTrackTheReference) {
  const std::string trial = std::string(MPO_BROAD_DIR) + "/05_undisturbed_slow_rotation_with_breaks_B.hdf5";
  if (!std::filesystem::exists(trial)) {
    if (std::getenv("CI")) FAIL() << "BROAD trial missing under CI: " << trial;
    GTEST_SKIP() << "BROAD data not present";
  }
  const Log log = read_broad_trial(trial);
  const EstimatorConfig config = load_config(write_vector_config("tune_generated"));
  const TuningObjective reference({log}, config, Metric::total, 1);
  TuningObjective generated({log}, config, Metric::total, 1);
  generated.score_generated_step(MPO_MATHFN_DATA_DIR);
  EXPECT_EQ(generated.subject(), Subject::generated);
  const LogScore r = reference.scores(config).at(0), g = generated.scores(config).at(0);
  EXPECT_NEAR(g.total, r.total, 0.01);
  EXPECT_NEAR(g.heading, r.heading, 0.01);
  EXPECT_NEAR(g.inclination, r.inclination, 0.01);
  EXPECT_NE(g.total, r.total);
  EXPECT_EQ(parse_subject("generated"), Subject::generated);
  EXPECT_THROW(parse_subject("fixed"), std::invalid_argument);
}
