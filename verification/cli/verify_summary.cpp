#ifdef MPO_HAVE_GENERATED
#include "verify_summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "plot/renderer.hpp"
#include "report/junit_xml.hpp"
#include "report/lookup.hpp"
#include "report/provenance.hpp"
#include "report/thresholds.hpp"
#include "report/verdicts.hpp"
#include "report/write_report.hpp"

namespace mpo::cli {

namespace {

std::string format(const char* f, double v) {
  char b[96];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

double median(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

void print_counts(const verify::VerifyRun& run, std::ostream& out) {
  std::size_t samples = 0, exact = 0;
  for (const auto& r : run.runs) samples += r.samples, exact += r.bit_exact ? 1 : 0;
  out << "mpo verify: " << run.configurations.size() << " configurations, " << run.logs.size() << " logs, "
      << run.runs.size() << " runs, " << format("%.2f M samples", static_cast<double>(samples) / 1e6)
      << format(" in %.1f s", run.wall_seconds) << (run.shortened ? " (shortened logs)" : "") << "\n";
  out << "  bit-exact (generated code = bit-true model, every word of every sample): " << exact << "/" << run.runs.size()
      << " runs\n";
}

// Issue 17: the floors judge the rotation; the runs whose floors only warn (outside the
// Euler envelope, ill-conditioned) are listed with their reasons and left out of the worst.
void print_quantization(const verify::VerifyRun& run, const report::Thresholds& t, std::ostream& out) {
  double worst_max = 0, worst_rms = 0, worst_sensitivity = 0;
  std::string where_max, where_sensitivity;
  std::uint64_t floor_saturations = 0, other_saturations = 0;
  std::vector<std::string> warn_only;
  for (const auto& r : run.runs) {
    const bool floors = report::floors_apply(run, r, t);
    (floors ? floor_saturations : other_saturations) += r.saturations;
    if (r.reference_sensitivity.rotation_max_deg > worst_sensitivity)
      worst_sensitivity = r.reference_sensitivity.rotation_max_deg, where_sensitivity = r.configuration + " on " + r.log;
    if (!floors) continue;
    const report::FloorConditions f = report::floor_conditions(run, r, t);
    for (const std::string* reason : {&f.outside_envelope, &f.ill_conditioned})
      if (!reason->empty()) warn_only.push_back(r.configuration + " on " + r.log + ": " + *reason);
    if (!f.outside_envelope.empty() || !f.ill_conditioned.empty()) continue;
    if (t.known_failure(r.configuration, r.log, "quantization_max") || t.known_failure(r.configuration, r.log, "saturations"))
      continue;
    if (r.rotation_max_deg > worst_max) worst_max = r.rotation_max_deg, where_max = r.configuration + " on " + r.log;
    worst_rms = std::max(worst_rms, r.rotation_rms_deg);
  }
  out << "  fixed - double as a rotation, worst over the runs with floors (tuned and BROAD configurations on field tests "
         "and BROAD): "
      << format("max %.2e deg", worst_max) << format(", RMS %.2e deg", worst_rms)
      << (where_max.empty() ? "" : " (max: " + where_max + ")") << "\n";
  out << "  reference sensitivity (the double reference under +-1 LSB of its state words), largest: "
      << format("%.2e deg", worst_sensitivity) << (where_sensitivity.empty() ? "" : " (" + where_sensitivity + ")") << "\n";
  if (!warn_only.empty()) out << "  floors warn only on " << warn_only.size() << " run(s):\n";
  for (const std::string& line : warn_only) out << "    " << line << "\n";
  out << "  saturations: " << floor_saturations << " on the runs with floors, " << other_saturations
      << " elsewhere (paper presets, edge scenarios)\n";
}

void print_expectations_and_speed(const verify::VerifyRun& run, std::ostream& out) {
  std::size_t held = 0, total = 0;
  std::vector<double> speed[verify::kImplementations];
  for (const auto& r : run.runs) {
    for (const auto& e : r.expectations) total += 1, held += e.holds ? 1 : 0;
    for (int i = 0; i < verify::kImplementations; ++i) speed[i].push_back(r.samples_per_second[i]);
  }
  if (run.shortened)
    out << "  edge-scenario expectations: not evaluated on shortened logs (their events lie beyond the cut)\n";
  else
    out << "  edge-scenario expectations: " << held << "/" << total << " hold\n";
  out << "  samples/s per run (median): reference " << format("%.0f", median(speed[0])) << ", bit-true "
      << format("%.0f", median(speed[1])) << ", generated " << format("%.0f", median(speed[2])) << "\n";
}

void print_broad(const verify::VerifyRun& run, std::ostream& out) {
  std::map<std::string, std::pair<double, int>> by_configuration;
  for (const auto& r : run.runs)
    if (const verify::LogInfo* l = report::find_log_info(run, r.log);
        l && l->kind == "broad" && r.broad_fixed && std::isfinite(r.broad_fixed->total_rmse_deg)) {
      auto& [sum, n] = by_configuration[r.configuration];
      sum += r.broad_fixed->total_rmse_deg, ++n;
    }
  if (by_configuration.empty()) return;
  out << "  BROAD total RMSE of the fixed-point code, mean over the BROAD trials:";
  for (const auto& [name, v] : by_configuration) out << " " << name << format(" %.2f deg", v.first / v.second);
  out << "\n";
}

}  // namespace

std::vector<std::string> report_and_summarize(const verify::VerifyRun& run, const report::Thresholds& thresholds,
                                              const VerifyOutputs& outputs, std::ostream& out) {
  const std::string& report_dir = outputs.report_dir;
  const std::vector<verify::Check> checks = report::evaluate_checks(run, thresholds);
  print_counts(run, out);
  print_quantization(run, thresholds, out);
  print_expectations_and_speed(run, out);
  print_broad(run, out);
  std::map<verify::Verdict, int> counts;
  for (const auto& c : checks) ++counts[c.verdict];
  const std::vector<std::string> failing = report::failing_checks(checks);
  out << "  checks: " << counts[verify::Verdict::pass] << " pass, " << counts[verify::Verdict::warn] << " warn, "
      << counts[verify::Verdict::fail] << " fail: " << report::verdict_name(report::overall_verdict(checks)) << "\n";
  for (std::size_t i = 0; i < failing.size() && i < 10; ++i) out << "    FAIL " << failing[i] << "\n";
  std::size_t known = 0;
  for (const auto& c : checks) known += c.detail.rfind("known failure (", 0) == 0 ? 1 : 0;
  if (known > 0) out << "    " << known << " warnings are known failures listed in " << thresholds.source << "\n";
  if (failing.size() > 10) out << "    ... and " << failing.size() - 10 << " more (see the report)\n";
  if (!report_dir.empty()) {
    std::unique_ptr<plot::Renderer> renderer = plot::make_renderer();
    const report::Provenance provenance = report::collect_provenance(run, MPO_SOURCE_DIR, thresholds, renderer.get());
    report::write_report(run, checks, thresholds, provenance, report_dir, *renderer);
    out << "  report: " << report_dir << "/index.html (summary.json beside it)\n";
  }
  if (!outputs.junit_file.empty()) {
    report::write_junit(outputs.junit_file, run, checks);
    out << "  JUnit XML: " << outputs.junit_file << "\n";
  }
  return failing;
}

}  // namespace mpo::cli
#endif  // MPO_HAVE_GENERATED
