// The magnetometer calibration fits (model/calibration/) against distortions made
// independently of the fits: hand-built fields with a known offset and soft iron, the
// simulator's own iron, and a known swing distortion; plus the refusals of logs that
// cannot pin a calibration down.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "model/calibration/ellipsoid_fit.hpp"
#include "model/calibration/orientation_coverage.hpp"
#include "model/calibration/swing_fit.hpp"
#include "model/simulator/tumble.hpp"
#include "model/config/config.hpp"
#include "model/core/angles.hpp"
#include "model/log/quantize.hpp"
#include "model/measurements/body_inputs.hpp"
#include "model/core/types.hpp"
#include "model/rotations/rotations.hpp"
#include "model/simulator/magnetic_field.hpp"
#include "model/simulator/scenario.hpp"

using namespace mpo;

namespace {

constexpr double kField = 47.0;  // uT

Vec3 site_field() { return earth_field_ned(MagneticSite{}); }  // |m_n| = 47 uT, dip 56 deg

// A soft iron far from identity: eigenvalues 0.85, 1.0, 1.2 (about 20% anisotropy each
// way) about axes rotated by (20, -35, 50) deg, and an offset of several field magnitudes'
// worth of components.
Mat3 known_soft_iron() {
  const Mat3 q = dcm_from_euler(Euler{20.0 * kDegToRad, -35.0 * kDegToRad, 50.0 * kDegToRad});
  return q * Vec3(0.85, 1.0, 1.2).asDiagonal() * q.transpose();
}
const Vec3 kOffset(35.0, -20.0, 60.0);

// Uniformly distributed rotations (normalized Gaussian quaternions), fixed seed.
std::vector<Mat3> random_rotations(std::size_t n, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<Mat3> out;
  for (std::size_t i = 0; i < n; ++i) {
    const Quat q(normal(rng), normal(rng), normal(rng), normal(rng));
    out.push_back(dcm_from_quat(q / q.norm()));
  }
  return out;
}

// Raw samples m_raw = S^-1 C_n^b m_n + b + noise: exactly the model m_cal = S (m_raw - b).
std::vector<Vec3> distorted(const std::vector<Mat3>& c_bn, const Mat3& s, const Vec3& b, double sigma,
                            uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma > 0.0 ? sigma : 1.0);  // unused when 0
  const Mat3 s_inv = s.inverse();
  std::vector<Vec3> out;
  for (const Mat3& c : c_bn) {
    const Vec3 n = sigma > 0.0 ? Vec3(noise(rng), noise(rng), noise(rng)) : Vec3::Zero();
    out.push_back(s_inv * (c.transpose() * site_field()) + b + n);
  }
  return out;
}

double max_abs(const Mat3& m) { return m.cwiseAbs().maxCoeff(); }

std::string refusal(const std::vector<Vec3>& m) {
  try {
    fit_ellipsoid(m, {});
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no refusal)";
}

}  // namespace

TEST(EllipsoidFit, RecoversExactDistortionWithoutNoise) {
  const std::vector<Vec3> m = distorted(random_rotations(200, 1), known_soft_iron(), kOffset, 0.0, 2);
  const EllipsoidFit fit = fit_ellipsoid(m, EllipsoidFitOptions{kField});
  EXPECT_LT((fit.offset - kOffset).norm(), 1e-5);
  EXPECT_LT(max_abs(fit.soft_iron - known_soft_iron()), 1e-7);
  EXPECT_LT(fit.residual_rms_ut, 1e-5);
  EXPECT_GT(fit.iterations, 0);
}

// From the sphere about the mean instead of the algebraic fit (which is already exact
// here), so that Ipopt has to cover the 20% anisotropy and the offset itself.
TEST(EllipsoidFit, SolverRecoversDistortionFromTheSphereStart) {
  const std::vector<Vec3> m = distorted(random_rotations(200, 1), known_soft_iron(), kOffset, 0.0, 2);
  EllipsoidFitOptions options{kField};
  options.algebraic_start = false;
  const EllipsoidFit fit = fit_ellipsoid(m, options);
  EXPECT_LT((fit.offset - kOffset).norm(), 1e-4);
  EXPECT_LT(max_abs(fit.soft_iron - known_soft_iron()), 1e-5);
  EXPECT_GT(fit.iterations, 10);
  options.field_ut.reset();  // and with F free, through the det S = 1 constraint
  const EllipsoidFit free = fit_ellipsoid(m, options);
  const double k = std::cbrt(known_soft_iron().determinant());
  EXPECT_LT(max_abs(free.soft_iron - known_soft_iron() / k), 1e-5);
  EXPECT_NEAR(free.field_ut, kField / k, 1e-4);
}

// Sum of squared geometric residuals, computed here independently of the fit.
double sum_squares(const std::vector<Vec3>& m, const Vec3& b, const Mat3& s, double f) {
  double sum = 0.0;
  for (const Vec3& v : m) sum += std::pow((s * (v - b)).norm() - f, 2);
  return sum;
}

// On noisy samples the answer must be the minimum of that sum: along each unknown (an
// offset component, a symmetric pair of S's entries), the parabola through three points
// h apart puts the minimum within `tol` of the fit. (A wrong gradient stops Ipopt where
// only its own formula vanishes.)
double distance_to_minimum(const std::function<double(double)>& f, double h) {
  const double lo = f(-h), mid = f(0.0), hi = f(h);
  return -0.5 * h * (hi - lo) / (hi - 2.0 * mid + lo);
}

TEST(EllipsoidFit, ResultIsALeastSquaresMinimum) {
  const std::vector<Vec3> m = distorted(random_rotations(2000, 13), known_soft_iron(), kOffset, 0.5, 14);
  for (const bool algebraic : {true, false}) {
    EllipsoidFitOptions options{kField};
    options.algebraic_start = algebraic;
    const EllipsoidFit fit = fit_ellipsoid(m, options);
    double worst_b = 0.0, worst_s = 0.0;
    for (int i = 0; i < 3; ++i) {
      worst_b = std::max(worst_b, std::abs(distance_to_minimum([&](double x) {
        return sum_squares(m, fit.offset + x * Vec3::Unit(i), fit.soft_iron, kField);
      }, 1e-2)));
      for (int j = i; j < 3; ++j) {
        Mat3 step = Mat3::Zero();
        step(i, j) = step(j, i) = 1.0;
        worst_s = std::max(worst_s, std::abs(distance_to_minimum([&](double x) {
          return sum_squares(m, fit.offset, fit.soft_iron + x * step, kField);
        }, 1e-4)));
      }
    }
    EXPECT_LT(worst_b, 1e-4) << algebraic;  // uT, against a noise of 0.5 uT
    EXPECT_LT(worst_s, 1e-6) << algebraic;
  }
}

// Tolerances from the noise: N samples spread evenly over the sphere each inform the
// offset along their own direction, so each offset component has a standard error of
// about sigma sqrt(3 / N); an entry of S multiplies the products x_j x_k of unit
// directions (variance about 1/15 on the sphere), so its error is about
// (sigma / F) sqrt(15 / N). Six standard errors for each.
TEST(EllipsoidFit, RecoversDistortionWithinNoiseBounds) {
  const std::size_t n = 2000;
  const double sigma = 0.5;  // uT, twice the ADIS16407's white noise at 50 Hz
  const std::vector<Vec3> m = distorted(random_rotations(n, 3), known_soft_iron(), kOffset, sigma, 4);
  const EllipsoidFit fit = fit_ellipsoid(m, EllipsoidFitOptions{kField});
  const double tol_b = 6.0 * sigma * std::sqrt(3.0 / n);              // 0.12 uT
  const double tol_s = 6.0 * (sigma / kField) * std::sqrt(15.0 / n);  // 0.0055
  EXPECT_LT((fit.offset - kOffset).cwiseAbs().maxCoeff(), tol_b);
  EXPECT_LT(max_abs(fit.soft_iron - known_soft_iron()), tol_s);
  // The residual is the noise's radial part through S (eigenvalues 0.85..1.2).
  EXPECT_GT(fit.residual_rms_ut, 0.8 * sigma);
  EXPECT_LT(fit.residual_rms_ut, 1.25 * sigma);
  EXPECT_GT(fit.coverage.out_of_plane_deg, 30.0);  // a sphere gives 45, this ellipsoid a little less
}

// With F free, only the shape is known: S comes out as S_true / det(S_true)^(1/3) and F
// as 47 / det(S_true)^(1/3).
TEST(EllipsoidFit, FreeFieldNormalizesDeterminant) {
  const std::vector<Vec3> m = distorted(random_rotations(2000, 5), known_soft_iron(), kOffset, 0.5, 6);
  const EllipsoidFit fit = fit_ellipsoid(m);
  const double k = std::cbrt(known_soft_iron().determinant());
  EXPECT_FALSE(fit.field_given);
  EXPECT_NEAR(fit.soft_iron.determinant(), 1.0, 1e-9);
  EXPECT_NEAR(fit.field_ut, kField / k, 0.05);
  EXPECT_LT(max_abs(fit.soft_iron - known_soft_iron() / k), 0.0055);
  EXPECT_LT((fit.offset - kOffset).cwiseAbs().maxCoeff(), 0.12);
}

TEST(EllipsoidFit, RecoversSimulatorIron) {
  ScenarioOptions o;
  o.name = "static";  // labels the log; the trajectory is ours
  o.duration_s = 240.0;
  MagnetometerIron iron;
  iron.hard_iron = Vec3(12.0, -7.0, 20.0);
  iron.soft_iron << 1.10, 0.06, -0.03, 0.06, 0.92, 0.04, -0.03, 0.04, 1.02;
  o.sensors.iron = iron;
  const Log log = simulate_along(o, tumble_trajectory());
  std::vector<Vec3> m;
  for (const LogSample& s : log.samples)
    if (s.mag) m.push_back(*s.mag);
  ASSERT_GT(m.size(), 10000u);
  // The simulator's model m = S_sim m_b + h inverts to S = S_sim^-1, b = h. Its noise is
  // 0.25 uT (sensor_models.cpp); the bounds of the test above scaled to it and N.
  const EllipsoidFit fit = fit_ellipsoid(m, EllipsoidFitOptions{o.site.total_ut});
  const double n = static_cast<double>(m.size()), sigma = 0.25;
  EXPECT_LT((fit.offset - iron.hard_iron).cwiseAbs().maxCoeff(), 6.0 * sigma * std::sqrt(3.0 / n));
  EXPECT_LT(max_abs(fit.soft_iron - iron.soft_iron.inverse()), 6.0 * (sigma / kField) * std::sqrt(15.0 / n));
  EXPECT_LT(fit.residual_rms_ut, 1.25 * sigma);
}

TEST(EllipsoidFit, RefusesRotationAboutOneAxis) {
  std::vector<Mat3> yaw_only;
  for (int i = 0; i < 720; ++i)
    yaw_only.push_back(dcm_from_euler(Euler{0.0, 0.0, i * 0.5 * kDegToRad}));
  const std::string what = refusal(distorted(yaw_only, known_soft_iron(), kOffset, 0.25, 7));
  EXPECT_NE(what.find("ellipsoid fit: the samples span only"), std::string::npos) << what;
  EXPECT_NE(what.find("need rotations about at least two axes"), std::string::npos) << what;
}

TEST(EllipsoidFit, RefusesSimulatorTurningAboutOneAxis) {
  ScenarioOptions o;
  o.name = "constant_rate";  // 30 s at 10 deg/s about the body z axis
  o.duration_s = 60.0;
  std::vector<Vec3> m;
  for (const LogSample& s : simulate(o).samples)
    if (s.mag) m.push_back(*s.mag);
  const std::string what = refusal(m);
  EXPECT_NE(what.find("need rotations about at least two axes"), std::string::npos) << what;
}

TEST(EllipsoidFit, RefusesAStillSensor) {
  const std::vector<Mat3> still(500, dcm_from_euler(Euler{0.1, 0.2, 0.3}));
  const std::string what = refusal(distorted(still, known_soft_iron(), kOffset, 0.25, 8));
  EXPECT_NE(what.find("the sensor hardly turned"), std::string::npos) << what;
}

TEST(EllipsoidFit, RefusesAHandfulOfSamples) {
  const std::string what = refusal(distorted(random_rotations(12, 9), known_soft_iron(), kOffset, 0.25, 10));
  EXPECT_NE(what.find("12 samples; need at least 30"), std::string::npos) << what;
}

TEST(EllipsoidFit, RefusesNonFiniteSamplesAndField) {
  std::vector<Vec3> m = distorted(random_rotations(100, 11), known_soft_iron(), kOffset, 0.25, 12);
  EXPECT_THROW(fit_ellipsoid(m, EllipsoidFitOptions{-1.0}), std::invalid_argument);
  m[40](1) = std::nan("");
  EXPECT_NE(refusal(m).find("sample 40 is not a finite number"), std::string::npos);
}

// ---------------------------------------------------------------------------------------
// Swing fit (eq. 78-81) against GPS course.

namespace {

constexpr double kDeclination = 5.0 * kDegToRad;
const SwingCoefficients kSwing{2.0 * kDegToRad, -3.0 * kDegToRad, 1.5 * kDegToRad, 0.8 * kDegToRad,
                               -0.5 * kDegToRad};

EstimatorConfig swing_config() {
  EstimatorConfig c = load_preset("ground");  // ADIS16407 LSBs, 50 Hz, switch on at 3 km/h
  c.measurement.declination = kDeclination;
  return c;
}

// A level car whose uncalibrated magnetic heading is psi_hat: the field seen in the body is
// the magnetic-north field turned by -psi_hat, so eq. 75-77 give psi_hat back. Its true
// heading, and so its GPS course, is psi_hat + delta psi(psi_hat) (eq. 78) + declination.
LogSample car_sample(double t, double psi_hat) {
  const MagneticSite site;
  const Vec3 m_magnetic_north = site.total_ut * Vec3(std::cos(site.inclination), 0.0, std::sin(site.inclination));
  LogSample s;
  s.time = t;
  s.gyro = Vec3::Zero();
  s.accel = Vec3(0.0, 0.0, -9.80665);
  s.mag = dcm_from_euler(Euler{0.0, 0.0, psi_hat}).transpose() * m_magnetic_north;
  return s;
}

GpsRecord fix(double speed_mps, double course_rad) {
  GpsRecord r;
  r.valid = true;
  r.speed_mps = speed_mps;
  r.course_rad = wrap_two_pi(course_rad);
  return r;
}

// One fix a second at 50 Hz; the uncalibrated heading runs through `turns` circles at a
// varying rate over `fixes` fixes. Every third fix is slow (1.8 km/h) or invalid, with a
// course of 0, which the fit must leave out.
Log swing_log(std::size_t fixes, double turns, double sector = 2.0 * kPi) {
  Log log;
  log.name = "swing_synthetic";
  log.source = "test";
  log.sample_period = 0.02;
  for (std::size_t k = 0; k < fixes * 50; ++k) {
    const double u = static_cast<double>(k) / static_cast<double>(fixes * 50);
    const double psi_hat = wrap_two_pi(sector * turns * (u + 0.05 * std::sin(2.0 * kPi * 3.0 * u)));
    LogSample s = car_sample(k * 0.02, psi_hat);
    if (k % 50 == 25) {
      const std::size_t i = k / 50;
      if (i % 3 == 1) s.gps = fix(0.5, 0.0);
      else if (i % 3 == 2) s.gps = GpsRecord{};  // invalid
      else s.gps = fix(10.0, apply_swing_calibration(psi_hat, kSwing) + kDeclination);
    }
    log.samples.push_back(s);
  }
  return log;
}

std::string swing_refusal(const Log& log) {
  const EstimatorConfig c = swing_config();
  try {
    fit_swing(quantize(log, c.sensor), c);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no refusal)";
}

}  // namespace

// Tolerance from the quantization: the mag LSB of 0.05 uT on a horizontal field of 26 uT
// gives a heading error of about 0.05 / sqrt(12) / 26 = 5.5e-4 rad per pair; a coefficient
// of the 5-term fit over N pairs spread evenly then has an error of about
// 5.5e-4 sqrt(2 / N). Six of those.
TEST(SwingFit, RecoversKnownSwingFromGpsCourse) {
  const EstimatorConfig c = swing_config();
  const QuantizedLog q = quantize(swing_log(900, 2.0), c.sensor);
  const SwingFit fit = fit_swing(q, c);
  EXPECT_EQ(fit.pairs, 300u);  // the slow and the invalid fixes are left out
  const double tol = 6.0 * 5.5e-4 * std::sqrt(2.0 / fit.pairs);
  EXPECT_NEAR(fit.coefficients.A, kSwing.A, tol);
  EXPECT_NEAR(fit.coefficients.B, kSwing.B, tol);
  EXPECT_NEAR(fit.coefficients.C, kSwing.C, tol);
  EXPECT_NEAR(fit.coefficients.D, kSwing.D, tol);
  EXPECT_NEAR(fit.coefficients.E, kSwing.E, tol);
  EXPECT_GT(fit.rms_before_rad, 2.0 * kDegToRad);
  EXPECT_LT(fit.rms_after_rad, 1e-3);
}

TEST(SwingFit, RefusesTooFewFixes) {
  const std::string what = swing_refusal(swing_log(30, 1.0));
  EXPECT_NE(what.find("swing fit on log 'swing_synthetic': 10 usable GPS fixes"), std::string::npos) << what;
  EXPECT_NE(what.find("need at least 20"), std::string::npos) << what;
}

TEST(SwingFit, RefusesPartOfTheCircle) {
  // 0 to 120 deg: the sectors from 0, 45 and 90 deg.
  std::string what = swing_refusal(swing_log(300, 1.0, 120.0 * kDegToRad));
  EXPECT_NE(what.find("swing fit on log 'swing_synthetic': the 100 headings cover only 3 of the 8 45-deg sectors"),
            std::string::npos)
      << what;
  what = swing_refusal(swing_log(300, 1.0, 10.0 * kDegToRad));
  EXPECT_NE(what.find("cover only 1 of the 8"), std::string::npos) << what;
}

// ---------------------------------------------------------------------------------------
// [magnetometer] in the configuration, and its use on the inputs.

namespace {

class MagnetometerConfig : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("mpo_calibration_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // A preset-based file with the given [magnetometer] body.
  std::string write(const std::string& table) {
    const std::string path = (dir_ / "c.toml").string();
    std::ofstream(path) << "base = \"ground\"\nname = \"cal\"\n\n[magnetometer]\n" << table;
    return path;
  }
  ConfigError error(const std::string& table) {
    try {
      load_config(write(table));
    } catch (const ConfigError& e) {
      return e;
    }
    return ConfigError("", 0, "", "(no error)");
  }

  std::filesystem::path dir_;
};

}  // namespace

TEST_F(MagnetometerConfig, DefaultsAreNoCalibration) {
  const EstimatorConfig c = load_preset("ground");
  EXPECT_TRUE(c.magnetometer.is_identity());
}

TEST_F(MagnetometerConfig, AppliedBeforeTheMounting) {
  EstimatorConfig c = load_config(write("offset = [10.0, -5.0, 2.5]\n"
                                        "soft_iron = [[1.1, 0.05, 0.0], [0.05, 0.9, -0.02], [0.0, -0.02, 1.0]]\n"));
  EXPECT_EQ(c.magnetometer.offset, Vec3(10.0, -5.0, 2.5));
  EXPECT_EQ(c.magnetometer.soft_iron(1, 2), -0.02);
  c.mounting = dcm_from_euler(Euler{0.0, 0.0, 90.0 * kDegToRad});
  SensorCounts counts;
  counts.mag[0] = 400;
  counts.mag[1] = -200;
  counts.mag[2] = 900;
  counts.mag_valid = true;
  // By hand: counts * 0.05 uT = (20, -10, 45); minus b = (10, -5, 42.5);
  // S times that = (11 - 0.25, 0.5 - 4.5 - 0.85, 0.1 + 42.5) = (10.75, -4.85, 42.6);
  // a 90 deg yaw of the mounting takes (x, y, z) to (-y, x, z).
  const Vec3 m = body_inputs(counts, c).mag;
  EXPECT_NEAR(m.x(), 4.85, 1e-12);
  EXPECT_NEAR(m.y(), 10.75, 1e-12);
  EXPECT_NEAR(m.z(), 42.6, 1e-12);
}

TEST_F(MagnetometerConfig, RefusesANonSymmetricMatrix) {
  const ConfigError e = error("soft_iron = [[1.0, 0.1, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]\n");
  EXPECT_EQ(e.key(), "magnetometer.soft_iron");
  EXPECT_EQ(e.line(), 5);
  EXPECT_NE(std::string(e.what()).find("expected a symmetric matrix, got row 1 column 2 = 0.1"), std::string::npos)
      << e.what();
}

TEST_F(MagnetometerConfig, RefusesAMatrixThatIsNotPositiveDefinite) {
  const ConfigError e = error("soft_iron = [[1.0, 2.0, 0.0], [2.0, 1.0, 0.0], [0.0, 0.0, 1.0]]\n");
  EXPECT_EQ(e.key(), "magnetometer.soft_iron");
  EXPECT_NE(std::string(e.what()).find("expected a positive definite matrix, got smallest eigenvalue -1"),
            std::string::npos)
      << e.what();
}

TEST_F(MagnetometerConfig, RefusesBadShapesAndValues) {
  EXPECT_EQ(error("soft_iron = [[1.0, 0.0], [0.0, 1.0]]\n").key(), "magnetometer.soft_iron");
  EXPECT_NE(std::string(error("soft_iron = [[1.0, 0.0, 0.0], [0.0, nan, 0.0], [0.0, 0.0, 1.0]]\n").what())
                .find("row 2 element 2 is nan"),
            std::string::npos);
  EXPECT_EQ(error("offset = [1.0, inf, 0.0]\n").key(), "magnetometer.offset");
  EXPECT_EQ(error("offset = [1.0, 2.0]\n").key(), "magnetometer.offset");
  EXPECT_EQ(error("ofset = [1.0, 2.0, 3.0]\n").key(), "magnetometer.ofset");
}
