#include "report/thresholds.hpp"

#include <algorithm>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <string_view>

#include <toml++/toml.h>

namespace mpo::report {
namespace {

// Where a message points: the file and the line of the node (0 when unknown).
struct Place {
  const std::string& file;
  [[noreturn]] void fail(const toml::node* node, const std::string& key, const std::string& what) const {
    const auto line = node != nullptr ? node->source().begin.line : 0;
    throw ThresholdsError(file + ":" + std::to_string(line) + ": key '" + key + "': " + what);
  }
};

const toml::table& table_at(const Place& place, const toml::table& parent, const std::string& key,
                            const std::string& path) {
  const toml::node* node = parent.get(key);
  if (node == nullptr) place.fail(&parent, path, "missing table");
  if (!node->is_table()) place.fail(node, path, "must be a table");
  return *node->as_table();
}

// Rejects keys a table must not have (a typo must not silently become "no limit").
void only_keys(const Place& place, const toml::table& table, const std::set<std::string>& allowed,
               const std::string& path) {
  for (auto&& [k, v] : table) {
    if (allowed.count(std::string(k.str())) == 0)
      place.fail(&v, path + "." + std::string(k.str()), "unknown key");
  }
}

double limit_value(const Place& place, const toml::table& table, const std::string& key, const std::string& path) {
  const toml::node* node = table.get(key);
  if (node == nullptr) place.fail(&table, path + "." + key, "missing");
  const std::optional<double> value = node->value<double>();
  if (!node->is_number() || !value) place.fail(node, path + "." + key, "must be a number");
  if (!(*value >= 0)) place.fail(node, path + "." + key, "must be >= 0");
  return *value;
}

Limit read_limit(const Place& place, const toml::table& root, const std::string& key) {
  const toml::table& t = table_at(place, root, key, key);
  only_keys(place, t, {"warn_above", "fail_above"}, key);
  Limit limit{limit_value(place, t, "warn_above", key), limit_value(place, t, "fail_above", key)};
  if (limit.warn_above > limit.fail_above)
    place.fail(t.get("warn_above"), key + ".warn_above", "must not exceed fail_above");
  return limit;
}

// Accuracy limits warn only: fail_above is an unknown key there.
Limit read_warn_only(const Place& place, const toml::table& accuracy, const std::string& key) {
  const std::string path = "accuracy." + key;
  const toml::table& t = table_at(place, accuracy, key, path);
  only_keys(place, t, {"warn_above"}, path);
  Limit limit;
  limit.warn_above = limit_value(place, t, "warn_above", path);
  return limit;
}

bool read_required(const Place& place, const toml::table& root, const std::string& key) {
  const toml::table& t = table_at(place, root, key, key);
  only_keys(place, t, {"required"}, key);
  const toml::node* node = t.get("required");
  if (node == nullptr) place.fail(&t, key + ".required", "missing");
  if (!node->is_boolean()) place.fail(node, key + ".required", "must be true or false");
  return node->as_boolean()->get();
}

std::vector<std::string> read_log_kinds(const Place& place, const toml::table& root) {
  const toml::table& t = table_at(place, root, "floors", "floors");
  only_keys(place, t, {"log_kinds"}, "floors");
  const toml::node* node = t.get("log_kinds");
  if (node == nullptr || !node->is_array()) place.fail(node ? node : &t, "floors.log_kinds", "must be an array of strings");
  std::vector<std::string> kinds;
  for (const toml::node& item : *node->as_array()) {
    if (!item.is_string()) place.fail(&item, "floors.log_kinds", "must be an array of strings");
    kinds.push_back(item.as_string()->get());
  }
  return kinds;
}

std::vector<std::string> string_array(const Place& place, const toml::table& t, const std::string& key, const std::string& path) {
  const toml::node* node = t.get(key);
  if (node == nullptr || !node->is_array() || node->as_array()->empty())
    place.fail(node ? node : &t, path + "." + key, "must be a non-empty array of strings");
  std::vector<std::string> out;
  for (const toml::node& item : *node->as_array()) {
    if (!item.is_string()) place.fail(&item, path + "." + key, "must be a non-empty array of strings");
    out.push_back(item.as_string()->get());
  }
  return out;
}

std::string non_empty_string(const Place& place, const toml::table& t, const std::string& key, const std::string& path) {
  const toml::node* node = t.get(key);
  if (node == nullptr || !node->is_string() || node->as_string()->get().empty())
    place.fail(node ? node : &t, path + "." + key, "must be a non-empty string");
  return node->as_string()->get();
}

std::string shortest_text(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

// A table of one number >= 0 (and at most `most`): [reference_sensitivity], [euler_envelope].
double single_number(const Place& place, const toml::table& root, const std::string& table, const std::string& key,
                     double most) {
  const toml::table& t = table_at(place, root, table, table);
  only_keys(place, t, {key}, table);
  const double value = limit_value(place, t, key, table);
  if (value > most) place.fail(t.get(key), table + "." + key, "must be at most " + shortest_text(most));
  return value;
}

// [[known_failures]] entries (optional).
std::vector<KnownFailure> read_known_failures(const Place& place, const toml::table& root) {
  std::vector<KnownFailure> out;
  const toml::node* node = root.get("known_failures");
  if (node == nullptr) return out;
  if (!node->is_array_of_tables()) place.fail(node, "known_failures", "must be an array of tables ([[known_failures]])");
  const std::set<std::string> checks = {"bit_exact", "finite", "quantization_max", "quantization_rms", "saturations",
                                        "unexpected_overflows"};
  for (const toml::node& item : *node->as_array()) {
    const toml::table& t = *item.as_table();
    const std::string path = "known_failures[" + std::to_string(out.size()) + "]";
    only_keys(place, t, {"configuration", "logs", "checks", "reason"}, path);
    KnownFailure k{non_empty_string(place, t, "configuration", path), string_array(place, t, "logs", path),
                   string_array(place, t, "checks", path), non_empty_string(place, t, "reason", path)};
    for (const std::string& c : k.checks)
      if (checks.count(c) == 0) place.fail(t.get("checks"), path + ".checks", "unknown check '" + c + "'");
    out.push_back(std::move(k));
  }
  return out;
}

Thresholds read_document(const Place& place, const toml::table& root) {
  only_keys(place, root,
            {"schema", "floors", "bit_exact", "finite", "expectations", "quantization_max_deg",
             "quantization_rms_deg", "saturations", "unexpected_overflows", "reference_sensitivity", "euler_envelope",
             "accuracy", "known_failures"},
            "(top level)");
  const toml::node* schema = root.get("schema");
  if (schema == nullptr || schema->value<std::int64_t>() != std::int64_t{1})
    place.fail(schema ? schema : &root, "schema", "must be 1");
  Thresholds t;
  t.source = place.file;
  t.floor_log_kinds = read_log_kinds(place, root);
  t.bit_exact_required = read_required(place, root, "bit_exact");
  t.finite_required = read_required(place, root, "finite");
  t.expectations_required = read_required(place, root, "expectations");
  t.quantization_max_deg = read_limit(place, root, "quantization_max_deg");
  t.quantization_rms_deg = read_limit(place, root, "quantization_rms_deg");
  t.saturations = read_limit(place, root, "saturations");
  t.unexpected_overflows = read_limit(place, root, "unexpected_overflows");
  const double any = std::numeric_limits<double>::infinity();
  t.ill_conditioned_share = single_number(place, root, "reference_sensitivity", "ill_conditioned_share", any);
  t.euler_pitch_limit_deg = single_number(place, root, "euler_envelope", "pitch_limit_deg", 90.0);
  const toml::table& accuracy = table_at(place, root, "accuracy", "accuracy");
  only_keys(place, accuracy, {"broad_total_rmse_deg", "truth_rms_deg"}, "accuracy");
  t.broad_total_rmse_deg = read_warn_only(place, accuracy, "broad_total_rmse_deg");
  t.truth_rms_deg = read_warn_only(place, accuracy, "truth_rms_deg");
  t.known_failures = read_known_failures(place, root);
  return t;
}

}  // namespace

Thresholds parse_thresholds(const std::string& text, const std::string& source_name) {
  const Place place{source_name};
  try {
    const toml::table root = toml::parse(std::string_view(text), std::string_view(source_name));
    return read_document(place, root);
  } catch (const toml::parse_error& e) {
    throw ThresholdsError(source_name + ":" + std::to_string(e.source().begin.line) +
                          ": TOML syntax error: " + std::string(e.description()));
  }
}

Thresholds load_thresholds(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ThresholdsError(file.string() + ":0: cannot read the thresholds file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_thresholds(text.str(), file.string());
}

const KnownFailure* Thresholds::known_failure(const std::string& configuration, const std::string& log,
                                              const std::string& check) const {
  const auto has = [](const std::vector<std::string>& v, const std::string& x) {
    return std::find(v.begin(), v.end(), x) != v.end();
  };
  for (const KnownFailure& k : known_failures)
    if (k.configuration == configuration && has(k.logs, log) && has(k.checks, check)) return &k;
  return nullptr;
}

std::filesystem::path default_thresholds_file() {
  return std::filesystem::path(MPO_REPORT_SOURCE_DIR) / "thresholds.toml";
}

}  // namespace mpo::report
