// SHA-256 of input logs and texts (OpenSSL's libcrypto), as lowercase hex, for the
// provenance: a reader can check that a report was made from the files they hold.
#pragma once

#include <filesystem>
#include <string>

namespace mpo::report {

// Throws std::runtime_error naming the file when it cannot be read.
std::string sha256_file(const std::filesystem::path& path);
std::string sha256_text(const std::string& text);

}  // namespace mpo::report
