// mpo calibrate: the magnetometer's hard- and soft-iron ellipsoid fit and/or the paper's
// swing calibration (eq. 78-81) from a log, written into a copy of a configuration.
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

#include <toml++/toml.h>

#include "commands.hpp"
#include "model/config/checked_config_file.hpp"
#include "log_source.hpp"
#include "model/calibration/ellipsoid_fit.hpp"
#include "model/calibration/swing_fit.hpp"
#include "model/config/config.hpp"
#include "model/io/atomic_file.hpp"
#include "model/log/quantize.hpp"
#include "model/measurements/body_inputs.hpp"

namespace mpo::cli {

namespace {

struct CalibrateArgs {
  std::string config;
  std::string log;
  std::string out;
  std::string fit = "ellipsoid";
  std::string name;  // empty: the output file's stem
  double field_ut = 0.0;
  CLI::Option* field_option = nullptr;
};

struct Results {
  std::optional<EllipsoidFit> ellipsoid;
  std::optional<SwingFit> swing;
};

bool saturated(const int16_t counts[3], const TriadSpec& spec) {
  for (int i = 0; i < 3; ++i)
    if (counts[i] <= spec.min_count || counts[i] >= spec.max_count) return true;
  return false;
}

// The fit reads the magnetometer as the sensor delivers it (counts * lsb, sensor frame):
// any calibration already in the configuration is replaced, not stacked. A clipped
// sample is not on the ellipsoid and is left out.
std::vector<Vec3> raw_mag(const QuantizedLog& q, const SensorSpec& sensor) {
  std::vector<Vec3> m;
  for (const SensorCounts& c : q.inputs)
    if (c.mag_valid && !saturated(c.mag, sensor.mag)) m.push_back(counts_to_si(c.mag, sensor.mag));
  return m;
}

void print_ellipsoid(const EllipsoidFit& f) {
  const OrientationCoverage& c = f.coverage;
  std::cout << std::fixed << std::setprecision(4) << "ellipsoid fit (m_cal = S (m_raw - b)), " << f.iterations
            << " Ipopt iterations\n"
            << "  offset b [uT]: " << f.offset.transpose() << "\n"
            << "  soft iron S:   " << f.soft_iron.row(0) << "\n"
            << "                 " << f.soft_iron.row(1) << "\n"
            << "                 " << f.soft_iron.row(2) << "\n"
            << "  field F [uT]:  " << f.field_ut << (f.field_given ? " (given)" : " (fitted, det S = 1)") << "\n"
            << "  residual RMS:  " << f.residual_rms_ut << " uT, cond(S) " << f.condition << "\n"
            << "  coverage:      " << c.samples << " samples, spread " << c.spread_ut << " uT, "
            << c.out_of_plane_deg << " deg out of the plane normal to [" << c.plane_normal.transpose()
            << "] (45 = a full sphere)\n";
}

void print_swing(const SwingFit& f) {
  const SwingCoefficients& k = f.coefficients;
  std::cout << std::fixed << std::setprecision(4) << "swing fit (eq. 78-81) against GPS course, " << f.pairs
            << " fixes\n"
            << "  A..E [deg]:    " << k.A / kDegToRad << " " << k.B / kDegToRad << " " << k.C / kDegToRad << " "
            << k.D / kDegToRad << " " << k.E / kDegToRad << "\n"
            << "  heading RMS:   " << f.rms_before_rad / kDegToRad << " deg before, " << f.rms_after_rad / kDegToRad
            << " deg after\n";
}

Results run_fits(const CalibrateArgs& args, EstimatorConfig config) {
  const Log log = load_log(LogRequest{args.log, config.sample_rate_hz, 1, CsvReadOptions{}});
  const QuantizedLog q = quantize(log, config.sensor);
  Results r;
  if (args.fit != "swing") {
    EllipsoidFitOptions options;
    if (args.field_option->count() > 0) options.field_ut = args.field_ut;
    r.ellipsoid = fit_ellipsoid(raw_mag(q, config.sensor), options);
    config.magnetometer.offset = r.ellipsoid->offset;
    config.magnetometer.soft_iron = r.ellipsoid->soft_iron;
  }
  if (args.fit != "ellipsoid") r.swing = fit_swing(q, config);  // on the calibrated field
  return r;
}

toml::array toml_vector(const Vec3& v) { return toml::array{v.x(), v.y(), v.z()}; }

toml::table& table_in(toml::table& doc, const char* key) {
  if (!doc.contains(key) || !doc[key].is_table()) doc.insert_or_assign(key, toml::table{});
  return *doc[key].as_table();
}

// A profile path is relative to the file that names it: re-aim it from the new file's folder.
void keep_profile_valid(toml::table& doc, const EstimatorConfig& config, const std::string& out_path) {
  toml::node* fixed = doc.get("fixed_point");
  if (fixed == nullptr || !fixed->is_table() || !fixed->as_table()->contains("profile")) return;
  const std::filesystem::path folder = std::filesystem::absolute(out_path).parent_path();
  const std::filesystem::path target = std::filesystem::absolute(config.fixed_point.profile_path);
  fixed->as_table()->insert_or_assign("profile", target.lexically_relative(folder).generic_string());
}

// The input file's own table (its `base` stays a preset name, valid from any folder) with
// the fitted keys set.
toml::table calibrated_document(const CalibrateArgs& args, const EstimatorConfig& config, const Results& r) {
  toml::table doc = toml::parse_file(args.config);
  if (r.ellipsoid) {
    const Mat3& s = r.ellipsoid->soft_iron;
    toml::array rows{toml_vector(s.row(0)), toml_vector(s.row(1)), toml_vector(s.row(2))};
    table_in(doc, "magnetometer").insert_or_assign("offset", toml_vector(r.ellipsoid->offset));
    table_in(doc, "magnetometer").insert_or_assign("soft_iron", rows);
  }
  if (r.swing) {
    const SwingCoefficients& k = r.swing->coefficients;
    table_in(doc, "measurement").insert_or_assign("swing", toml::array{k.A, k.B, k.C, k.D, k.E});
  }
  keep_profile_valid(doc, config, args.out);
  // A configuration is named by its file (`mpo generate` writes generated/<name>/), as `mpo tune` does.
  doc.insert_or_assign("name", args.name.empty() ? std::filesystem::path(args.out).stem().string() : args.name);
  return doc;
}

std::string output_text(const CalibrateArgs& args, const toml::table& doc) {
  std::ostringstream os;
  os << "# Written by `mpo calibrate --fit " << args.fit << "` from the configuration " << args.config
     << "\n# and the log " << args.log
     << ". The [magnetometer] table (hard and soft iron) and/or measurement.swing are\n"
        "# the fitted values; everything else is the input file, re-serialized (its comments are not kept).\n\n"
     << doc << "\n";
  return os.str();
}

void execute(const CalibrateArgs& args) {
  const EstimatorConfig config = load_config(args.config);
  const Results r = run_fits(args, config);
  if (r.ellipsoid) print_ellipsoid(*r.ellipsoid);
  if (r.swing) print_swing(*r.swing);
  write_checked_config(args.out, output_text(args, calibrated_document(args, config, r)));
  std::cout << "wrote " << args.out << "\n";
}

}  // namespace

void add_calibrate_command(CLI::App& app) {
  auto args = std::make_shared<CalibrateArgs>();
  CLI::App* cmd =
      app.add_subcommand("calibrate", "fit the magnetometer's hard and soft iron and/or the swing calibration from a log");
  cmd->add_option("--config", args->config, "configuration TOML to start from")->required()->check(CLI::ExistingFile);
  cmd->add_option("--log", args->log, "log: a CSV file, a BROAD .hdf5 trial or a scenario name")->required();
  cmd->add_option("--out", args->out, "calibrated configuration TOML to write")->required();
  cmd->add_option("--fit", args->fit, "ellipsoid (hard and soft iron), swing (eq. 78-81 against GPS course) or both")
      ->check(CLI::IsMember({"ellipsoid", "swing", "both"}))
      ->capture_default_str();
  args->field_option = cmd->add_option("--field-ut", args->field_ut, "local field magnitude in uT (default: fitted)")
                           ->check(CLI::PositiveNumber);
  cmd->add_option("--name", args->name, "its name (default: the file's stem)");
  cmd->callback([args] { execute(*args); });
}

}  // namespace mpo::cli
