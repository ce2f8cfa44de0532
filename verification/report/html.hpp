// Small HTML building blocks for the report: escaping, numbers, tables. Every text that
// reaches the page goes through escape_html (names and messages come from user files).
#pragma once

#include <string>
#include <vector>

namespace mpo::report {

std::string escape_html(const std::string& text);

// A number with `digits` significant digits; NaN as "n/a", infinity as "inf".
std::string fmt(double value, int digits = 4);

// A table cell: text (escaped on output) and an optional CSS class ("pass", "warn", "fail").
struct Cell {
  std::string text;
  std::string css_class;
  Cell(std::string t = {}, std::string c = {}) : text(std::move(t)), css_class(std::move(c)) {}  // NOLINT: implicit from text
};

std::string html_table(const std::vector<std::string>& header, const std::vector<std::vector<Cell>>& rows,
                       const std::string& caption = {});

// <section id=...><h2>title</h2>body</section>; the body is already HTML.
std::string html_section(const std::string& id, const std::string& title, const std::string& body);

// <p>text</p>, escaped.
std::string paragraph(const std::string& text);

}  // namespace mpo::report
