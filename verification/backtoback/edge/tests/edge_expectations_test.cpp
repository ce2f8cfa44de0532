// Tests of the edge scenarios' expectations: every expectation holds for the double
// reference of the tuned 50 Hz presets (all four estimator/form combinations), and every
// expectation fails on a trace doctored to break it (a NaN, an overflow, an attitude that
// never recovers, counts that do not clip, ...). The reference attitude stands in for the
// fixed-point one here; the back-to-back engine passes the bit-true model's.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <sstream>
#include <string>

#include "backtoback/edge/edge_expectations.hpp"
#include "model/config/config.hpp"
#include "model/estimators/run_estimator.hpp"
#include "model/rotations/rotations.hpp"
#include "model/simulator/edge_scenarios.hpp"

using namespace mpo;
using namespace mpo::verify;

namespace {

// One reference run, owning what an EdgeTrace points to.
struct EdgeRun {
  Log log;
  QuantizedLog quantized;
  std::vector<Quat> reference, fixed;
  std::string estimator, form;
  bool all_finite = true;
  uint32_t overflows = 0;
  EdgeTrace trace() const {
    return EdgeTrace{&log, &quantized, estimator, form, &reference, &fixed, all_finite, overflows};
  }
};

const EdgeRun& reference_run(const std::string& preset, const std::string& estimator, const std::string& form,
                         const std::string& scenario) {
  static std::map<std::string, std::unique_ptr<EdgeRun>> cache;
  std::unique_ptr<EdgeRun>& run = cache[preset + "/" + estimator + "/" + form + "/" + scenario];
  if (run) return *run;
  EstimatorConfig config = load_preset(preset);
  config.kind = estimator == "mpo" ? EstimatorKind::mpo : EstimatorKind::ekf;
  config.form = form == "quat" ? Form::quat : Form::euler;
  run = std::make_unique<EdgeRun>();
  run->log = simulate_edge(scenario, config.sample_rate_hz);
  run->quantized = quantize(run->log, config.sensor);
  run->reference = run_estimator(config, run->quantized).attitude;
  run->fixed = run->reference;
  run->estimator = estimator;
  run->form = form;
  return *run;
}

std::string describe(const std::vector<Expectation>& expectations) {
  std::ostringstream s;
  for (const Expectation& e : expectations) s << "\n  [" << (e.holds ? "holds" : "FAILS") << "] " << e.name << ": " << e.measured;
  return s.str();
}

// The fixed attitude replaced by error * truth on [from, to): `error` is the attitude error
// in the navigation frame (about nav z: a heading error; about nav x: an inclination error).
void impose_error(EdgeRun& run, double from, double to, const Vec3& error_rotation_deg) {
  const Quat error = quat_from_rotation_vector(error_rotation_deg * kDegToRad);
  for (size_t k = 0; k < run.fixed.size(); ++k) {
    const double t = run.log.samples[k].time;
    if (t >= from - 1e-9 && t < to - 1e-9) run.fixed[k] = quat_multiply(error, *run.log.samples[k].truth);
  }
}

const Vec3 kAboutNavZ = Vec3::UnitZ(), kAboutNavX = Vec3::UnitX();

// A doctoring that must make the expectation whose name contains `part` fail; the imposed
// errors exceed the committed thresholds (edge_expectations.toml), so raising one needs them raised.
struct Doctoring {
  std::string scenario;  // empty: every scenario
  std::string form;      // empty: both forms
  std::string part;
  std::function<void(EdgeRun&, const EdgeWindow&)> apply;
};

double log_end(const EdgeRun& r) { return r.log.samples.back().time + r.log.sample_period; }

const std::vector<Doctoring>& doctorings() {
  static const std::vector<Doctoring> all = {
      {"", "", "finite", [](EdgeRun& r, const EdgeWindow&) { r.fixed[r.fixed.size() / 2](1) = std::nan(""); }},
      {"", "", "finite", [](EdgeRun& r, const EdgeWindow&) { r.all_finite = false; }},
      {"", "", "finite", [](EdgeRun& r, const EdgeWindow&) { r.reference[3] *= 1.05; }},
      {"", "", "unexpected overflow", [](EdgeRun& r, const EdgeWindow&) { r.overflows = 1; }},
      // Never recovers: 5 deg off from the end of the event to the end of the log.
      {"edge_pitch_loop", "", "after the loop", [](EdgeRun& r, const EdgeWindow& w) { impose_error(r, w.end, log_end(r), 5.0 * kAboutNavZ); }},
      // Recovers, but late: 3 deg until 41 s after the loop (beyond both forms' windows).
      {"edge_pitch_loop", "", "after the loop", [](EdgeRun& r, const EdgeWindow& w) { impose_error(r, w.end, w.end + 41.0, 3.0 * kAboutNavX); }},
      {"edge_pitch_loop", "euler", "throughout", [](EdgeRun& r, const EdgeWindow& w) { impose_error(r, w.start, w.end, 150.0 * kAboutNavZ); }},
      {"edge_full_scale_rate", "", "gyro count saturates", [](EdgeRun& r, const EdgeWindow&) { r.quantized.saturations.gyro[1] = 1; }},
      {"edge_full_scale_rate", "quat", "throughout", [](EdgeRun& r, const EdgeWindow& w) { impose_error(r, w.start, w.start + 1.0, 8.0 * kAboutNavX); }},
      {"edge_full_scale_rate", "euler", "throughout", [](EdgeRun& r, const EdgeWindow& w) { impose_error(r, w.start, w.start + 1.0, 150.0 * kAboutNavX); }},
      {"edge_full_scale_rate", "", "after the last leg", [](EdgeRun& r, const EdgeWindow& w) { impose_error(r, w.end, log_end(r), 3.0 * kAboutNavZ); }},
      {"edge_sensor_saturation", "", "counts saturate", [](EdgeRun& r, const EdgeWindow&) { r.quantized.saturations.gyro[2] = 0; }},
      {"edge_sensor_saturation", "", "counts saturate", [](EdgeRun& r, const EdgeWindow&) { r.quantized.saturations = SaturationCounts{}; }},
      {"edge_sensor_saturation", "", "after the spin", [](EdgeRun& r, const EdgeWindow& w) { impose_error(r, w.end, log_end(r), 10.0 * kAboutNavZ); }},
      {"edge_gps_loss", "", "heading error during", [](EdgeRun& r, const EdgeWindow& w) { impose_error(r, w.start + 30.0, w.start + 31.0, 12.0 * kAboutNavZ); }},
      {"edge_gps_loss", "", "inclination error during", [](EdgeRun& r, const EdgeWindow& w) { impose_error(r, w.end - 1.0, w.end, 6.0 * kAboutNavX); }},
      {"edge_standstill", "", "at rest", [](EdgeRun& r, const EdgeWindow& w) { impose_error(r, w.end - 1.0, w.end, 3.0 * kAboutNavX); }},
      {"edge_magnetic_disturbance", "", "heading error during", [](EdgeRun& r, const EdgeWindow& w) { impose_error(r, w.start, w.end, 55.0 * kAboutNavZ); }},
      {"edge_magnetic_disturbance", "", "after the disturbance", [](EdgeRun& r, const EdgeWindow& w) { impose_error(r, w.end, log_end(r), 45.0 * kAboutNavZ); }},
      {"edge_zero_accel", "", "reads zero", [](EdgeRun& r, const EdgeWindow& w) { impose_error(r, w.end - 1.0, w.end, 5.0 * kAboutNavX); }},
      {"edge_zero_mag", "", "reads zero", [](EdgeRun& r, const EdgeWindow& w) { impose_error(r, w.end - 1.0, w.end, 5.0 * kAboutNavZ); }},
  };
  return all;
}

bool applies(const Doctoring& d, const std::string& scenario, const std::string& form) {
  return (d.scenario.empty() || d.scenario == scenario) && (d.form.empty() || d.form == form);
}

const char* const kEstimators[] = {"mpo", "ekf"};
const char* const kForms[] = {"quat", "euler"};

}  // namespace

TEST(EdgeExpectations, HoldForTheTunedPresetsReference) {
  for (const std::string preset : {"uav_tuned", "ground_tuned"})
    for (const std::string estimator : kEstimators)
      for (const std::string form : kForms)
        for (const std::string& scenario : edge_scenario_names()) {
          const auto expectations = edge_expectations(scenario, reference_run(preset, estimator, form, scenario).trace());
          EXPECT_GE(expectations.size(), scenario == "edge_stuck_gyro" ? 2u : 3u) << scenario;
          for (const Expectation& e : expectations)
            EXPECT_TRUE(e.holds) << preset << " " << estimator << "_" << form << " " << scenario << describe(expectations);
        }
}

TEST(EdgeExpectations, EveryExpectationFailsOnADoctoredTrace) {
  for (const std::string form : kForms)
    for (const std::string& scenario : edge_scenario_names()) {
      const EdgeRun& clean = reference_run("uav_tuned", "mpo", form, scenario);
      const EdgeWindow window = edge_scenario_window(scenario);
      // Every expectation of this scenario and form has a doctoring that breaks it ...
      for (const Expectation& e : edge_expectations(scenario, clean.trace())) {
        bool covered = false;
        for (const Doctoring& d : doctorings()) covered = covered || (applies(d, scenario, form) && e.name.find(d.part) != std::string::npos);
        EXPECT_TRUE(covered) << scenario << " " << form << ": no doctoring breaks '" << e.name << "'";
      }
      // ... and each doctoring does break it.
      for (const Doctoring& d : doctorings()) {
        if (!applies(d, scenario, form)) continue;
        EdgeRun doctored = clean;
        d.apply(doctored, window);
        const auto expectations = edge_expectations(scenario, doctored.trace());
        bool found = false;
        for (const Expectation& e : expectations)
          if (e.name.find(d.part) != std::string::npos) {
            found = true;
            EXPECT_FALSE(e.holds) << scenario << " " << form << " '" << d.part << "'" << describe(expectations);
          }
        EXPECT_TRUE(found) << scenario << " " << form << ": no expectation named '" << d.part << "'";
      }
    }
}

TEST(EdgeExpectations, RecoveryJustInsideTheWindowHolds) {
  // The boundary from the other side: 3 deg until 8 s after the loop (issue: within 10 s).
  EdgeRun run = reference_run("uav_tuned", "mpo", "quat", "edge_pitch_loop");
  const EdgeWindow w = edge_scenario_window("edge_pitch_loop");
  impose_error(run, w.end, w.end + 8.0, 3.0 * kAboutNavX);
  for (const Expectation& e : edge_expectations("edge_pitch_loop", run.trace()))
    EXPECT_TRUE(e.holds) << e.name << ": " << e.measured;
}

TEST(EdgeExpectations, RefusesBadInput) {
  const EdgeRun& run = reference_run("uav_tuned", "mpo", "quat", "edge_zero_mag");
  EXPECT_THROW(edge_expectations("uav", run.trace()), std::invalid_argument);
  EdgeTrace t = run.trace();
  t.fixed = nullptr;
  EXPECT_THROW(edge_expectations("edge_zero_mag", t), std::invalid_argument);
  t = run.trace();
  t.form = "dcm";
  EXPECT_THROW(edge_expectations("edge_zero_mag", t), std::invalid_argument);
  t = run.trace();
  t.estimator = "ukf";
  EXPECT_THROW(edge_expectations("edge_zero_mag", t), std::invalid_argument);
  const std::vector<Quat> shorter(run.fixed.begin(), run.fixed.end() - 1);
  t = run.trace();
  t.fixed = &shorter;
  EXPECT_THROW(edge_expectations("edge_zero_mag", t), std::invalid_argument);
  Log no_truth = run.log;
  no_truth.samples[5].truth.reset();
  t = run.trace();
  t.log = &no_truth;
  EXPECT_THROW(edge_expectations("edge_zero_mag", t), std::invalid_argument);
}

namespace {

// The committed file with one edit, written to a temporary file that removes itself.
struct EditedThresholds {
  std::filesystem::path path;
  EditedThresholds(const std::string& find, const std::string& replace) {
    std::ifstream in(MPO_EDGE_EXPECTATIONS_FILE);
    std::stringstream text;
    text << in.rdbuf();
    std::string s = text.str();
    const size_t at = s.find(find);
    if (at == std::string::npos) throw std::logic_error("test: '" + find + "' not in the thresholds file");
    s.replace(at, find.size(), replace);
    path = std::filesystem::temp_directory_path() / ("edge_thresholds_" + std::to_string(::getpid()) + ".toml");
    std::ofstream(path) << s;
  }
  ~EditedThresholds() { std::filesystem::remove(path); }
};

std::string load_error(const std::string& find, const std::string& replace) {
  EditedThresholds file(find, replace);
  try {
    load_edge_thresholds(file.path.string());
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(file.path.string()), std::string::npos) << what;
    return what;
  }
  ADD_FAILURE() << "no error for '" << replace << "'";
  return "";
}

}  // namespace

TEST(EdgeThresholdsFile, CommittedFileLoadsWithTheIssuesNumbers) {
  const EdgeThresholds& t = default_edge_thresholds();
  EXPECT_EQ(t.at("edge_pitch_loop", "quat_recovery_deg"), 1.0);       // issue 4
  EXPECT_EQ(t.at("edge_pitch_loop", "quat_recovery_within_s"), 10.0);  // issue 4
  EXPECT_THROW(t.at("edge_pitch_loop", "nope"), std::runtime_error);
}

TEST(EdgeThresholdsFile, ErrorsNameTheFileAndTheKey) {
  EXPECT_NE(load_error("heading_error_deg = 10.0", "").find("edge_gps_loss.heading_error_deg': missing"), std::string::npos);
  EXPECT_NE(load_error("settle_s = 60.0", "settle_s = 60.0\nsetle_s = 1.0").find("edge_standstill.setle_s"), std::string::npos);
  EXPECT_NE(load_error("settle_s = 60.0", "settle_s = -60.0").find("edge_standstill.settle_s': expected a number > 0"),
            std::string::npos);
  EXPECT_NE(load_error("settle_s = 60.0", "settle_s = \"60\"").find("edge_standstill.settle_s"), std::string::npos);
  // A syntax error gives the file and its line.
  EXPECT_NE(load_error("[edge_standstill]", "[edge_standstill").find(".toml:"), std::string::npos);
  EXPECT_THROW(load_edge_thresholds("/nonexistent/edge.toml"), std::runtime_error);
}
