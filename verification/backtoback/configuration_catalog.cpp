#include "backtoback/configuration_catalog.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "codegen/config/config_hash.hpp"
#include "codegen/config/generator_config.hpp"
#include "codegen/cost/step_cost.hpp"
#include "codegen/profile/profile_file.hpp"

namespace mpo::verify {

namespace {

namespace fs = std::filesystem;

constexpr double kCpuHz = 150e6;  // F28335 SYSCLKOUT (hardware-facts.md 2)

// The configuration hash written into generated/<name>/<name>.hpp by `mpo generate`.
std::string generated_config_hash(const CatalogPaths& paths, const std::string& name) {
  const fs::path header = fs::path(paths.generated_dir) / name / (name + ".hpp");
  std::ifstream in(header);
  if (!in) throw std::runtime_error(header.string() + ": cannot read the generated header of configuration '" + name + "'");
  const std::string key = " * configuration hash:";
  std::string text;
  while (std::getline(in, text)) {
    if (text.compare(0, key.size(), key) != 0) continue;
    const std::size_t start = text.find_first_not_of(' ', key.size());
    const std::string hash = start == std::string::npos ? "" : text.substr(start, 16);
    if (hash.size() == 16 && hash.find_first_not_of("0123456789abcdef") == std::string::npos) return hash;
  }
  throw std::runtime_error(header.string() + ": no 'configuration hash:' line (expected the header `mpo generate` writes)");
}

// The configuration as loaded now, checked to be what generated/ was generated from.
EstimatorConfig load_checked(const CatalogPaths& paths, const std::string& name, const std::string& path) {
  const EstimatorConfig config = codegen::load_generator_config(path);
  const std::string now = codegen::config_content_hash(config);
  const std::string generated = generated_config_hash(paths, name);
  if (now != generated)
    throw std::runtime_error(path + ": configuration '" + name + "' hashes to " + now + " but generated/" + name +
                             " was generated from " + generated + ": run `mpo generate --all` and rebuild");
  return config;
}

bool is_compiled(const std::string& name) {
  const std::vector<std::string> names = compiled_configuration_names();
  return std::find(names.begin(), names.end(), name) != names.end();
}

ConfigurationRequest compiled_request(const CatalogPaths& paths, const std::string& name) {
  return {name, config_path(paths, name), generated_config_hash(paths, name), true};
}

std::string compiled_names_text() {
  std::string all;
  for (const std::string& n : compiled_configuration_names()) all += (all.empty() ? "" : ", ") + n;
  return all;
}

// A TOML is compiled in only when generated/ holds exactly its content; any other is
// generated and compiled at run time.
ConfigurationRequest resolve_one(const std::string& arg, const CatalogPaths& paths) {
  const bool is_file = arg.size() > 5 && arg.compare(arg.size() - 5, 5, ".toml") == 0;
  if (!is_file) {
    if (is_compiled(arg)) return compiled_request(paths, arg);
    throw std::runtime_error("--config " + arg + ": not a configuration of this build (expected one of: " +
                             compiled_names_text() + "; or a TOML file)");
  }
  if (!fs::exists(arg)) throw std::runtime_error("--config " + arg + ": no such file");
  const EstimatorConfig config = codegen::load_generator_config(arg);
  ConfigurationRequest r{config.name, arg, codegen::config_content_hash(config), false};
  r.compiled_in = is_compiled(r.name) && generated_config_hash(paths, r.name) == r.config_hash;
  return r;
}

void fill_operations(const ir::Graph& graph, const cost::StepCost& c, ConfigurationInfo& info) {
  for (const auto& [op, oc] : c.by_op)
    if (op != ir::Op::input && op != ir::Op::state && op != ir::Op::constant)
      info.operations.emplace_back(ir::to_string(op), static_cast<int>(oc.count));
  info.operations_total = static_cast<int>(c.operations);
  int constants = 0;
  for (int id : graph.live_nodes())
    if (graph.node(id).op == ir::Op::constant) ++constants;
  info.constant_words32 = constants;
}

ConfigurationInfo describe(const PreparedConfiguration& p, const CatalogPaths& paths, const std::string& path) {
  ConfigurationInfo info;
  info.name = p.config.name;
  info.estimator = to_string(p.config.kind);
  info.form = to_string(p.config.form);
  info.sample_rate_hz = p.config.sample_rate_hz;
  info.config_hash = codegen::config_content_hash(p.config);
  info.source_file = path;
  info.floors_apply = floors_apply(p.config.name);
  const cost::CycleTable table = cost::load_cycle_table(paths.cycle_table);
  const cost::StepCost c = cost::estimate_step_cost(p.step.graph, table, p.formats.step.saturation_counters);
  fill_operations(p.step.graph, c, info);
  info.f28335_cycles = static_cast<double>(c.total_cycles());
  info.f28335_budget_share = info.f28335_cycles * p.config.sample_rate_hz / kCpuHz;
  info.state_words32 = static_cast<int>(p.step.state_names.size());
  info.counter_words16 = p.formats.step.saturation_counters + 1;  // and the unexpected-overflow counter
  info.host_state_bytes = p.make_generated().state_bytes;
  return info;
}

}  // namespace

std::string config_path(const CatalogPaths& paths, const std::string& name) {
  return (fs::path(paths.configs_dir) / (name + ".toml")).string();
}


CatalogPaths catalog_paths(const std::string& source_dir) {
  const fs::path root(source_dir);
  return {(root / "codegen/configs").string(), (root / "generated").string(), (root / "codegen/cost/c28x_cycles.toml").string(),
          (root / "codegen/profiles").string(), (root / "codegen/mathfn/data").string()};
}

std::vector<std::string> compiled_configuration_names() {
  std::vector<std::string> names;
  for (const GeneratedStep& g : generated_steps()) names.push_back(g.name);
  return names;
}

bool floors_apply(const std::string& name) {
  const auto ends_with = [&](const std::string& suffix) {
    return name.size() >= suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  return ends_with("_tuned") || ends_with("_broad") || ends_with("_broad_best") || ends_with("_calibrated");
}

std::vector<ConfigurationRequest> resolve_configurations(const std::vector<std::string>& requested, const CatalogPaths& paths) {
  std::vector<ConfigurationRequest> requests;
  if (requested.empty()) {
    for (const std::string& name : compiled_configuration_names()) requests.push_back(compiled_request(paths, name));
    return requests;
  }
  for (const std::string& arg : requested) {
    const ConfigurationRequest r = resolve_one(arg, paths);
    const auto same = std::find_if(requests.begin(), requests.end(), [&](const ConfigurationRequest& q) { return q.name == r.name; });
    if (same == requests.end()) {
      requests.push_back(r);
    } else if (same->config_hash != r.config_hash) {
      throw std::runtime_error("--config " + arg + ": configuration '" + r.name + "' (hash " + r.config_hash +
                               ") is also requested as " + same->toml + " (hash " + same->config_hash +
                               "): one run verifies one configuration of a name; give the copy a name of its own (its "
                               "`name` key)");
    }
  }
  return requests;
}

std::unique_ptr<PreparedConfiguration> prepare_configuration(const ConfigurationRequest& request, const CatalogPaths& paths,
                                                             const ExternalBuildOptions& external) {
  auto p = std::make_unique<PreparedConfiguration>();
  p->config = request.compiled_in ? load_checked(paths, request.name, request.toml) : codegen::load_generator_config(request.toml);
  p->step = ir::build_step_graph(p->config);
  // The formats exactly as `mpo generate` chooses them (codegen/generate/generator.cpp):
  // codegen/profiles/<name>.csv when there is one, for external configurations too.
  const fs::path profile = fs::path(paths.profiles_dir) / (p->config.name + ".csv");
  profile::ProfileFile bounds;
  if (!paths.profiles_dir.empty() && fs::exists(profile)) bounds = profile::read_profile(profile.string());
  p->formats = ir::choose_step_formats(p->step, codegen::fixed_point_options(p->config), bounds.step, bounds.init);
  if (request.compiled_in)
    p->make_generated = [name = request.name] { return generated_step(name); };
  else
    p->make_generated = external_step_factory(p->config, request.toml, external);
  p->info = describe(*p, paths, request.toml);
  return p;
}

std::unique_ptr<PreparedConfiguration> prepare_configuration(const std::string& name, const CatalogPaths& paths) {
  return prepare_configuration(compiled_request(paths, name), paths, ExternalBuildOptions{});
}

}  // namespace mpo::verify
