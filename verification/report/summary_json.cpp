#include "report/summary_json.hpp"

#include <cmath>

#include "report/verdicts.hpp"

namespace mpo::report {
namespace {

using nlohmann::json;
const char* const kAngles[3] = {"roll", "pitch", "heading"};
const char* const kImplementations[verify::kImplementations] = {"reference", "bit_true", "generated"};

// JSON has no NaN or infinity: those become null.
json number(double value) { return std::isfinite(value) ? json(value) : json(nullptr); }

json configuration_json(const verify::ConfigurationInfo& c) {
  json operations = json::object();
  for (const auto& [op, count] : c.operations) operations[op] = count;
  return {{"name", c.name}, {"estimator", c.estimator}, {"form", c.form},
          {"sample_rate_hz", number(c.sample_rate_hz)}, {"config_hash", c.config_hash},
          {"source_file", c.source_file}, {"floors_apply", c.floors_apply}, {"operations", operations},
          {"operations_total", c.operations_total}, {"f28335_cycles", number(c.f28335_cycles)},
          {"f28335_budget_share", number(c.f28335_budget_share)}, {"state_words32", c.state_words32},
          {"counter_words16", c.counter_words16}, {"constant_words32", c.constant_words32},
          {"host_state_bytes", c.host_state_bytes}};
}

json log_json(const verify::LogInfo& l) {
  return {{"name", l.name}, {"kind", l.kind}, {"path", l.path}, {"size_bytes", l.size_bytes},
          {"sha256", l.sha256}, {"duration_s", number(l.duration_s)}, {"samples", l.samples},
          {"sample_rate_hz", number(l.sample_rate_hz)}, {"has_truth", l.has_truth},
          {"has_movement", l.has_movement}, {"description", l.description}};
}

json angle_stats_json(const AngleErrorStats& s) {
  return {{"mean_deg", number(s.mean_deg)}, {"sd_deg", number(s.sd_deg)}, {"rms_deg", number(s.rms_deg)},
          {"max_abs_deg", number(s.max_abs_deg)}};
}

json paper_json(const std::optional<PaperErrorTable>& t) {
  if (!t) return nullptr;
  return {{"roll", angle_stats_json(t->roll)}, {"pitch", angle_stats_json(t->pitch)},
          {"heading", angle_stats_json(t->heading)}, {"samples", t->samples}};
}

json broad_json(const std::optional<BroadErrors>& b) {
  if (!b) return nullptr;
  return {{"total_rmse_deg", number(b->total_rmse_deg)}, {"heading_rmse_deg", number(b->heading_rmse_deg)},
          {"inclination_rmse_deg", number(b->inclination_rmse_deg)}, {"samples", b->samples}};
}

json signal_json(const verify::SignalHeadroom& s) {
  return {{"name", s.name}, {"is_state", s.is_state}, {"fraction_bits", s.fraction_bits},
          {"format_max", number(s.format_max)}, {"range_bound", number(s.range_bound)},
          {"max_abs_seen", number(s.max_abs_seen)}, {"headroom_bits", number(s.headroom_bits)},
          {"saturations", s.saturations}};
}

json quantization_json(const verify::RunResult& r) {
  json q = json::object();
  for (int a = 0; a < 3; ++a) q[kAngles[a]] = {{"max_abs_deg", number(r.angle[a].max_abs_deg)}, {"rms_deg", number(r.angle[a].rms_deg)}};
  q["rotation_max_deg"] = number(r.rotation_max_deg);
  q["rotation_rms_deg"] = number(r.rotation_rms_deg);
  return q;
}

json implementations_json(const verify::RunResult& r) {
  json out = json::object();
  for (int i = 0; i < verify::kImplementations; ++i)
    out[kImplementations[i]] = {{"seconds", number(r.seconds[i])}, {"samples_per_second", number(r.samples_per_second[i])}};
  return out;
}

// Issue 17: the reference's own sensitivity, its pitch, and why the floors only warn.
void add_conditioning(json& out, const verify::RunResult& r, const FloorConditions& f) {
  const auto& s = r.reference_sensitivity;
  out["reference_sensitivity"] = {{"rotation_max_deg", number(s.rotation_max_deg)},
                                  {"rotation_rms_deg", number(s.rotation_rms_deg)}, {"seconds", number(s.seconds)}};
  out["reference_pitch_max_abs_deg"] = number(r.reference_pitch_max_abs_deg);
  out["ill_conditioned"] = !f.ill_conditioned.empty();
  out["outside_euler_envelope"] = !f.outside_envelope.empty();
  json reasons = json::array();
  for (const std::string* reason : {&f.ill_conditioned, &f.outside_envelope})
    if (!reason->empty()) reasons.push_back(*reason);
  out["floors_warn_only_because"] = reasons;
}

json run_json(const verify::RunResult& r, const FloorConditions& conditions) {
  json signals = json::array(), expectations = json::array();
  for (const auto& s : r.signals) signals.push_back(signal_json(s));
  for (const auto& e : r.expectations) expectations.push_back({{"name", e.name}, {"holds", e.holds}, {"measured", e.measured}, {"accuracy", e.accuracy}});
  json out = {{"configuration", r.configuration}, {"log", r.log}, {"samples", r.samples}, {"bit_exact", r.bit_exact},
          {"first_mismatch_sample", r.first_mismatch_sample < 0 ? json(nullptr) : json(r.first_mismatch_sample)},
          {"mismatch_signal", r.mismatch_signal}, {"mismatch_message", r.mismatch_message},
          {"quantization", quantization_json(r)}, {"saturations", r.saturations},
          {"unexpected_overflows", r.unexpected_overflows}, {"finite", r.finite},
          {"out_of_range_signals", r.out_of_range_signals}, {"signals", signals},
          {"paper_reference", paper_json(r.paper_reference)}, {"paper_fixed", paper_json(r.paper_fixed)},
          {"broad_reference", broad_json(r.broad_reference)}, {"broad_fixed", broad_json(r.broad_fixed)},
          {"spectral_radius", {{"min", number(r.spectral_radius_min)}, {"median", number(r.spectral_radius_median)},
                               {"max", number(r.spectral_radius_max)}}},
          {"implementations", implementations_json(r)}, {"expectations", expectations}};
  add_conditioning(out, r, conditions);
  return out;
}

json check_json(const verify::Check& c) {
  return {{"name", c.name}, {"configuration", c.configuration}, {"log", c.log}, {"verdict", verdict_name(c.verdict)},
          {"value", number(c.value)}, {"warn_above", number(c.warn_above)}, {"fail_above", number(c.fail_above)},
          {"detail", c.detail}};
}

json provenance_json(const Provenance& p) {
  json hashes = json::object(), versions = json::object(), logs = json::array();
  for (const auto& [name, hash] : p.configuration_hashes) hashes[name] = hash;
  for (const auto& [name, version] : p.versions) versions[name] = version;
  for (const auto& l : p.logs)
    logs.push_back({{"name", l.name}, {"kind", l.kind}, {"path", l.path}, {"size_bytes", l.size_bytes}, {"sha256", l.sha256}});
  return {{"source_dir", p.source_dir}, {"git_revision", p.git_revision},
          {"git_dirty", p.git_dirty ? json(*p.git_dirty) : json(nullptr)}, {"configuration_hashes", hashes},
          {"versions", versions}, {"logs", logs}, {"thresholds_file", p.thresholds_file},
          {"thresholds_sha256", p.thresholds_sha256}, {"date_utc", p.date_utc}, {"host", p.host}};
}

json counts_json(const std::vector<verify::Check>& checks) {
  json counts = {{"pass", 0}, {"warn", 0}, {"fail", 0}};
  for (const auto& c : checks) counts[verdict_name(c.verdict)] = counts[verdict_name(c.verdict)].get<int>() + 1;
  return counts;
}

}  // namespace

nlohmann::json summary_json(const verify::VerifyRun& run, const std::vector<verify::Check>& checks,
                            const Thresholds& thresholds, const Provenance& provenance) {
  json configurations = json::array(), logs = json::array(), runs = json::array(), check_list = json::array();
  json bit_exact = json::object();
  for (const auto& c : run.configurations) configurations.push_back(configuration_json(c));
  for (const auto& l : run.logs) logs.push_back(log_json(l));
  for (const auto& r : run.runs) {
    runs.push_back(run_json(r, floor_conditions(run, r, thresholds)));
    bit_exact[r.configuration][r.log] = r.bit_exact;
  }
  for (const auto& c : checks) check_list.push_back(check_json(c));
  return {{"schema", "mpo-verify-summary"}, {"schema_version", kSummarySchemaVersion},
          {"verdict", verdict_name(overall_verdict(checks))}, {"failing_checks", failing_checks(checks)},
          {"check_counts", counts_json(checks)}, {"wall_seconds", number(run.wall_seconds)},
          {"shortened", run.shortened}, {"configurations", configurations}, {"logs", logs}, {"runs", runs},
          {"bit_exact", bit_exact}, {"checks", check_list}, {"provenance", provenance_json(provenance)}};
}

}  // namespace mpo::report
