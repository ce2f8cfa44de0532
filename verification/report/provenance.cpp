#include "report/provenance.hpp"

#include <array>
#include <cstdio>
#include <ctime>

#include <unistd.h>

namespace mpo::report {
namespace {

// A shell word: the path in single quotes, each embedded quote closed and escaped.
std::string quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// The command's standard output, or nullopt when it cannot run or exits non-zero.
std::optional<std::string> run_command(const std::string& command) {
  FILE* pipe = popen((command + " 2>/dev/null").c_str(), "r");
  if (pipe == nullptr) return std::nullopt;
  std::string out;
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) out.append(buffer.data(), n);
  if (pclose(pipe) != 0) return std::nullopt;
  return out;
}

void add_git(Provenance& p, const std::filesystem::path& source_dir) {
  const std::string git = "git -C " + quoted(source_dir.string());
  const auto revision = run_command(git + " rev-parse HEAD");
  if (!revision || revision->size() < 40) return;
  p.git_revision = revision->substr(0, 40);
  if (const auto status = run_command(git + " status --porcelain")) p.git_dirty = !status->empty();
}

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

std::string host_name() {
  char name[256] = {};
  if (gethostname(name, sizeof name - 1) != 0) return "unknown";
  return name;
}

}  // namespace

Provenance collect_provenance(const verify::VerifyRun& run, const std::filesystem::path& source_dir,
                              const Thresholds& thresholds, const plot::Renderer* renderer) {
  Provenance p;
  p.source_dir = source_dir.string();
  add_git(p, source_dir);
  for (const auto& c : run.configurations) p.configuration_hashes.emplace_back(c.name, c.config_hash);
  p.versions = library_versions();
  p.versions.emplace_back("renderer", renderer != nullptr ? renderer->name() : "none");
  for (const auto& l : run.logs) p.logs.push_back(InputLog{l.name, l.kind, l.path, l.sha256, l.size_bytes});
  p.thresholds_file = thresholds.source;
  if (!thresholds.source.empty() && std::filesystem::is_regular_file(thresholds.source))
    p.thresholds_sha256 = verify::sha256_file(thresholds.source);
  p.date_utc = utc_now();
  p.host = host_name();
  return p;
}

}  // namespace mpo::report
