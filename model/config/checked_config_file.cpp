#include "model/config/checked_config_file.hpp"

#include <filesystem>

#include "model/config/config.hpp"
#include "model/io/atomic_file.hpp"

namespace mpo {

void write_checked_config(const std::string& path, const std::string& text) {
  const std::string check = path + ".check.toml";
  write_file_atomically(check, [&](std::ostream& o) { o << text; });
  try {
    load_config(check);
  } catch (...) {
    std::filesystem::remove(check);
    throw;
  }
  std::filesystem::rename(check, path);
}

}  // namespace mpo
