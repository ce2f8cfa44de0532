// Where a report comes from: the source revision, the configurations' hashes, the tools and
// libraries that built and ran it, each input log with its size and SHA-256, when and where.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "backtoback/verify_result.hpp"
#include "plot/renderer.hpp"
#include "fingerprint/sha256.hpp"
#include "report/thresholds.hpp"

namespace mpo::report {

struct InputLog {
  std::string name, kind, path, sha256;
  std::uintmax_t size_bytes = 0;
};

struct Provenance {
  std::string source_dir;
  std::string git_revision = "unknown";     // `git rev-parse HEAD`, "unknown" without git
  std::optional<bool> git_dirty;            // `git status --porcelain` non-empty; unset: unknown
  std::vector<std::pair<std::string, std::string>> configuration_hashes;  // name, hash
  std::vector<std::pair<std::string, std::string>> versions;              // tool or library, version
  std::vector<InputLog> logs;
  std::string thresholds_file, thresholds_sha256;
  std::string date_utc;                     // ISO 8601, "2026-12-13T16:21:23Z"
  std::string host;
};

// `renderer` may be null (no figures drawn); then the renderer is "none".
Provenance collect_provenance(const verify::VerifyRun& run, const std::filesystem::path& source_dir,
                              const Thresholds& thresholds, const plot::Renderer* renderer);

// The compile-time and run-time versions of the compiler and every library linked.
std::vector<std::pair<std::string, std::string>> library_versions();

}  // namespace mpo::report
