#include "fixture.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace mpo::report::test {
namespace {

verify::ConfigurationInfo configuration(const std::string& name, const std::string& estimator, const std::string& form,
                                        bool floors) {
  verify::ConfigurationInfo c;
  c.name = name;
  c.estimator = estimator;
  c.form = form;
  c.sample_rate_hz = 100;
  c.config_hash = "0123456789abcdef";
  c.source_file = "codegen/configs/" + name + ".toml";
  c.floors_apply = floors;
  c.operations = {{"mul", 139}, {"add", 200}};
  c.operations_total = 339;
  c.f28335_cycles = 28175;
  c.f28335_budget_share = 0.0188;
  c.state_words32 = 40;
  return c;
}

verify::LogInfo log(const std::string& name, const std::string& kind, const std::string& description) {
  verify::LogInfo l;
  l.name = name;
  l.kind = kind;
  l.sha256 = std::string(64, 'a');
  l.duration_s = 20;
  l.samples = 2000;
  l.sample_rate_hz = 100;
  l.has_truth = true;
  l.description = description;
  return l;
}

verify::AttitudeSeries series() {
  verify::AttitudeSeries s;
  for (int i = 0; i < 200; ++i) {
    const double t = 0.1 * i;
    s.time_s.push_back(t);
    for (int a = 0; a < 3; ++a) {
      const double truth = 20 * std::sin(0.3 * t + a);
      s.truth[a].push_back(truth);
      s.reference[a].push_back(truth + 0.5 * std::sin(t));
      s.fixed[a].push_back(truth + 0.5 * std::sin(t) + 0.003 * std::cos(2 * t));
      s.fixed_minus_double[a].push_back(0.003 * std::cos(2 * t));
    }
  }
  return s;
}

std::vector<verify::SignalHeadroom> signals() {
  std::vector<verify::SignalHeadroom> out;
  for (int i = 0; i < 6; ++i) {
    verify::SignalHeadroom s;
    s.name = i < 2 ? "state q" + std::to_string(i) : "dot " + std::to_string(i);
    s.is_state = i < 2;
    s.fraction_bits = 29;
    s.format_max = 4;
    s.range_bound = 2;
    s.max_abs_seen = 4.0 / (1 << i);
    s.headroom_bits = i;
    out.push_back(s);
  }
  return out;
}

verify::RunResult run(const std::string& configuration_name, const std::string& log_name, bool broad) {
  verify::RunResult r;
  r.configuration = configuration_name;
  r.log = log_name;
  r.samples = 2000;
  r.bit_exact = true;
  for (auto& a : r.angle) a = {0.004, 0.0008};
  r.rotation_max_deg = 0.005;
  r.rotation_rms_deg = 0.001;
  r.signals = signals();
  const AngleErrorStats stats{0.1, 0.4, 0.41, 1.2};
  r.paper_reference = r.paper_fixed = PaperErrorTable{stats, stats, stats, 2000};
  if (broad) r.broad_reference = r.broad_fixed = BroadErrors{2.5, 2.0, 1.1, 1800};
  r.spectral_radius_min = 0.90;
  r.spectral_radius_median = 0.95;
  r.spectral_radius_max = 0.99;
  for (int i = 0; i < verify::kImplementations; ++i) r.seconds[i] = 0.01 * (i + 1), r.samples_per_second[i] = 2000 / r.seconds[i];
  r.series = series();
  return r;
}

}  // namespace

verify::VerifyRun make_fixture() {
  verify::VerifyRun v;
  v.configurations = {configuration("mpo_quat_test_tuned", "mpo", "quat", true),
                      configuration("ekf_euler_test", "ekf", "euler", false)};
  v.logs = {log("uav", "scenario", "fixed-wing UAV <simulated> & \"windy\""),
            log("02_undisturbed_slow_rotation_B", "broad", "BROAD trial 2")};
  for (const auto& c : v.configurations)
    for (const auto& l : v.logs) v.runs.push_back(run(c.name, l.name, l.kind == "broad"));
  auto& mismatch = v.runs[2];  // ekf_euler_test on uav
  mismatch.bit_exact = false;
  mismatch.first_mismatch_sample = 17;
  mismatch.mismatch_signal = "state phi";
  mismatch.mismatch_message = "ekf_euler_test / uav: sample 17, state phi: generated 0x00001234 (1.0e-5) vs bit-true 0x00001235 (1.1e-5)";
  // mpo_quat_test_tuned on the BROAD trial: above the 0.01 deg floor, as a rotation.
  v.runs[1].angle[2].max_abs_deg = v.runs[1].rotation_max_deg = 0.02;
  v.runs[3].saturations = 3;  // ekf_euler_test on BROAD: a paper preset, so only a warning
  v.runs[3].signals[3].saturations = 3;
  v.wall_seconds = 1.5;
  return v;
}

}  // namespace mpo::report::test
