#include "report/junit_xml.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <ostream>
#include <utility>

#include "model/io/atomic_file.hpp"
#include "report/html.hpp"
#include "report/verdicts.hpp"

namespace mpo::report {
namespace {

// Text and attribute values: HTML's escapes are XML's too (&#39; is a character reference),
// and characters XML 1.0 does not allow (controls other than tab, newline and carriage
// return) become '?'.
std::string escape_xml(std::string text) {
  for (char& c : text)
    if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' && c != '\r') c = '?';
  return escape_html(text);
}

// CI systems split a classname at its dots into packages: a CSV log's stem ("run.2026")
// must stay one name.
std::string without_dots(std::string name) {
  for (char& c : name)
    if (c == '.') c = '_';
  return name;
}

std::string seconds_text(double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", seconds >= 0 ? seconds : 0.0);
  return text;
}

double run_seconds(const verify::RunResult& r) {
  double total = r.reference_sensitivity.seconds;
  for (double s : r.seconds) total += s;
  return total;
}

// The checks of one configuration on one log (empty names: checks over everything).
using RunKey = std::pair<std::string, std::string>;

struct Suite {
  std::vector<const verify::Check*> checks;
  double seconds = 0;
  int failures = 0;
};

std::map<RunKey, Suite> suites_of(const verify::VerifyRun& run, const std::vector<verify::Check>& checks) {
  std::map<RunKey, Suite> suites;
  for (const auto& c : checks) {
    Suite& s = suites[{c.configuration, c.log}];
    s.checks.push_back(&c);
    s.failures += c.verdict == verify::Verdict::fail ? 1 : 0;
  }
  for (const auto& r : run.runs) {
    const auto it = suites.find({r.configuration, r.log});
    if (it != suites.end()) it->second.seconds = run_seconds(r);
  }
  return suites;
}

std::string testcase(const verify::Check& c, const std::string& classname, double seconds) {
  std::string x = "    <testcase classname=\"" + escape_xml(classname) + "\" name=\"" + escape_xml(c.name) + "\" time=\"" +
                  seconds_text(seconds) + "\">\n";
  x += "      <properties><property name=\"verdict\" value=\"" + std::string(verdict_name(c.verdict)) + "\"/></properties>\n";
  if (c.verdict == verify::Verdict::fail)
    x += "      <failure type=\"fail\" message=\"" + escape_xml(c.detail) + "\">" + escape_xml(c.detail) + "</failure>\n";
  else if (c.verdict == verify::Verdict::warn)
    x += "      <system-out>warn: " + escape_xml(c.detail) + "</system-out>\n";
  return x + "    </testcase>\n";
}

verify::Verdict worst_of(const Suite& s) {
  verify::Verdict worst = verify::Verdict::pass;
  for (const verify::Check* c : s.checks) worst = std::max(worst, c->verdict);
  return worst;
}

std::string testsuite(const RunKey& key, const Suite& s, verify::Verdict overall) {
  const bool global = key.first.empty();
  const std::string name = global ? "mpo verify" : key.first + " / " + key.second;
  const std::string classname = global ? "mpo_verify" : "mpo_verify." + without_dots(key.first) + "." + without_dots(key.second);
  std::string x = "  <testsuite name=\"" + escape_xml(name) + "\" tests=\"" + std::to_string(s.checks.size()) +
                  "\" failures=\"" + std::to_string(s.failures) + "\" errors=\"0\" skipped=\"0\" time=\"" +
                  seconds_text(s.seconds) + "\">\n";
  x += "    <properties><property name=\"verdict\" value=\"" + std::string(verdict_name(worst_of(s))) +
       "\"/><property name=\"overall_verdict\" value=\"" + verdict_name(overall) + "\"/></properties>\n";
  for (const verify::Check* c : s.checks) x += testcase(*c, classname, c->name == "bit_exact" ? s.seconds : 0.0);
  return x + "  </testsuite>\n";
}

}  // namespace

std::string junit_xml(const verify::VerifyRun& run, const std::vector<verify::Check>& checks) {
  const std::map<RunKey, Suite> suites = suites_of(run, checks);
  int failures = 0;
  for (const auto& c : checks) failures += c.verdict == verify::Verdict::fail ? 1 : 0;
  std::string x = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  x += "<testsuites name=\"mpo verify\" tests=\"" + std::to_string(checks.size()) + "\" failures=\"" +
       std::to_string(failures) + "\" errors=\"0\" skipped=\"0\" time=\"" + seconds_text(run.wall_seconds) + "\">\n";
  for (const auto& [key, suite] : suites) x += testsuite(key, suite, overall_verdict(checks));
  return x + "</testsuites>\n";
}

void write_junit(const std::string& file, const verify::VerifyRun& run, const std::vector<verify::Check>& checks) {
  const std::string text = junit_xml(run, checks);
  write_file_atomically(file, [&](std::ostream& out) { out << text; });
}

}  // namespace mpo::report
