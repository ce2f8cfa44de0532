// SHA-256 (OpenSSL's libcrypto) of files and byte strings, as lowercase hex: the input
// logs' fingerprints in a report's provenance.
#pragma once

#include <string>

namespace mpo::verify {

// Throws std::runtime_error naming the file when it cannot be read.
std::string sha256_file(const std::string& path);
std::string sha256_bytes(const std::string& bytes);

}  // namespace mpo::verify
