#include "report/figures.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>

#include "report/headroom.hpp"
#include "report/lookup.hpp"

namespace mpo::report {
namespace {

using plot::Color;
const char* const kAngles[3] = {"roll", "pitch", "heading"};
const Color kTruth{0, 0, 0}, kReference{31, 119, 180}, kFixed{255, 127, 14}, kBound{214, 39, 40};
const Color kPalette[10] = {{31, 119, 180}, {255, 127, 14}, {44, 160, 44},  {214, 39, 40},  {148, 103, 189},
                            {140, 86, 75},  {227, 119, 194}, {127, 127, 127}, {188, 189, 34}, {23, 190, 207}};

plot::Series series(const std::string& label, const std::vector<double>& x, const std::vector<double>& y, Color color,
                    bool dashed = false) {
  plot::Series s;
  s.label = label;
  s.x = x;
  s.y = y;
  s.color = color;
  s.dashed = dashed;
  return s;
}

// Wrapped to (-180, 180] deg; NaN stays NaN (a gap).
double wrap_deg(double angle) {
  double a = std::remainder(angle, 360.0);
  return a <= -180.0 ? a + 360.0 : a;
}

std::vector<double> error_against(const std::vector<double>& estimate, const std::vector<double>& truth) {
  std::vector<double> e(estimate.size(), std::numeric_limits<double>::quiet_NaN());
  for (std::size_t i = 0; i < e.size() && i < truth.size(); ++i) e[i] = wrap_deg(estimate[i] - truth[i]);
  return e;
}

bool has_truth(const verify::AttitudeSeries& s) { return !s.time_s.empty() && s.truth[0].size() == s.time_s.size(); }

std::string run_title(const verify::RunResult& r) { return r.configuration + " on " + r.log; }

// Three stacked panels (roll, pitch, heading) against time; fill(panel, angle) adds the curves.
template <typename Fill>
plot::LineFigure angle_figure(const std::string& title, const std::string& y_suffix, bool symmetric, Fill fill) {
  plot::LineFigure f;
  f.title = title;
  f.x_label = "time (s)";
  for (int a = 0; a < 3; ++a) {
    plot::Panel p;
    p.y_label = std::string(kAngles[a]) + y_suffix;
    p.symmetric_y = symmetric;
    fill(p, a);
    f.panels.push_back(p);
  }
  return f;
}

FigureFile attitude_figure(const verify::RunResult& r) {
  const auto& s = r.series;
  auto f = angle_figure("Attitude: " + run_title(r), " (deg)", false, [&](plot::Panel& p, int a) {
    if (has_truth(s)) p.series.push_back(series("truth", s.time_s, s.truth[a], kTruth));
    p.series.push_back(series("double reference", s.time_s, s.reference[a], kReference));
    p.series.push_back(series("fixed point", s.time_s, s.fixed[a], kFixed, true));
  });
  return {"", "Roll, pitch and heading of " + run_title(r) + ": truth, double reference, fixed point", r.configuration,
          r.log, f};
}

FigureFile error_figure(const verify::RunResult& r) {
  const auto& s = r.series;
  auto f = angle_figure("Error against truth: " + run_title(r), " error (deg)", true, [&](plot::Panel& p, int a) {
    p.series.push_back(series("double reference", s.time_s, error_against(s.reference[a], s.truth[a]), kReference));
    p.series.push_back(series("fixed point", s.time_s, error_against(s.fixed[a], s.truth[a]), kFixed, true));
  });
  return {"", "Estimate minus truth (wrapped) of " + run_title(r), r.configuration, r.log, f};
}

std::string bound_text(double bound) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", bound);
  return text;
}

FigureFile difference_figure(const verify::RunResult& r, double bound) {
  const auto& s = r.series;
  auto f = angle_figure("Fixed minus double: " + run_title(r), " fixed - double (deg)", true, [&](plot::Panel& p, int a) {
    p.series.push_back(series("fixed - double", s.time_s, s.fixed_minus_double[a], kFixed));
    p.reference_lines.push_back({"+" + bound_text(bound) + " deg bound", bound, kBound});
    p.reference_lines.push_back({"-" + bound_text(bound) + " deg bound", -bound, kBound});
  });
  return {"", "Fixed point minus double reference of " + run_title(r) + ", with the quantization bound",
          r.configuration, r.log, f};
}

// Lower is drawn first: 0 failing, 1 synthetic or edge log with truth, 2 warning, 3 neither.
int priority(const verify::VerifyRun& v, const verify::RunResult& r, const std::vector<verify::Check>& checks) {
  bool fail = false, warn = false;
  for (const auto& c : checks) {
    if (c.configuration != r.configuration || c.log != r.log) continue;
    fail = fail || c.verdict == verify::Verdict::fail;
    warn = warn || c.verdict == verify::Verdict::warn;
  }
  if (fail) return 0;
  const verify::LogInfo* log = find_log_info(v, r.log);
  if (log != nullptr && (log->kind == "scenario" || log->kind == "edge") && has_truth(r.series)) return 1;
  return warn ? 2 : 3;
}

std::vector<const verify::RunResult*> detail_runs(const verify::VerifyRun& v, const std::vector<verify::Check>& checks,
                                                  const FigurePolicy& policy) {
  std::vector<std::pair<int, const verify::RunResult*>> ranked;
  for (const auto& r : v.runs)
    if (!r.series.time_s.empty()) ranked.emplace_back(priority(v, r, checks), &r);
  std::stable_sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<const verify::RunResult*> chosen;
  for (std::size_t i = 0; i < ranked.size() && i < policy.max_detail_runs; ++i) chosen.push_back(ranked[i].second);
  return chosen;
}

void add_run_figures(std::vector<FigureFile>& out, const verify::RunResult& r, const FigurePolicy& policy) {
  const std::string stem = "figures/" + file_safe(r.log) + "." + file_safe(r.configuration);
  out.push_back(attitude_figure(r));
  out.back().file = stem + ".attitude.png";
  if (has_truth(r.series)) {
    out.push_back(error_figure(r));
    out.back().file = stem + ".error.png";
  }
  out.push_back(difference_figure(r, policy.quantization_bound_deg));
  out.back().file = stem + ".fixed_minus_double.png";
}

// Every configuration's fixed-point error against truth on one log, one panel per angle.
void add_log_overview(std::vector<FigureFile>& out, const verify::VerifyRun& v, const std::string& log) {
  auto f = angle_figure("Error against truth, every estimator: " + log, " error (deg)", true, [](plot::Panel&, int) {});
  std::size_t n = 0;
  for (const auto& r : v.runs) {
    if (r.log != log || !has_truth(r.series)) continue;
    const Color color = kPalette[n % 10];
    const bool dashed = (n++ / 10) % 2 == 1;  // beyond ten curves the colours repeat dashed
    for (int a = 0; a < 3; ++a)
      f.panels[a].series.push_back(series(r.configuration, r.series.time_s,
                                          error_against(r.series.fixed[a], r.series.truth[a]), color, dashed));
  }
  if (n == 0) return;
  out.push_back({"figures/" + file_safe(log) + ".overview.png",
                 "Fixed-point error against truth of every configuration on " + log + " (MPO vs EKF, Euler vs quaternion)",
                 "", log, f});
}

Color headroom_color(double bits) {
  if (bits < 1) return kBound;
  if (bits < 3) return kPalette[1];
  return kPalette[2];
}

void add_headroom(std::vector<FigureFile>& out, const verify::VerifyRun& v, const std::string& configuration,
                  const FigurePolicy& policy) {
  const auto selected = headroom_selection(merged_headroom(v, configuration), policy.headroom_tightest);
  if (selected.empty()) return;
  plot::BarFigure f;
  std::size_t states = 0;
  for (const auto& s : selected) states += s.is_state ? 1 : 0;
  f.title = "Q-format headroom: " + configuration + " (" + std::to_string(states) + " states and the " +
            std::to_string(selected.size() - states) + " tightest other signals, over every log)";
  f.x_label = "headroom (bits; 32 = never non-zero)";
  for (const auto& s : selected) {
    const double bits = std::isfinite(s.headroom_bits) ? s.headroom_bits : 32.0;
    const bool named_state = s.name.rfind("state", 0) == 0;
    f.labels.push_back((s.is_state && !named_state ? "[state] " : "") + s.name + " (IQ" + std::to_string(s.fraction_bits) + ")");
    f.values.push_back(bits);
    f.colors.push_back(headroom_color(bits));
  }
  f.reference_lines.push_back({"1 bit", 1.0, kBound});
  out.push_back({"figures/" + file_safe(configuration) + ".headroom.png",
                 "Headroom of " + configuration + ": log2(format maximum / largest value seen)", configuration, "", f});
}

}  // namespace

std::string file_safe(const std::string& name) {
  std::string out;
  for (char c : name) out += std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_' ? c : '_';
  return out.empty() ? "_" : out;
}

std::vector<FigureFile> build_figures(const verify::VerifyRun& run, const std::vector<verify::Check>& checks,
                                      const FigurePolicy& policy) {
  std::vector<FigureFile> out;
  for (const auto& l : run.logs) add_log_overview(out, run, l.name);
  for (const auto* r : detail_runs(run, checks, policy)) add_run_figures(out, *r, policy);
  for (const auto& c : run.configurations) add_headroom(out, run, c.name, policy);
  return out;
}

}  // namespace mpo::report
