#include "report/html.hpp"

#include <cmath>
#include <cstdio>

namespace mpo::report {

std::string escape_html(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string fmt(double value, int digits) {
  if (std::isnan(value)) return "n/a";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char text[48];
  std::snprintf(text, sizeof text, "%.*g", digits, value);
  return text;
}

namespace {

std::string cell_html(const char* tag, const Cell& cell) {
  const std::string open = cell.css_class.empty() ? std::string("<") + tag + ">"
                                                  : std::string("<") + tag + " class=\"" + escape_html(cell.css_class) + "\">";
  return open + escape_html(cell.text) + "</" + tag + ">";
}

}  // namespace

std::string html_table(const std::vector<std::string>& header, const std::vector<std::vector<Cell>>& rows,
                       const std::string& caption) {
  std::string out = "<table>";
  if (!caption.empty()) out += "<caption>" + escape_html(caption) + "</caption>";
  out += "<thead><tr>";
  for (const auto& h : header) out += cell_html("th", Cell(h));
  out += "</tr></thead><tbody>\n";
  for (const auto& row : rows) {
    out += "<tr>";
    for (const auto& c : row) out += cell_html("td", c);
    out += "</tr>\n";
  }
  return out + "</tbody></table>\n";
}

std::string html_section(const std::string& id, const std::string& title, const std::string& body) {
  return "<section id=\"" + escape_html(id) + "\"><h2>" + escape_html(title) + "</h2>\n" + body + "</section>\n";
}

std::string paragraph(const std::string& text) { return "<p>" + escape_html(text) + "</p>\n"; }

}  // namespace mpo::report
