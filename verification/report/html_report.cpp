#include "report/html_report.hpp"

#include "report/html.hpp"
#include "report/html_sections.hpp"
#include "report/verdicts.hpp"

namespace mpo::report {
namespace {

const char* const kStyle = R"(<style>
body { font-family: DejaVu Sans, Arial, sans-serif; margin: 1.5em; color: #222; max-width: 1400px; }
h1 { font-size: 1.6em; } h2 { border-bottom: 1px solid #ccc; padding-top: .5em; }
table { border-collapse: collapse; margin: .6em 0 1.2em; font-size: .85em; }
caption { text-align: left; font-weight: bold; padding: .3em 0; }
th, td { border: 1px solid #ccc; padding: .2em .5em; text-align: left; vertical-align: top; }
th { background: #f0f0f0; }
td.pass { background: #d4edda; } td.warn { background: #fff3cd; } td.fail { background: #f8d7da; font-weight: bold; }
td.mean { background: #eef; font-style: italic; }
p.banner { font-size: 1.4em; font-weight: bold; padding: .4em .8em; display: inline-block; }
p.banner.pass { background: #d4edda; } p.banner.warn { background: #fff3cd; } p.banner.fail { background: #f8d7da; }
ul.failing li { color: #a00; }
figure { margin: 1em 0; } figure img { max-width: 100%; border: 1px solid #ddd; }
nav a { margin-right: 1em; }
</style>
)";

std::string navigation() {
  const char* const links[][2] = {{"verdicts", "verdicts"}, {"bit-exact", "bit-exact"}, {"quantization", "quantization"},
                                  {"paper-tables", "paper tables"}, {"broad", "BROAD"}, {"saturations", "saturations"},
                                  {"headroom", "headroom"}, {"spectral", "spectral radius"}, {"cost", "cost"},
                                  {"speed", "speed"}, {"figures", "figures"}, {"provenance", "provenance"}};
  std::string out = "<nav>";
  for (const auto& l : links) out += std::string("<a href=\"#") + l[0] + "\">" + l[1] + "</a>";
  return out + "</nav>\n";
}

std::string key_value_table(const std::vector<std::pair<std::string, std::string>>& items, const std::string& caption) {
  std::vector<std::vector<Cell>> rows;
  for (const auto& [k, v] : items) rows.push_back({Cell(k), Cell(v)});
  return html_table({"item", "value"}, rows, caption);
}

}  // namespace

std::string figure_section(const std::vector<FigureFile>& figures) {
  std::string body;
  for (const auto& f : figures)
    body += "<figure><img src=\"" + escape_html(f.file) + "\" alt=\"" + escape_html(f.caption) + "\"><figcaption>" +
            escape_html(f.caption) + "</figcaption></figure>\n";
  if (figures.empty()) body = paragraph("No figures.");
  return html_section("figures", "Figures", body);
}

std::string provenance_section(const Provenance& p) {
  const std::string dirty = p.git_dirty ? (*p.git_dirty ? "dirty" : "clean") : "unknown";
  std::string body = key_value_table({{"source", p.source_dir}, {"git revision", p.git_revision}, {"working tree", dirty},
                                      {"date (UTC)", p.date_utc}, {"host", p.host}, {"thresholds", p.thresholds_file},
                                      {"thresholds SHA-256", p.thresholds_sha256}},
                                     "Run");
  body += key_value_table(p.configuration_hashes, "Configuration hashes (FNV-1a 64 of the canonical TOML)");
  body += key_value_table(p.versions, "Tools and libraries");
  std::vector<std::vector<Cell>> logs;
  for (const auto& l : p.logs)
    logs.push_back({Cell(l.name), Cell(l.kind), Cell(l.path), Cell(std::to_string(l.size_bytes)), Cell(l.sha256)});
  body += html_table({"log", "kind", "path", "size (bytes)", "SHA-256"}, logs, "Input logs");
  return html_section("provenance", "Provenance", body);
}

std::string html_report(const verify::VerifyRun& run, const std::vector<verify::Check>& checks,
                        const Thresholds& thresholds, const Provenance& provenance, const std::vector<FigureFile>& figures) {
  const std::string title = std::string("mpo verify: ") + verdict_name(overall_verdict(checks));
  std::string page = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" + escape_html(title) +
                     "</title>\n" + kStyle + "</head><body>\n<h1>" + escape_html(title) + "</h1>\n" + navigation();
  page += verdict_section(run, checks, thresholds) + bit_exact_section(run) + quantization_section(run, thresholds) + paper_section(run) +
          broad_section(run) + saturation_section(run) + expectation_section(run) + headroom_section(run) +
          spectral_section(run) + cost_section(run) + speed_section(run) + figure_section(figures) +
          provenance_section(provenance);
  return page + "</body></html>\n";
}

}  // namespace mpo::report
