#include "report/verdicts.hpp"

#include "report/lookup.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace mpo::report {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const char* const kAngles[3] = {"roll", "pitch", "heading"};

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}

// What every check of one run shares.
struct RunContext {
  const verify::RunResult& run;
  bool floors;  // the floors fail here (otherwise they only warn)
  bool tuned;   // a configuration with floors (tuned, BROAD): its accuracy expectations are required
  FloorConditions conditions;
  std::vector<Check>& out;

  void add(const std::string& name, Verdict verdict, double value, const Limit& limit, std::string detail) const {
    out.push_back(Check{name, run.configuration, run.log, verdict, value, limit.warn_above, limit.fail_above,
                        std::move(detail)});
  }
  void boolean(const std::string& name, bool holds, bool required, std::string detail) const {
    const Verdict v = holds ? Verdict::pass : (required ? Verdict::fail : Verdict::warn);
    add(name, v, kNaN, Limit{}, std::move(detail));
  }
  void numeric(const std::string& name, double value, const Limit& limit, bool warn_only, std::string detail) const {
    add(name, judge(value, limit, warn_only), value, limit, std::move(detail));
  }
  // A floor check: it only warns where floors do not apply, or for one of `reasons`.
  void floor(const std::string& name, double value, const Limit& limit, std::string detail,
             const std::vector<const std::string*>& reasons) const {
    bool warn_only = !floors;
    if (!floors) detail += " (floors do not apply: warn only)";
    for (const std::string* reason : reasons)
      if (!reason->empty()) warn_only = true, detail += " (" + *reason + ": warn only)";
    numeric(name, value, limit, warn_only, std::move(detail));
  }
};

// A quantization floor, judged on the rotation angle between the fixed-point and the double
// attitude (issue 17: per-angle differences near the Euler singularity measure the chart,
// not the implementation); the per-angle numbers are named as information.
void quantization(const RunContext& c, const std::string& name, double verify::RunResult::*rotation,
                  double verify::DifferenceStats::*per_angle, const Limit& limit) {
  std::string detail = "rotation " + number(c.run.*rotation) + " deg (per angle: ";
  for (int a = 0; a < 3; ++a) detail += std::string(a ? ", " : "") + kAngles[a] + " " + number(c.run.angle[a].*per_angle);
  detail += " deg)";
  c.floor(name, c.run.*rotation, limit, detail, {&c.conditions.ill_conditioned, &c.conditions.outside_envelope});
}

void accuracy(const RunContext& c, const Thresholds& t) {
  if (c.run.broad_fixed) {
    const double total = c.run.broad_fixed->total_rmse_deg;
    if (!std::isnan(total))
      c.numeric("broad_total_rmse", total, t.broad_total_rmse_deg, true, "fixed point, " + number(total) + " deg");
  } else if (c.run.paper_fixed) {
    const auto& p = *c.run.paper_fixed;
    const double worst = std::max({p.roll.rms_deg, p.pitch.rms_deg, p.heading.rms_deg});
    if (!std::isnan(worst))
      c.numeric("truth_rms", worst, t.truth_rms_deg, true,
                "fixed point: roll " + number(p.roll.rms_deg) + ", pitch " + number(p.pitch.rms_deg) + ", heading " +
                    number(p.heading.rms_deg) + " deg RMS");
  }
}

void run_checks(const RunContext& c, const Thresholds& t) {
  const auto& r = c.run;
  c.boolean("bit_exact", r.bit_exact, t.bit_exact_required,
            r.bit_exact ? "every word equal at every sample" : r.mismatch_message);
  c.boolean("finite", r.finite, t.finite_required, r.finite ? "all finite and in range" : "non-finite or out-of-range value");
  quantization(c, "quantization_max", &verify::RunResult::rotation_max_deg, &verify::DifferenceStats::max_abs_deg,
               t.quantization_max_deg);
  quantization(c, "quantization_rms", &verify::RunResult::rotation_rms_deg, &verify::DifferenceStats::rms_deg,
               t.quantization_rms_deg);
  // Conditioning is about the reference's own path, not about word ranges: only the
  // envelope lets the saturation floor warn.
  c.floor("saturations", static_cast<double>(r.saturations), t.saturations, std::to_string(r.saturations) + " saturations",
          {&c.conditions.outside_envelope});
  c.numeric("unexpected_overflows", r.unexpected_overflows, t.unexpected_overflows, false,
            std::to_string(r.unexpected_overflows) + " unexpected overflows");
  for (const auto& e : r.expectations) {
    const bool required = t.expectations_required && (!e.accuracy || c.tuned);
    c.boolean("expectation: " + e.name, e.holds, required,
              e.measured + (required || e.holds ? "" : " (a paper preset: accuracy warns only)"));
  }
  accuracy(c, t);
}

}  // namespace

FloorConditions floor_conditions(const verify::VerifyRun& v, const verify::RunResult& r, const Thresholds& t) {
  FloorConditions f;
  const verify::ReferenceSensitivityStats& s = r.reference_sensitivity;
  const double max_limit = t.ill_conditioned_share * t.quantization_max_deg.fail_above;
  const double rms_limit = t.ill_conditioned_share * t.quantization_rms_deg.fail_above;
  if (s.rotation_max_deg > max_limit || s.rotation_rms_deg > rms_limit)
    f.ill_conditioned = "ill-conditioned: the double reference itself moves " + number(s.rotation_max_deg) + " deg max, " +
                        number(s.rotation_rms_deg) + " deg RMS under +-1 LSB state perturbations, above " +
                        number(max_limit) + " / " + number(rms_limit) + " deg (" + number(t.ill_conditioned_share) +
                        " of the floors)";
  const auto* config = find_configuration_info(v, r.configuration);
  if (config != nullptr && config->form == "euler" && r.reference_pitch_max_abs_deg > t.euler_pitch_limit_deg)
    f.outside_envelope = "outside the Euler envelope: the reference's pitch reaches " +
                         number(r.reference_pitch_max_abs_deg) + " deg, beyond +-" + number(t.euler_pitch_limit_deg) +
                         " deg";
  return f;
}

bool floors_apply(const verify::VerifyRun& v, const verify::RunResult& r, const Thresholds& t) {
  const auto* config = find_configuration_info(v, r.configuration);
  const auto* log = find_log_info(v, r.log);
  if (config == nullptr || log == nullptr || !config->floors_apply) return false;
  return std::find(t.floor_log_kinds.begin(), t.floor_log_kinds.end(), log->kind) != t.floor_log_kinds.end();
}

Verdict judge(double value, const Limit& limit, bool warn_only) {
  if (std::isnan(value)) return warn_only ? Verdict::warn : Verdict::fail;
  if (value > limit.fail_above) return warn_only ? Verdict::warn : Verdict::fail;
  if (value > limit.warn_above) return Verdict::warn;
  return Verdict::pass;
}

namespace {

// A known failure (thresholds.toml) warns with its reason; one that passes warns too.
void apply_known_failures(std::vector<Check>& checks, const Thresholds& t) {
  for (Check& c : checks) {
    const KnownFailure* k = t.known_failure(c.configuration, c.log, c.name);
    if (!k) continue;
    if (c.verdict == Verdict::fail) {
      c.verdict = Verdict::warn;
      c.detail = "known failure (" + k->reason + "): " + c.detail;
    } else if (c.verdict == Verdict::pass) {
      c.verdict = Verdict::warn;
      c.detail = "listed as a known failure in " + t.source + " but holds: remove it there; " + c.detail;
    }
  }
}

}  // namespace

std::vector<Check> evaluate_checks(const verify::VerifyRun& run, const Thresholds& thresholds) {
  std::vector<Check> checks;
  for (const auto& r : run.runs) {
    const verify::ConfigurationInfo* config = find_configuration_info(run, r.configuration);
    run_checks(RunContext{r, floors_apply(run, r, thresholds), config && config->floors_apply,
                          floor_conditions(run, r, thresholds), checks},
               thresholds);
  }
  apply_known_failures(checks, thresholds);
  return checks;
}

Verdict overall_verdict(const std::vector<Check>& checks) {
  Verdict worst = Verdict::pass;
  for (const auto& c : checks) worst = std::max(worst, c.verdict);
  return worst;
}

const char* verdict_name(Verdict verdict) {
  switch (verdict) {
    case Verdict::pass: return "pass";
    case Verdict::warn: return "warn";
    case Verdict::fail: return "fail";
  }
  return "fail";
}

std::vector<std::string> failing_checks(const std::vector<Check>& checks) {
  std::vector<std::string> lines;
  for (const auto& c : checks) {
    if (c.verdict != Verdict::fail) continue;
    std::string where = c.configuration.empty() ? "" : " [" + c.configuration + " / " + c.log + "]";
    lines.push_back(c.name + where + ": " + c.detail);
  }
  return lines;
}

}  // namespace mpo::report
