// Firmware in the loop (issue 5): for every committed 50 Hz configuration, on both
// full-length synthetic field tests, the whole firmware (target/loop/ with the unchanged
// drivers) runs on the simulated peripherals, and the attitude in its decoded telemetry
// equals, bit for bit at every sample, the generated step called directly on the same raw
// counts and the same GPS fixes at the same samples. The direct side builds its GPS inputs
// from the line's timing (a fix is new in the first sample processed after its last octet
// arrived) and the log's fix values, not from anything the firmware reports.
#include <gtest/gtest.h>

#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "generated_includes.inc"
#include "model/simulator/scenario.hpp"
#include "peripherals/firmware_rig.hpp"
#include "target/loop/generated_estimator.hpp"

#define MPO_GENERATED_CONFIGURATION(name) MPO_FIRMWARE_ESTIMATOR(name##_estimator, name)
#include "generated_configurations.inc"
#undef MPO_GENERATED_CONFIGURATION

namespace {

using mpo::QuantizedLog;
using mpo::sim::FirmwareRun;

// The step called directly; returns every sample's attitude words.
template <class E>
std::vector<std::vector<int32_t>> direct_attitudes(const QuantizedLog& log, const FirmwareRun& run) {
  std::vector<std::size_t> fresh_fix(log.inputs.size(), SIZE_MAX);  // sample -> index into the fixes
  std::size_t k = 0;
  for (std::size_t i = 0; i < run.fix_arrival_us.size(); ++i) {
    while (k < run.sample_us.size() && run.sample_us[k] < run.fix_arrival_us[i]) ++k;
    if (k < fresh_fix.size()) fresh_fix[k] = i;
  }
  typename E::State state;
  typename E::Inputs in;
  std::memset(&in, 0, sizeof in);
  in.gps.age_samples = 0xFFFF;
  const auto imu = [&](std::size_t s) {
    for (int a = 0; a < 3; ++a) {
      in.gyro[a] = log.inputs[s].gyro[a];
      in.accel[a] = log.inputs[s].accel[a];
      in.mag[a] = log.inputs[s].mag[a];
    }
    in.gyro_valid = in.accel_valid = in.mag_valid = true;
  };
  imu(0);
  E::init(&state, &in);
  std::vector<std::vector<int32_t>> out;
  typename E::Outputs o;
  for (std::size_t s = 0; s < log.inputs.size(); ++s) {
    imu(s);
    if (fresh_fix[s] != SIZE_MAX) {
      const mpo::GpsFixCounts& f = log.inputs[run.fix_log_sample[fresh_fix[s]]].gps;
      in.gps.valid = f.valid;
      in.gps.is_new = true;
      in.gps.speed_centiknots = f.speed_centiknots;
      in.gps.course_centideg = f.course_centideg;
      in.gps.age_samples = 0;
    } else {
      in.gps.is_new = false;
      if (in.gps.age_samples != 0xFFFF && in.gps.age_samples < 0xFFFE) ++in.gps.age_samples;
    }
    E::step(&state, &in, &o);
    out.emplace_back(o.attitude, o.attitude + E::attitude_words());
  }
  return out;
}

struct Entry {
  const char* name;
  FirmwareRun (*firmware)(const QuantizedLog&, const mpo::sim::FirmwareRunOptions&);
  std::vector<std::vector<int32_t>> (*direct)(const QuantizedLog&, const FirmwareRun&);
  int (*attitude_q)(unsigned);
};

#define MPO_GENERATED_CONFIGURATION(name)                                                         \
  {#name, &mpo::sim::run_firmware<name##_estimator>, &direct_attitudes<name##_estimator>, \
   &name##_estimator::attitude_q},
const Entry kEntries[] = {
#include "generated_configurations.inc"
};
#undef MPO_GENERATED_CONFIGURATION

const QuantizedLog& field_test(const std::string& scenario, const mpo::SensorSpec& sensor) {
  static std::map<std::string, QuantizedLog> logs;  // one per scenario and sensor name
  const std::string key = scenario + "/" + sensor.name;
  auto it = logs.find(key);
  if (it == logs.end()) {
    mpo::ScenarioOptions o;
    o.name = scenario;  // full length: 1800 s (uav), 1200 s (ground)
    o.sample_rate_hz = 50.0;
    it = logs.emplace(key, mpo::quantize(mpo::simulate(o), sensor)).first;
  }
  return it->second;
}

class FirmwareInTheLoop : public ::testing::TestWithParam<std::tuple<std::string, std::string>> {};

TEST_P(FirmwareInTheLoop, TelemetryAttitudeEqualsTheGeneratedStep) {
  const auto& [name, scenario] = GetParam();
  const Entry* e = nullptr;
  for (const Entry& x : kEntries)
    if (name == x.name) e = &x;
  ASSERT_NE(e, nullptr);
  const mpo::EstimatorConfig config = mpo::load_config(std::string(MPO_SOURCE_DIR) + "/codegen/configs/" + name + ".toml");
  const QuantizedLog& log = field_test(scenario, config.sensor);
  const FirmwareRun run = e->firmware(log, {});
  EXPECT_TRUE(run.imu_booted);
  EXPECT_EQ(run.watchdog_resets, 0u);
  EXPECT_EQ(run.telemetry_dropped, 0u);
  EXPECT_EQ(run.telemetry_rejections.rejected_frames(), 0u);
  EXPECT_EQ(run.imu.good, run.imu.reads) << "rejected IMU samples: no new data " << run.imu.no_new_data << ", alarms "
                                        << run.imu.error_alarms << ", SPI timeouts " << run.imu.spi_timeouts << ", bus "
                                        << run.imu.bus_all_ones + run.imu.bus_all_zeros << ", implausible " << run.imu.implausible;
  ASSERT_EQ(run.frames.size(), log.inputs.size());
  EXPECT_EQ(run.nmea.fixes_rmc, run.fix_arrival_us.size());
  EXPECT_GT(run.fix_arrival_us.size(), 100u);
  const std::vector<std::vector<int32_t>> direct = e->direct(log, run);
  std::size_t mismatches = 0;
  for (std::size_t k = 0; k < direct.size() && mismatches < 5; ++k) {
    const mpo_fw::TelemetryFrame& f = run.frames[k];
    ASSERT_EQ(f.sequence, static_cast<uint16_t>(k));
    for (std::size_t j = 0; j < direct[k].size(); ++j) {
      const int32_t word = f.attitude[j] >> (f.fraction_bits - e->attitude_q(static_cast<unsigned>(j)));
      if (word != direct[k][j]) {
        ++mismatches;
        ADD_FAILURE() << name << " on " << scenario << ": sample " << k << " word " << j << ": telemetry " << word
                      << ", direct step " << direct[k][j];
      }
    }
  }
  EXPECT_EQ(mismatches, 0u);
}

std::vector<std::tuple<std::string, std::string>> fifty_hertz_runs() {
  std::vector<std::tuple<std::string, std::string>> runs;
  for (const Entry& e : kEntries) {
    const std::string name = e.name;
    if (name.size() > 6 && name.compare(name.size() - 6, 6, "_broad") == 0) continue;  // 285.714 Hz
    for (const char* s : {"uav", "ground"}) runs.emplace_back(name, s);
  }
  return runs;
}

INSTANTIATE_TEST_SUITE_P(Committed, FirmwareInTheLoop, ::testing::ValuesIn(fifty_hertz_runs()),
                         [](const ::testing::TestParamInfo<FirmwareInTheLoop::ParamType>& param) {
                           return std::get<0>(param.param) + "_" + std::get<1>(param.param);
                         });

}  // namespace
