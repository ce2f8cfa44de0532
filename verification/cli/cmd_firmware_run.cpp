// mpo firmware-run --config C --log L [--out FILE] [--gps-baud B] [--telemetry-baud B]:
// the whole firmware loop (target/loop/ and its drivers) on the simulated peripherals of
// verification/peripherals/, fed from a log, and its telemetry decoded (issue 5).
#ifdef MPO_HAVE_GENERATED
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

#include "backtoback/configuration_catalog.hpp"
#include "backtoback/log_catalog.hpp"
#include "commands.hpp"
#include "model/config/config.hpp"
#include "model/io/atomic_file.hpp"
#include "model/log/quantize.hpp"
#include "peripherals/firmware_dispatch.hpp"
#include "telemetry/telemetry_csv.hpp"

namespace mpo::cli {

namespace {

struct FirmwareRunArgs {
  std::string config;
  std::string log;
  std::string out;
  uint32_t gps_baud = 4800;
  uint32_t telemetry_baud = 115200;
};

void write_telemetry_csv(const std::string& path, const std::string& config, const sim::FirmwareRun& run) {
  write_file_atomically(path, [&](std::ostream& out) {
    verify::TelemetryCsvWriter csv(out, [&config](unsigned k) { return sim::firmware_attitude_q(config, k); });
    for (const mpo_fw::TelemetryFrame& f : run.frames) csv.write(f);
    csv.finish();
  });
}

void run(const FirmwareRunArgs& a) {
  const EstimatorConfig config = load_config(verify::config_path(verify::catalog_paths(MPO_SOURCE_DIR), a.config));
  sim::check_firmware_board(a.config);  // before the log is simulated at another board's rate
  const verify::LoadedLog loaded = verify::load_log(a.log, config.sample_rate_hz, 0.0);
  if (!verify::rate_matches(loaded.log, config.sample_rate_hz))
    throw std::runtime_error("firmware-run: the log " + a.log + " is not at the configuration's " +
                             std::to_string(config.sample_rate_hz) + " Hz");
  const QuantizedLog log = quantize(loaded.log, config.sensor);
  sim::FirmwareRunOptions o;
  o.gps_baud = a.gps_baud;
  o.telemetry_baud = a.telemetry_baud;
  const sim::FirmwareRun r = sim::run_firmware_by_name(a.config, log, o);
  const verify::TelemetryRejections& t = r.telemetry_rejections;
  std::cout << "mpo firmware-run: " << a.config << " on " << log.name << ", " << log.inputs.size() << " samples\n"
            << "  telemetry frames decoded " << r.frames.size() << ", rejected " << t.rejected_frames()
            << " (bad CRC " << t.bad_crc << ", truncated " << t.truncated << "), dropped by the firmware "
            << r.telemetry_dropped << "\n"
            << "  IMU reads " << r.imu.reads << ", good " << r.imu.good << "; IMU boot " << (r.imu_booted ? "ok" : "FAILED")
            << "\n  GPS fixes sent " << r.fix_arrival_us.size() << ", accepted RMC " << r.nmea.fixes_rmc << "\n"
            << "  watchdog resets " << r.watchdog_resets << ", missed timer periods " << r.missed_periods << "\n"
            << "  step cycles: 0 on the host (the simulated timer does not run during the step); on the chip they are "
               "CPU Timer 0 counts\n";
  if (!a.out.empty()) {
    write_telemetry_csv(a.out, a.config, r);
    std::cout << "  telemetry: " << a.out << "\n";
  }
}

}  // namespace

void add_firmware_run_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("firmware-run", "run the whole firmware loop on a log against simulated peripherals");
  auto a = std::make_shared<FirmwareRunArgs>();
  cmd->add_option("--config", a->config, "a compiled-in configuration name (codegen/configs/<name>.toml)")->required();
  cmd->add_option("--log", a->log, "a scenario name or a CSV log at the configuration's rate")->required();
  cmd->add_option("--out", a->out, "write the decoded telemetry as CSV");
  cmd->add_option("--gps-baud", a->gps_baud, "the GPS line's baud (default 4800)");
  cmd->add_option("--telemetry-baud", a->telemetry_baud, "the telemetry line's baud (default 115200)");
  cmd->callback([a] { run(*a); });
}

}  // namespace mpo::cli

#endif  // MPO_HAVE_GENERATED
