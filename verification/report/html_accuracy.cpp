#include <algorithm>
#include <cmath>
#include <tuple>

#include "report/html.hpp"
#include "report/html_sections.hpp"

namespace mpo::report {
namespace {

// The paper's tables' row order: paper presets then tuned, MPO then EKF, Euler then quaternion.
auto paper_order(const verify::VerifyRun& v, const verify::RunResult* r) {
  const auto* c = find_configuration_info(v, r->configuration);
  return std::make_tuple(preset_family(c), c ? (c->estimator == "mpo" ? 0 : 1) : 2, c ? c->form : "", r->configuration);
}

std::vector<Cell> paper_row(const verify::VerifyRun& v, const verify::RunResult& r, const char* implementation,
                            const PaperErrorTable& t) {
  const auto* c = find_configuration_info(v, r.configuration);
  std::vector<Cell> row{Cell(r.configuration), Cell(c ? c->estimator : "?"), Cell(c ? c->form : "?"),
                        Cell(preset_family(c)), Cell(implementation)};
  for (const AngleErrorStats* s : {&t.roll, &t.pitch, &t.heading}) {
    row.emplace_back(fmt(s->mean_deg, 3));
    row.emplace_back(fmt(s->sd_deg, 3));
  }
  return row;
}

std::string paper_table(const verify::VerifyRun& v, const verify::LogInfo& log) {
  std::vector<const verify::RunResult*> runs;
  for (const auto& r : v.runs)
    if (r.log == log.name && (r.paper_reference || r.paper_fixed)) runs.push_back(&r);
  if (runs.empty()) return "";
  std::stable_sort(runs.begin(), runs.end(), [&](auto* a, auto* b) { return paper_order(v, a) < paper_order(v, b); });
  std::vector<std::vector<Cell>> rows;
  for (const auto* r : runs) {
    if (r->paper_reference) rows.push_back(paper_row(v, *r, "double reference", *r->paper_reference));
    if (r->paper_fixed) rows.push_back(paper_row(v, *r, "fixed point", *r->paper_fixed));
  }
  return html_table({"configuration", "estimator", "form", "preset", "implementation", "roll mean (deg)", "roll SD (deg)",
                     "pitch mean (deg)", "pitch SD (deg)", "heading mean (deg)", "heading SD (deg)"},
                    rows, "Errors against truth on " + log.name + " (" + log.description + ")");
}

// "undisturbed", "disturbed" or "other", from the BROAD trial name.
std::string trial_group(const std::string& name) {
  if (name.find("undisturbed") != std::string::npos) return "undisturbed";
  if (name.find("disturbed") != std::string::npos) return "disturbed";
  return "other";
}

struct BroadSum {
  double values[6] = {0, 0, 0, 0, 0, 0};
  int n = 0;
};

void broad_values(const verify::RunResult& r, double out[6]) {
  const double nan = std::nan("");
  const BroadErrors* ref = r.broad_reference ? &*r.broad_reference : nullptr;
  const BroadErrors* fix = r.broad_fixed ? &*r.broad_fixed : nullptr;
  out[0] = ref ? ref->total_rmse_deg : nan, out[1] = ref ? ref->heading_rmse_deg : nan;
  out[2] = ref ? ref->inclination_rmse_deg : nan, out[3] = fix ? fix->total_rmse_deg : nan;
  out[4] = fix ? fix->heading_rmse_deg : nan, out[5] = fix ? fix->inclination_rmse_deg : nan;
}

std::vector<Cell> value_row(const std::string& trial, const std::string& group, const double values[6], const std::string& css = "") {
  std::vector<Cell> row{Cell(trial, css), Cell(group, css)};
  for (int i = 0; i < 6; ++i) row.emplace_back(fmt(values[i], 3), css);
  return row;
}

std::string broad_table(const verify::VerifyRun& v, const std::string& configuration) {
  std::vector<std::vector<Cell>> rows;
  BroadSum sums[2];
  for (const auto& r : v.runs) {
    if (r.configuration != configuration || !(r.broad_reference || r.broad_fixed)) continue;
    double values[6];
    broad_values(r, values);
    const std::string group = trial_group(r.log);
    rows.push_back(value_row(r.log, group, values));
    if (group == "other") continue;
    BroadSum& s = sums[group == "disturbed" ? 1 : 0];
    for (int i = 0; i < 6; ++i) s.values[i] += values[i];
    ++s.n;
  }
  if (rows.empty()) return "";
  const char* names[2] = {"undisturbed", "disturbed"};
  for (int g = 0; g < 2; ++g) {
    double mean[6];
    for (int i = 0; i < 6; ++i) mean[i] = sums[g].n ? sums[g].values[i] / sums[g].n : std::nan("");
    rows.push_back(value_row("mean (" + std::to_string(sums[g].n) + " trials)", names[g], mean, "mean"));
  }
  return html_table({"trial", "group", "reference total (deg)", "reference heading (deg)", "reference inclination (deg)",
                     "fixed total (deg)", "fixed heading (deg)", "fixed inclination (deg)"},
                    rows, "BROAD RMSE of " + configuration);
}

}  // namespace

std::string paper_section(const verify::VerifyRun& run) {
  std::string body;
  for (const auto& l : run.logs)
    if (l.kind == "scenario") body += paper_table(run, l);
  if (body.empty()) return "";
  return html_section("paper-tables", "Paper-style tables (synthetic tests)",
                      paragraph("Mean and sample SD of estimate minus truth (wrapped), as the paper's Tables 3, 4, 6 "
                                "and 7; paper presets and tuned presets, MPO and EKF, Euler and quaternion.") +
                          body);
}

std::string broad_section(const verify::VerifyRun& run) {
  std::string body;
  for (const auto& c : run.configurations) body += broad_table(run, c.name);
  if (body.empty()) return "";
  return html_section("broad", "BROAD RMSE per trial",
                      paragraph("BROAD's metric over movement samples with truth; no heading offset removed.") + body);
}

}  // namespace mpo::report
