// The back-to-back engine of `mpo verify` (issues 4, 17): that it finds and names a mismatch,
// that its statistics are what their definitions give on known inputs, and that it refuses
// configurations and logs it cannot run with messages that say why.
#ifdef MPO_HAVE_GENERATED
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <unistd.h>

#include "backtoback/back_to_back.hpp"
#include "backtoback/configuration_catalog.hpp"
#include "backtoback/log_catalog.hpp"
#include "backtoback/reference_sensitivity.hpp"
#include "backtoback/run_statistics.hpp"
#include "codegen/mathfn/math_data.hpp"
#include "codegen/mathfn/quantize.hpp"
#include "model/log/quantize.hpp"
#include "model/rotations/rotations.hpp"

namespace mpo::verify {
namespace {

const CatalogPaths& paths() {
  static const CatalogPaths p = catalog_paths(MPO_SOURCE_DIR);
  return p;
}

struct Fixture {
  std::unique_ptr<PreparedConfiguration> configuration;
  mathfn::QuantizedCoefficients coefficients;
  mpo_step::math_tables tables;
  LoadedLog log;
  QuantizedLog quantized;
  GeneratedStep generated;
};

std::unique_ptr<Fixture> fixture(const std::string& name, double seconds) {
  auto f = std::make_unique<Fixture>();
  f->configuration = prepare_configuration(name, paths());
  f->coefficients = mathfn::quantize(mathfn::load_math_function_data(paths().mathfn_dir));
  f->tables = {f->coefficients.sin.table(), f->coefficients.cos.table(), f->coefficients.atan.table()};
  f->log = load_log("ground", f->configuration->config.sample_rate_hz, seconds);
  f->quantized = quantize(f->log.log, f->configuration->config.sensor);
  for (const GeneratedStep& g : generated_steps())
    if (g.name == name) f->generated = g;
  return f;
}

RunResult run(const Fixture& f) {
  RunInputs in;
  in.log = &f.log.log;
  in.quantized = &f.quantized;
  in.log_kind = f.log.info.kind;
  in.tables = &f.tables;
  return run_back_to_back(*f.configuration, f.generated, in);
}

TEST(BackToBack, TheGeneratedCodeEqualsTheBitTrueModelAndStaysNearTheReference) {
  const auto f = fixture("mpo_quat_uav_tuned", 20.0);
  const RunResult r = run(*f);
  EXPECT_TRUE(r.bit_exact) << r.mismatch_message;
  EXPECT_EQ(r.samples, f->quantized.inputs.size());
  for (int a = 0; a < 3; ++a) {
    EXPECT_GT(r.angle[a].max_abs_deg, 0.0);  // fixed point is not double: the difference exists
    EXPECT_LT(r.angle[a].max_abs_deg, 0.01);
    EXPECT_LE(r.angle[a].rms_deg, r.angle[a].max_abs_deg);
  }
  EXPECT_EQ(r.saturations, 0u);
  EXPECT_TRUE(r.finite);
  ASSERT_TRUE(r.paper_fixed.has_value());  // the simulator's log has truth
  EXPECT_FALSE(r.signals.empty());
  EXPECT_GT(r.spectral_radius_max, 0.0);
  EXPECT_LE(r.spectral_radius_min, r.spectral_radius_median);
  EXPECT_LE(r.spectral_radius_median, r.spectral_radius_max);
}

// A calibrated configuration end to end (issue 6): mpo_quat_ground_tuned_calibrated is
// mpo_quat_ground_tuned with the ellipsoid fit of the simulator's ground_tumble (README.md,
// "Magnetometer calibration"). On the ground drive, whose car has that iron (h = [6 -4 9] uT,
// S off identity by up to 4 %, model/simulator/README.md), its generated code equals its
// bit-true model, stays within the floors of the double reference, and its heading error
// against truth is well below the uncalibrated configuration's: the generated constants
// apply the calibration.
TEST(BackToBack, ACalibratedConfigurationCorrectsTheIronInTheGeneratedCode) {
  const auto calibrated = fixture("mpo_quat_ground_tuned_calibrated", 1200.0);
  const auto plain = fixture("mpo_quat_ground_tuned", 1200.0);
  ASSERT_FALSE(calibrated->configuration->config.magnetometer.is_identity());
  ASSERT_TRUE(plain->configuration->config.magnetometer.is_identity());
  const RunResult c = run(*calibrated), p = run(*plain);
  EXPECT_TRUE(c.bit_exact) << c.mismatch_message;
  for (int a = 0; a < 3; ++a) EXPECT_LT(c.angle[a].max_abs_deg, 0.01);
  EXPECT_EQ(c.saturations, 0u);
  ASSERT_TRUE(c.paper_fixed.has_value() && p.paper_fixed.has_value());
  EXPECT_LT(c.paper_fixed->heading.rms_deg, 0.6 * p.paper_fixed->heading.rms_deg)
      << c.paper_fixed->heading.rms_deg << " against " << p.paper_fixed->heading.rms_deg;
  // Roll and pitch do not read the magnetometer (the paper's measurement, eq. 14-15).
  EXPECT_NEAR(c.paper_fixed->roll.rms_deg, p.paper_fixed->roll.rms_deg, 0.01);
}

// A generated step whose state reads back one word off from sample 100 on: the engine must
// report exactly that sample, that state, and both words.
TEST(BackToBack, TheFirstMismatchNamesConfigurationLogSampleSignalAndBothWords) {
  auto f = fixture("ekf_quat_uav_tuned", 4.0);
  const GeneratedStep honest = f->generated;
  auto steps = std::make_shared<long>(0);
  f->generated.init = [honest, steps](const SensorCounts& c) { *steps = 0, honest.init(c); };
  f->generated.step = [honest, steps](const SensorCounts& c) { return ++*steps, honest.step(c); };
  f->generated.state_words = [honest, steps] {
    std::vector<int32_t> w = honest.state_words();
    if (*steps > 100) w[1] += 1;  // after the step of sample index 100
    return w;
  };
  const RunResult r = run(*f);
  EXPECT_FALSE(r.bit_exact);
  EXPECT_EQ(r.first_mismatch_sample, 100);
  const std::string state = f->configuration->step.state_names[1];
  EXPECT_EQ(r.mismatch_signal, state);
  for (const std::string& part : {std::string("ekf_quat_uav_tuned"), std::string("ground"), std::string("sample 100"), state,
                                  std::string("generated word"), std::string("bit-true word")})
    EXPECT_NE(r.mismatch_message.find(part), std::string::npos) << part << " not in: " << r.mismatch_message;
}

TEST(RunStatistics, DifferencesAreWrappedPerAngleWithMaxAndRms) {
  DifferenceAccumulator d(Form::euler);
  const Euler ref{0.0, 0.0, 179.5 * kDegToRad};
  FixedAttitude a;
  a.e = Euler{0.0, 0.0, -179.5 * kDegToRad};  // 1 deg across the wrap, not 359
  a.q = quat_from_euler(a.e);
  d.add(a, quat_from_euler(ref), ref);
  FixedAttitude b;
  b.e = ref;
  b.q = quat_from_euler(ref);
  d.add(b, quat_from_euler(ref), ref);
  RunResult r;
  d.fill(r);
  EXPECT_NEAR(r.angle[2].max_abs_deg, 1.0, 1e-9);
  EXPECT_NEAR(r.angle[2].rms_deg, std::sqrt(0.5), 1e-9);  // sqrt((1^2 + 0^2) / 2)
  EXPECT_EQ(r.angle[0].max_abs_deg, 0.0);
  EXPECT_NEAR(r.rotation_max_deg, 1.0, 1e-6);
}

TEST(Catalog, EveryCompiledConfigurationHasItsTomlAndMatchingHash) {
  std::vector<std::string> names;
  for (const ConfigurationRequest& r : resolve_configurations({}, paths())) {
    EXPECT_TRUE(r.compiled_in) << r.name;
    names.push_back(r.name);
  }
  EXPECT_EQ(names.size(), 24u);  // issue 3's 20; issue 6's mpo_vector_broad_best, mpo_quat_ground_tuned_calibrated,
                                 // mpo_quat_bias_broad, ekf_quat_bias_broad
  for (const std::string& n : names) EXPECT_TRUE(std::filesystem::exists(paths().configs_dir + "/" + n + ".toml")) << n;
  EXPECT_TRUE(floors_apply("mpo_quat_uav_tuned"));
  EXPECT_TRUE(floors_apply("ekf_euler_broad"));
  EXPECT_TRUE(floors_apply("mpo_vector_broad_best"));
  EXPECT_TRUE(floors_apply("mpo_quat_ground_tuned_calibrated"));
  EXPECT_FALSE(floors_apply("mpo_quat_uav"));
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

// A TOML is compiled in only when generated/ holds exactly its content; another name or
// another content is external (generated and compiled at run time); two of one name with
// different contents cannot share a run.
TEST(Catalog, TellsCompiledInFromExternalTomlsAndRefusesUnknownNamesAndClashes) {
  const std::string unknown = message_of([] { resolve_configurations({"mpo_quat_nowhere"}, paths()); });
  EXPECT_NE(unknown.find("mpo_quat_nowhere"), std::string::npos);
  EXPECT_NE(unknown.find("mpo_quat_uav_tuned"), std::string::npos);  // lists what there is

  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("mpo_catalog_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ifstream in(paths().configs_dir + "/mpo_quat_uav_tuned.toml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto write = [&](const std::string& file, const std::string& content) {
    std::ofstream(dir / file) << content;
    return (dir / file).string();
  };
  const auto replaced = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    const std::size_t at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return at == std::string::npos ? t : t.replace(at, from.size(), to);
  };
  const auto only = [&](const std::vector<std::string>& args) {
    const std::vector<ConfigurationRequest> r = resolve_configurations(args, paths());
    EXPECT_EQ(r.size(), 1u);
    return r.empty() ? ConfigurationRequest{} : r[0];
  };
  const std::string other = write("mine.toml", replaced("name = \"mpo_quat_uav_tuned\"", "name = \"my_own_estimator\""));
  const ConfigurationRequest mine = only({other});
  EXPECT_EQ(mine.name, "my_own_estimator");
  EXPECT_EQ(mine.toml, other);
  EXPECT_FALSE(mine.compiled_in);

  const std::string retuned = write("changed.toml", replaced("headroom_bits = 1 ", "headroom_bits = 2 "));
  EXPECT_FALSE(only({retuned}).compiled_in);
  const std::string clash = message_of([&] { resolve_configurations({"mpo_quat_uav_tuned", retuned}, paths()); });
  EXPECT_NE(clash.find("configuration 'mpo_quat_uav_tuned'"), std::string::npos) << clash;
  EXPECT_NE(clash.find(paths().configs_dir + "/mpo_quat_uav_tuned.toml"), std::string::npos) << clash;

  const std::string same = write("same.toml", text);
  EXPECT_TRUE(only({same}).compiled_in);
  EXPECT_TRUE(only({same, "mpo_quat_uav_tuned"}).compiled_in);  // one configuration, named twice
  EXPECT_EQ(only({same}).toml, same);
  std::filesystem::remove_all(dir);
}

TEST(LogCatalog, ClassifiesAndRefusesWithTheNames) {
  EXPECT_EQ(classify_log("uav"), LogKind::scenario);
  EXPECT_EQ(classify_log("edge_pitch_loop"), LogKind::edge);
  const std::string missing = message_of([] { classify_log("/nonexistent/trial.hdf5"); });
  EXPECT_NE(missing.find("/nonexistent/trial.hdf5"), std::string::npos);
  const std::string unknown = message_of([] { classify_log("spiral"); });
  EXPECT_NE(unknown.find("spiral"), std::string::npos);
  EXPECT_NE(unknown.find("edge_gps_loss"), std::string::npos);  // lists the scenarios
}

TEST(LogCatalog, ShortenedLogsKeepTheirFirstSeconds) {
  const LoadedLog l = load_log("ground", 50.0, 3.0);
  ASSERT_FALSE(l.log.samples.empty());
  EXPECT_LE(l.log.samples.back().time - l.log.samples.front().time, 3.0 + 1e-9);
  EXPECT_EQ(l.info.samples, l.log.samples.size());
  EXPECT_EQ(l.info.sha256.size(), 64u);
  EXPECT_NE(load_log("ground", 50.0, 2.0).info.sha256, l.info.sha256);  // other samples, other fingerprint
}

// The double reference's own sensitivity (issue 17, backtoback/reference_sensitivity.hpp):
// seeded and reproducible, bounded after one step by the perturbation's own size (a known
// answer from its definition), tiny on a well-conditioned quaternion run, and defined for
// every form's continuous states.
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
