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

#include "direct_step.hpp"
#include "estimators.hpp"
#include "model/simulator/scenario.hpp"
#include "peripherals/firmware_rig.hpp"

namespace {

using mpo::QuantizedLog;
using mpo::sim::FirmwareRun;

struct Entry {
  const char* name;
  FirmwareRun (*firmware)(const QuantizedLog&, const mpo::sim::FirmwareRunOptions&);
  std::vector<std::vector<int32_t>> (*direct)(const QuantizedLog&, const FirmwareRun&, const std::set<std::size_t>&);
  int (*attitude_q)(unsigned);
};

#define MPO_GENERATED_CONFIGURATION(name)                                                         \
  {#name, &mpo::sim::run_firmware<name##_estimator>, &mpo::sim::fil::direct_attitudes<name##_estimator>, \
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
  const std::vector<std::vector<int32_t>> direct = e->direct(log, run, {});
  std::string first;
  EXPECT_EQ(mpo::sim::fil::telemetry_mismatches(run, direct, e->attitude_q, &first), 0u)
      << name << " on " << scenario << ": " << first;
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
