// Generator configurations (see generator_config.hpp).
#include "codegen/config/generator_config.hpp"

#include <algorithm>
#include <filesystem>

namespace mpo::codegen {

namespace {

bool is_lowercase_identifier(const std::string& name) {
  if (name.empty() || name[0] < 'a' || name[0] > 'z') return false;
  return std::all_of(name.begin(), name.end(), [](char ch) {
    return (ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') || ch == '_';
  });
}

}  // namespace

EstimatorConfig load_generator_config(const std::string& path) {
  EstimatorConfig c = load_config(path);
  // The loader keeps no line for these two; line 1 is the top level (SCHEMA.md).
  if (!c.fixed_point.present)
    throw ConfigError(path, 1, "fixed_point",
                      "required table is missing at the top level (the generator needs "
                      "[fixed_point], here or in the base preset)");
  if (!is_lowercase_identifier(c.name))
    throw ConfigError(path, 0, "name",
                      "expected a lowercase identifier [a-z][a-z0-9_]* (it names the generated "
                      "namespace and folder), got \"" + c.name + "\"");
  return c;
}

std::vector<std::string> generator_config_files(const std::string& folder) {
  std::vector<std::filesystem::path> found;
  std::error_code ec;
  for (std::filesystem::directory_iterator it(folder, ec), end; !ec && it != end;
       it.increment(ec)) {
    if (it->path().extension() == ".toml" && it->is_regular_file(ec)) found.push_back(it->path());
  }
  if (ec) throw ConfigError(folder, 0, "", "cannot list the configurations: " + ec.message());
  std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) {
    return a.filename().string() < b.filename().string();
  });
  std::vector<std::string> out;
  for (const auto& p : found) out.push_back(p.string());
  return out;
}

ir::FixedPointOptions fixed_point_options(const EstimatorConfig& config) {
  ir::FixedPointOptions o;
  o.headroom_bits = config.fixed_point.headroom_bits;
  switch (config.fixed_point.rounding) {
    case FixedRounding::half_up: o.rounding = ir::Rounding::half_up; break;
    case FixedRounding::floor: o.rounding = ir::Rounding::floor; break;
    case FixedRounding::half_even: o.rounding = ir::Rounding::half_even; break;
  }
  return o;
}

}  // namespace mpo::codegen
