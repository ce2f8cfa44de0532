#include <cmath>

#include "report/headroom.hpp"
#include "report/html.hpp"
#include "report/html_sections.hpp"

namespace mpo::report {
namespace {

std::string headroom_class(double bits) {
  if (std::isnan(bits) || bits < 1) return "fail";
  return bits < 3 ? "warn" : "";
}

std::string headroom_details(const verify::VerifyRun& run, const verify::ConfigurationInfo& c) {
  const auto signals = merged_headroom(run, c.name);
  if (signals.empty()) return "";
  std::vector<std::vector<Cell>> rows;
  double tightest = INFINITY;
  for (const auto& s : signals) {
    tightest = std::fmin(tightest, s.headroom_bits);
    rows.push_back({Cell(s.name), Cell(s.is_state ? "state" : ""), Cell("IQ" + std::to_string(s.fraction_bits)),
                    Cell(fmt(s.format_max)), Cell(fmt(s.range_bound)), Cell(fmt(s.max_abs_seen)),
                    Cell(fmt(s.headroom_bits, 3), headroom_class(s.headroom_bits)), Cell(std::to_string(s.saturations))});
  }
  return "<details><summary>" +
         escape_html(c.name + ": " + std::to_string(signals.size()) + " signals, tightest headroom " + fmt(tightest, 3) + " bits") +
         "</summary>" +
         html_table({"signal", "kind", "Q format", "format max", "range bound", "max |value| seen", "headroom (bits)", "saturations"},
                    rows) +
         "</details>\n";
}

}  // namespace

std::string preset_family(const verify::ConfigurationInfo* configuration) {
  if (configuration == nullptr) return "?";
  return configuration->floors_apply ? "tuned" : "paper";
}

std::string headroom_section(const verify::VerifyRun& run) {
  std::string body = paragraph("Headroom = log2(format maximum / largest |value| seen), the smallest over every log; "
                               "inf: never non-zero.");
  for (const auto& c : run.configurations) body += headroom_details(run, c);
  return html_section("headroom", "Q formats and headroom of every signal", body);
}

std::string spectral_section(const verify::VerifyRun& run) {
  std::vector<std::vector<Cell>> rows;
  for (const auto& r : run.runs)
    rows.push_back({Cell(r.configuration), Cell(r.log), Cell(fmt(r.spectral_radius_min, 5)),
                    Cell(fmt(r.spectral_radius_median, 5)), Cell(fmt(r.spectral_radius_max, 5), r.spectral_radius_max >= 1 ? "warn" : "")});
  return html_section("spectral", "Projected closed-loop spectral radius (DESIGN.md 5.6)",
                      html_table({"configuration", "log", "min", "median", "max"}, rows));
}

std::string cost_section(const verify::VerifyRun& run) {
  std::vector<std::vector<Cell>> cost, memory;
  for (const auto& c : run.configurations) {
    std::string ops;
    for (const auto& [op, n] : c.operations) ops += (ops.empty() ? "" : ", ") + op + " " + std::to_string(n);
    cost.push_back({Cell(c.name), Cell(fmt(c.sample_rate_hz)), Cell(std::to_string(c.operations_total)), Cell(ops),
                    Cell(fmt(c.f28335_cycles, 6)), Cell(fmt(100 * c.f28335_budget_share, 3), c.f28335_budget_share > 1 ? "fail" : "")});
    memory.push_back({Cell(c.name), Cell(std::to_string(c.state_words32)), Cell(std::to_string(c.counter_words16)),
                      Cell(std::to_string(c.constant_words32)), Cell(std::to_string(c.host_state_bytes))});
  }
  return html_section("cost", "Operation counts, F28335 cycle estimate, memory footprint",
                      html_table({"configuration", "rate (Hz)", "operations", "by kind", "F28335 cycles/step", "share of period (%)"}, cost) +
                          html_table({"configuration", "State int32 words", "saturation counters (uint16)",
                                      "constants int32 words", "sizeof(State) on the host (bytes)"},
                                     memory));
}

std::string speed_section(const verify::VerifyRun& run) {
  std::vector<std::vector<Cell>> rows;
  for (const auto& r : run.runs) {
    std::vector<Cell> row{Cell(r.configuration), Cell(r.log), Cell(std::to_string(r.samples))};
    for (int i = 0; i < verify::kImplementations; ++i) row.emplace_back(fmt(r.samples_per_second[i], 3));
    rows.push_back(row);
  }
  return html_section("speed", "Samples per second of each implementation (host)",
                      paragraph("Wall time of the whole verify run: " + fmt(run.wall_seconds) + " s" +
                                (run.shortened ? " (shortened logs)" : "") + ".") +
                          "<details><summary>Per run</summary>" +
                          html_table({"configuration", "log", "samples", "double reference", "bit-true model", "generated code"}, rows) +
                          "</details>\n");
}

}  // namespace mpo::report
