#include "staged_file.hpp"

#include <cstdio>
#include <stdexcept>

namespace mpo::verify {

StagedFile::StagedFile(const std::string& path)
    : path_(path), temporary_(path + ".tmp"), out_(temporary_, std::ios::binary | std::ios::trunc) {
  if (!out_) throw std::runtime_error(path_ + ": cannot open " + temporary_ + " for writing");
}

StagedFile::~StagedFile() {
  if (committed_) return;
  out_.close();
  std::remove(temporary_.c_str());
}

void StagedFile::commit() {
  out_.flush();
  const bool written = static_cast<bool>(out_);
  out_.close();
  if (!written) throw std::runtime_error(path_ + ": write failed (disk full?)");
  if (std::rename(temporary_.c_str(), path_.c_str()) != 0) throw std::runtime_error(path_ + ": cannot replace the file");
  committed_ = true;
}

}  // namespace mpo::verify
