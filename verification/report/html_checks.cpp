#include <map>
#include <set>

#include "report/html.hpp"
#include "report/html_sections.hpp"
#include "report/verdicts.hpp"

namespace mpo::report {
namespace {

const char* const kAngles[3] = {"roll", "pitch", "heading"};

Cell verdict_cell(verify::Verdict v) { return Cell(verdict_name(v), verdict_name(v)); }

// How many checks of each name passed, warned, failed.
std::string counts_table(const std::vector<verify::Check>& checks) {
  std::map<std::string, int[3]> counts;
  for (const auto& c : checks) ++counts[c.name][static_cast<int>(c.verdict)];
  std::vector<std::vector<Cell>> rows;
  for (const auto& [name, n] : counts) {
    const auto worst = n[2] ? verify::Verdict::fail : n[1] ? verify::Verdict::warn : verify::Verdict::pass;
    rows.push_back({Cell(name), verdict_cell(worst), Cell(std::to_string(n[0])), Cell(std::to_string(n[1]), n[1] ? "warn" : ""),
                    Cell(std::to_string(n[2]), n[2] ? "fail" : "")});
  }
  return html_table({"check", "verdict", "pass", "warn", "fail"}, rows, "Checks by kind");
}

std::string check_list(const std::vector<verify::Check>& checks, verify::Verdict which) {
  std::vector<std::vector<Cell>> rows;
  for (const auto& c : checks) {
    if (c.verdict != which) continue;
    rows.push_back({verdict_cell(c.verdict), Cell(c.name), Cell(c.configuration), Cell(c.log), Cell(fmt(c.value)),
                    Cell(fmt(c.warn_above)), Cell(fmt(c.fail_above)), Cell(c.detail)});
  }
  if (rows.empty()) return "";
  return html_table({"verdict", "check", "configuration", "log", "value", "warn above", "fail above", "detail"}, rows);
}

// The worst verdict of every configuration on every log: the sign-off matrix.
std::string run_matrix(const verify::VerifyRun& run, const std::vector<verify::Check>& checks) {
  std::map<std::pair<std::string, std::string>, verify::Verdict> worst;
  for (const auto& c : checks) {
    auto& w = worst.try_emplace({c.configuration, c.log}, verify::Verdict::pass).first->second;
    w = std::max(w, c.verdict);
  }
  std::vector<std::string> header{"configuration"};
  for (const auto& l : run.logs) header.push_back(l.name);
  std::vector<std::vector<Cell>> rows;
  for (const auto& conf : run.configurations) {
    std::vector<Cell> row{Cell(conf.name)};
    for (const auto& l : run.logs) {
      const auto it = worst.find({conf.name, l.name});
      row.push_back(it == worst.end() ? Cell("-") : verdict_cell(it->second));
    }
    rows.push_back(row);
  }
  return html_table(header, rows, "Worst verdict per configuration and log (-: not run)");
}

// Issue 17: the runs whose floors only warn because of the problem, not the implementation.
std::string warn_only_runs(const verify::VerifyRun& run, const Thresholds& thresholds) {
  std::string items;
  for (const auto& r : run.runs) {
    const FloorConditions f = floor_conditions(run, r, thresholds);
    for (const std::string* reason : {&f.outside_envelope, &f.ill_conditioned})
      if (!reason->empty()) items += "<li>" + escape_html(r.configuration + " / " + r.log + ": " + *reason) + "</li>";
  }
  if (items.empty()) return "";
  return "<p>Runs whose floors warn instead of failing (outside the Euler envelope, or ill-conditioned: the double "
         "reference's own sensitivity to one LSB of its state words exceeds " +
         fmt(thresholds.ill_conditioned_share) + " of a floor):</p><ul class=\"failing\">" + items + "</ul>\n";
}

}  // namespace

std::string verdict_section(const verify::VerifyRun& run, const std::vector<verify::Check>& checks,
                            const Thresholds& thresholds) {
  const verify::Verdict overall = overall_verdict(checks);
  std::string body = "<p class=\"banner " + std::string(verdict_name(overall)) + "\">Overall verdict: " +
                     std::string(verdict_name(overall)) + " (" + std::to_string(checks.size()) + " checks)</p>\n";
  const auto failing = failing_checks(checks);
  if (!failing.empty()) {
    body += "<p>Failing checks:</p><ul class=\"failing\">";
    for (const auto& line : failing) body += "<li>" + escape_html(line) + "</li>";
    body += "</ul>\n";
  }
  std::string known;
  for (const auto& c : checks)
    if (c.detail.rfind("known failure (", 0) == 0 || c.detail.rfind("listed as a known failure", 0) == 0)
      known += "<li>" + escape_html(c.name + " [" + c.configuration + " / " + c.log + "]: " + c.detail) + "</li>";
  if (!known.empty())
    body += "<p>Known failures (thresholds.toml <code>[[known_failures]]</code>; reported as warnings, not fixed):</p>"
            "<ul class=\"failing\">" + known + "</ul>\n";
  body += warn_only_runs(run, thresholds);
  body += counts_table(checks) + run_matrix(run, checks);
  body += check_list(checks, verify::Verdict::fail);
  const std::string warnings = check_list(checks, verify::Verdict::warn);
  if (!warnings.empty()) body += "<details><summary>Warnings</summary>" + warnings + "</details>\n";
  return html_section("verdicts", "Pass / warn / fail", body);
}

std::string bit_exact_section(const verify::VerifyRun& run) {
  std::vector<std::vector<Cell>> rows;
  for (const auto& r : run.runs)
    rows.push_back({Cell(r.configuration), Cell(r.log), Cell(std::to_string(r.samples)),
                    r.bit_exact ? Cell("bit-exact", "pass") : Cell("MISMATCH", "fail"),
                    Cell(r.bit_exact ? "" : r.mismatch_message)});
  return html_section("bit-exact", "Bit-exact: generated code against the bit-true model",
                      html_table({"configuration", "log", "samples", "verdict", "first mismatch"}, rows));
}

std::string quantization_section(const verify::VerifyRun& run, const Thresholds& thresholds) {
  std::vector<std::vector<Cell>> rows;
  for (const auto& r : run.runs) {
    const FloorConditions f = floor_conditions(run, r, thresholds);
    std::vector<Cell> row{Cell(r.configuration), Cell(r.log), Cell(fmt(r.rotation_max_deg, 3)), Cell(fmt(r.rotation_rms_deg, 3)),
                          Cell(fmt(r.reference_sensitivity.rotation_max_deg, 3)),
                          Cell(fmt(r.reference_sensitivity.rotation_rms_deg, 3)),
                          Cell(f.ill_conditioned.empty() ? "" : "ill-conditioned", f.ill_conditioned.empty() ? "" : "warn"),
                          Cell(fmt(r.reference_pitch_max_abs_deg, 3),
                               f.outside_envelope.empty() ? "" : "warn")};
    for (int a = 0; a < 3; ++a) {
      row.emplace_back(fmt(r.angle[a].max_abs_deg, 3));
      row.emplace_back(fmt(r.angle[a].rms_deg, 3));
    }
    rows.push_back(row);
  }
  std::vector<std::string> header{"configuration", "log", "rotation max (deg)", "rotation RMS (deg)",
                                  "reference sensitivity max (deg)", "reference sensitivity RMS (deg)", "conditioning",
                                  "reference |pitch| max (deg)"};
  for (const char* a : kAngles) {
    header.push_back(std::string(a) + " max (deg)");
    header.push_back(std::string(a) + " RMS (deg)");
  }
  const std::string text =
      "The floors judge the rotation angle between the fixed-point and the double attitude: " +
      fmt(thresholds.quantization_max_deg.fail_above) + " deg max, " + fmt(thresholds.quantization_rms_deg.fail_above) +
      " deg RMS, for tuned and BROAD configurations on the synthetic tests and BROAD trials. The per-angle differences "
      "(wrapped to (-180, 180] deg) are information: near pitch 90 deg roll and heading are ill-conditioned and their "
      "differences measure the chart, not the implementation. Reference sensitivity: the double reference run a second "
      "time with its continuous state words (attitude, gyro bias, the vector model's accelerometer low-pass) perturbed "
      "after every step by a seeded, uniform +-1 LSB of the Q format the generated code stores each in, as a rotation "
      "from the unperturbed reference. A run whose sensitivity exceeds " + fmt(thresholds.ill_conditioned_share) +
      " of a floor is ill-conditioned: its quantization floors warn. An Euler-form run whose reference |pitch| exceeds " +
      fmt(thresholds.euler_pitch_limit_deg) + " deg is outside the Euler envelope: its floors warn.";
  return html_section("quantization", "Quantization: fixed point minus double reference",
                      paragraph(text) + html_table(header, rows));
}

std::string saturation_section(const verify::VerifyRun& run) {
  std::vector<std::vector<Cell>> rows;
  for (const auto& r : run.runs) {
    std::string signals;
    for (const auto& s : r.signals)
      if (s.saturations > 0) signals += (signals.empty() ? "" : ", ") + s.name + ": " + std::to_string(s.saturations);
    rows.push_back({Cell(r.configuration), Cell(r.log), Cell(std::to_string(r.saturations), r.saturations ? "warn" : ""),
                    Cell(std::to_string(r.unexpected_overflows), r.unexpected_overflows ? "fail" : ""),
                    r.finite ? Cell("yes", "pass") : Cell("no", "fail"), Cell(signals)});
  }
  return html_section("saturations", "Saturations and overflows",
                      html_table({"configuration", "log", "saturations", "unexpected overflows", "finite", "per signal"}, rows));
}

std::string expectation_section(const verify::VerifyRun& run) {
  std::vector<std::vector<Cell>> rows;
  for (const auto& r : run.runs)
    for (const auto& e : r.expectations)
      rows.push_back({Cell(r.configuration), Cell(r.log), Cell(e.name), e.holds ? Cell("holds", "pass") : Cell("does not hold", "fail"),
                      Cell(e.measured)});
  if (rows.empty()) return "";
  return html_section("expectations", "Edge-scenario expectations",
                      html_table({"configuration", "log", "expectation", "verdict", "measured"}, rows));
}

}  // namespace mpo::report
