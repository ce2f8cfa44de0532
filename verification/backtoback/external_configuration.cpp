#include "backtoback/external_configuration.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "backtoback/run_process.hpp"
#include "backtoback/step_plugin.hpp"
#include "fingerprint/sha256.hpp"

#ifndef MPO_PLUGIN_BUILD_CACHE
#error "MPO_PLUGIN_BUILD_CACHE must name the build tree's cache folder"
#endif

namespace mpo::verify {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr std::size_t kCompilerLines = 15;  // of the compiler's output in an error

// The entry and every project header it includes: a change to any of them changes the
// object, so each is part of the cache key.
const char* const kEntrySources[] = {"verification/backtoback/plugin/step_plugin_entry.cpp",
                                     "verification/backtoback/plugin/step_plugin_abi.hpp",
                                     "verification/experiments/generated_inputs.hpp", "model/log/sensor_counts.hpp"};

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path.string() + ": cannot read (the source of external configurations' objects)");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string environment(const char* name) {
  const char* v = std::getenv(name);
  return v ? v : "";
}

// Each part with its length first, so that no two different inputs concatenate alike.
void add_part(std::string& text, const std::string& part) { text += std::to_string(part.size()) + ":" + part + "\n"; }

void add_flags(std::string& text, const std::vector<std::string>& flags) {
  for (const std::string& f : flags) add_part(text, f);
  add_part(text, "--");
}

std::string cache_key(const std::vector<codegen::GeneratedFile>& files, const PluginToolchain& t, const std::string& source_dir) {
  std::string text;
  for (const codegen::GeneratedFile& f : files) {
    add_part(text, f.path);
    add_part(text, f.content);
  }
  for (const char* source : kEntrySources) {
    add_part(text, source);
    add_part(text, read_bytes(fs::path(source_dir) / source));
  }
  add_part(text, t.compiler);
  add_part(text, t.version);
  add_flags(text, t.generated_flags);
  add_flags(text, t.entry_flags);
  add_flags(text, t.link_flags);
  return sha256_bytes(text);
}

// A fresh folder under the system's temporary folder, removed with its contents.
class WorkFolder {
 public:
  WorkFolder() {
    std::string pattern = (fs::temp_directory_path() / "mpo_external_XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("cannot create a temporary folder in " + pattern);
    path_ = pattern;
  }
  ~WorkFolder() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  WorkFolder(const WorkFolder&) = delete;
  WorkFolder& operator=(const WorkFolder&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// A file removed when it goes out of scope unless kept: the object before its rename.
class PartialFile {
 public:
  explicit PartialFile(fs::path path) : path_(std::move(path)) {}
  ~PartialFile() {
    std::error_code ec;
    if (!kept_) fs::remove(path_, ec);
  }
  PartialFile(const PartialFile&) = delete;
  PartialFile& operator=(const PartialFile&) = delete;
  const fs::path& path() const { return path_; }
  void keep() { kept_ = true; }

 private:
  fs::path path_;
  bool kept_ = false;
};

// The first `count` lines, indented, and how many more there were.
std::string first_lines(const std::string& text, std::size_t count) {
  std::istringstream in(text);
  std::string out;
  std::size_t n = 0;
  for (std::string line; std::getline(in, line); ++n)
    if (n < count) out += "  " + line + "\n";
  if (n > count) out += "  (" + std::to_string(n - count) + " more lines)\n";
  if (!out.empty()) out.pop_back();  // the caller's message ends the last line
  return out;
}

std::vector<std::string> with(std::vector<std::string> argv, const std::vector<std::string>& more) {
  argv.insert(argv.end(), more.begin(), more.end());
  return argv;
}

void run_compiler(const std::string& name, const std::string& what, const PluginToolchain& t,
                  const std::vector<std::string>& arguments) {
  const ProcessResult r = run_process(with({t.compiler}, arguments));
  if (r.started && r.exit_code == 0) return;
  throw std::runtime_error("configuration '" + name + "': " + what + " does not compile with " + t.compiler + " (" +
                           (r.started ? "exit code " + std::to_string(r.exit_code) : std::string("not started")) +
                           "); the compiler's first lines:\n" + first_lines(r.output, kCompilerLines));
}

// Compiles the two object files and links them to `object` (a temporary name).
void build_object(const std::string& name, const fs::path& sources, const PluginToolchain& t, const std::string& source_dir,
                  const fs::path& object) {
  const fs::path generated_cpp = sources / name / (name + ".cpp");
  const fs::path generated_o = sources / (name + ".o"), entry_o = sources / "step_plugin_entry.o";
  run_compiler(name, "the generated " + name + "/" + name + ".cpp", t,
               with(t.generated_flags, {"-c", generated_cpp.string(), "-o", generated_o.string()}));
  const fs::path root(source_dir);
  run_compiler(name, "plugin/step_plugin_entry.cpp (with " + name + "/" + name + ".hpp)", t,
               with(t.entry_flags, {"-I", (root / "verification").string(), "-I", root.string(),
                                    "-DMPO_PLUGIN_NAMESPACE=" + name, "-include", (sources / name / (name + ".hpp")).string(),
                                    "-c", (root / kEntrySources[0]).string(), "-o", entry_o.string()}));
  run_compiler(name, "the shared object " + object.filename().string(), t,
               with(t.link_flags, {"-o", object.string(), generated_o.string(), entry_o.string()}));
}

// Each names the TOML file in its error, since the user's configuration is what failed.
PluginToolchain toolchain_for(const EstimatorConfig& config, const std::string& toml) {
  try {
    return find_plugin_toolchain();
  } catch (const std::exception& e) {
    throw std::runtime_error(toml + ": configuration '" + config.name + "' is not compiled into mpo and " + e.what());
  }
}

std::vector<codegen::GeneratedFile> generated_files(const EstimatorConfig& config, const std::string& toml,
                                                    const codegen::GeneratorInputs& inputs) {
  try {
    return codegen::generate_configuration(config, inputs);
  } catch (const std::exception& e) {
    throw std::runtime_error(toml + ": the generator refuses configuration '" + config.name + "': " + e.what());
  }
}

std::string compiled_line(const std::string& name, const std::string& toml, const CompiledObject& object) {
  const std::string who = "mpo verify: " + name + " (" + toml + "): ";
  if (object.reused) return who + "reused the compiled code in " + object.path;
  char seconds[32];
  std::snprintf(seconds, sizeof seconds, "%.1f", object.seconds);
  return who + "compiled the generated code in " + seconds + " s into " + object.path;
}

}  // namespace

std::string default_plugin_cache_dir() {
  if (!environment("MPO_CACHE_DIR").empty()) return environment("MPO_CACHE_DIR");
  if (!environment("XDG_CACHE_HOME").empty()) return (fs::path(environment("XDG_CACHE_HOME")) / "mpo").string();
  if (!environment("HOME").empty()) return (fs::path(environment("HOME")) / ".cache/mpo").string();
  return MPO_PLUGIN_BUILD_CACHE;
}

CompiledObject compile_generated(const std::string& name, const std::vector<codegen::GeneratedFile>& files,
                                 const PluginToolchain& toolchain, const std::string& source_dir, const std::string& cache_dir) {
  CompiledObject c;
  const fs::path final_path = fs::path(cache_dir) / (name + "-" + cache_key(files, toolchain, source_dir) + ".so");
  c.path = final_path.string();
  if (fs::exists(final_path)) {
    c.reused = true;
    return c;
  }
  const Clock::time_point start = Clock::now();
  fs::create_directories(cache_dir);
  WorkFolder work;
  codegen::write_generated(files, (work.path() / "src").string());
  // Named after this process and its work folder, so concurrent runs never share one.
  PartialFile partial(final_path.string() + ".partial-" + std::to_string(getpid()) + "-" +
                      work.path().filename().string());
  build_object(name, work.path() / "src", toolchain, source_dir, partial.path());
  fs::rename(partial.path(), final_path);
  partial.keep();
  c.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return c;
}

std::function<GeneratedStep()> external_step_factory(const EstimatorConfig& config, const std::string& toml,
                                                     const ExternalBuildOptions& o) {
  const PluginToolchain toolchain = toolchain_for(config, toml);  // before the generator's seconds of work
  const std::vector<codegen::GeneratedFile> files = generated_files(config, toml, o.generator);
  const std::string cache_dir = o.cache_dir.empty() ? default_plugin_cache_dir() : o.cache_dir;
  try {
    const CompiledObject object = compile_generated(config.name, files, toolchain, o.source_dir, cache_dir);
    if (o.note) o.note(compiled_line(config.name, toml, object));
    return step_plugin_factory(object.path, config.name);
  } catch (const std::exception& e) {
    throw std::runtime_error(toml + ": " + e.what());
  }
}

}  // namespace mpo::verify
