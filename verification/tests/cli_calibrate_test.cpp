// `mpo calibrate` end to end: the fits' results reach a configuration file that loads,
// and a log that cannot give a calibration leaves no file behind. The fits themselves are
// checked against known distortions in model/tests/calibration_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "cli_test_support.hpp"
#include "codegen/config/generator_config.hpp"
#include "model/calibration/swing_fit.hpp"
#include "model/simulator/tumble.hpp"
#include "model/config/config.hpp"
#include "model/log/csv_log.hpp"
#include "model/log/quantize.hpp"
#include "model/simulator/scenario.hpp"

using mpo::clitest::CliRun;
using mpo::clitest::contains;
using mpo::clitest::list_names;
using mpo::clitest::run_mpo;
using mpo::clitest::TempDir;

namespace {

const std::string kConfig = MPO_SOURCE_DIR "/codegen/configs/mpo_quat_ground.toml";

// A tumbled sensor with a known iron (simulator model m = S_sim m_b + h), as a CSV log.
mpo::MagnetometerIron write_tumble_log(const std::filesystem::path& path) {
  mpo::ScenarioOptions o;
  o.name = "static";
  o.duration_s = 240.0;
  mpo::MagnetometerIron iron;
  iron.hard_iron = mpo::Vec3(12.0, -7.0, 20.0);
  iron.soft_iron << 1.10, 0.06, -0.03, 0.06, 0.92, 0.04, -0.03, 0.04, 1.02;
  o.sensors.iron = iron;
  mpo::write_csv_log(mpo::simulate_along(o, mpo::tumble_trajectory()), path.string());
  return iron;
}

}  // namespace

TEST(CliCalibrate, EllipsoidFitIsWrittenIntoAConfigurationThatLoads) {
  TempDir dir("cli_calibrate");
  const mpo::MagnetometerIron iron = write_tumble_log(dir / "tumble.csv");
  const std::string out = (dir / "sub_cal.toml").string();
  const CliRun run = run_mpo({"calibrate", "--config", kConfig, "--log", (dir / "tumble.csv").string(), "--out", out,
                              "--field-ut", "47"});
  ASSERT_EQ(run.exit_code, 0) << run.describe();
  EXPECT_TRUE(contains(run.out, "ellipsoid fit")) << run.out;
  EXPECT_TRUE(contains(run.out, "coverage:")) << run.out;
  // Loads with the generator's loader too: name, base and [fixed_point] survived.
  const mpo::EstimatorConfig c = mpo::codegen::load_generator_config(out);
  EXPECT_EQ(c.name, "sub_cal");  // named by its file, as `mpo tune` names a tuning
  EXPECT_EQ(c.mpo.Np, 1);  // from the base preset
  // The simulator's noise is 0.25 uT over 12000 samples: the model test's bounds.
  EXPECT_LT((c.magnetometer.offset - iron.hard_iron).cwiseAbs().maxCoeff(), 0.03);
  EXPECT_LT((c.magnetometer.soft_iron - iron.soft_iron.inverse()).cwiseAbs().maxCoeff(), 1.5e-3);
  EXPECT_TRUE(contains(mpo::clitest::read_text(out), "# Written by `mpo calibrate --fit ellipsoid`"));
  const CliRun gen = run_mpo({"generate", "--config", out, "--out", (dir / "generated").string()});
  EXPECT_EQ(gen.exit_code, 0) << gen.describe();
}

// The ground scenario drives through town with GPS: the swing fit's coefficients reach
// measurement.swing exactly (the file keeps 17 digits).
TEST(CliCalibrate, SwingFitIsWrittenExactly) {
  TempDir dir("cli_calibrate");
  const std::string out = (dir / "swing.toml").string();
  const CliRun run = run_mpo({"calibrate", "--config", kConfig, "--log", "ground", "--out", out, "--fit", "swing"});
  ASSERT_EQ(run.exit_code, 0) << run.describe();
  const mpo::EstimatorConfig in = mpo::load_config(kConfig);
  mpo::ScenarioOptions o;
  o.name = "ground";
  const mpo::SwingFit want = mpo::fit_swing(mpo::quantize(mpo::simulate(o), in.sensor), in);
  const mpo::EstimatorConfig c = mpo::load_config(out);
  ASSERT_EQ(c.measurement.swing.size(), 5u);
  EXPECT_EQ(c.measurement.swing[0], want.coefficients.A);
  EXPECT_EQ(c.measurement.swing[4], want.coefficients.E);
  EXPECT_TRUE(c.magnetometer.is_identity());  // --fit swing leaves [magnetometer] alone
  EXPECT_LT(want.rms_after_rad, want.rms_before_rad);
}

TEST(CliCalibrate, AMissingLogIsRefusedAndWritesNothing) {
  TempDir dir("cli_calibrate");
  const CliRun run = run_mpo(
      {"calibrate", "--config", kConfig, "--log", "/nonexistent/log.csv", "--out", (dir / "cal.toml").string()});
  EXPECT_FALSE(run.signaled) << run.describe();
  EXPECT_NE(run.exit_code, 0) << run.describe();
  EXPECT_TRUE(contains(run.err, "/nonexistent/log.csv")) << run.err;
  EXPECT_TRUE(list_names(dir.path()).empty());
}

TEST(CliCalibrate, AOneAxisLogIsRefusedAndWritesNothing) {
  TempDir dir("cli_calibrate");
  const CliRun run =
      run_mpo({"calibrate", "--config", kConfig, "--log", "constant_rate", "--out", (dir / "cal.toml").string()});
  EXPECT_NE(run.exit_code, 0) << run.describe();
  EXPECT_TRUE(contains(run.err, "mpo: error: ellipsoid fit: the samples span only")) << run.err;
  EXPECT_TRUE(contains(run.err, "need rotations about at least two axes")) << run.err;
  EXPECT_TRUE(list_names(dir.path()).empty());
}
