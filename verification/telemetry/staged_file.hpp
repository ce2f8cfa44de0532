#pragma once
// An output written as it is produced into "<path>.tmp" and renamed over `path` by
// commit(): the project's rule that a file appears whole or not at all
// (model/io/atomic_file.hpp), for a stream whose end is not known in advance.
#include <fstream>
#include <ostream>
#include <string>

namespace mpo::verify {

class StagedFile {
 public:
  // Throws std::runtime_error naming the path when the temporary cannot be created.
  explicit StagedFile(const std::string& path);
  // Removes the temporary when commit() was not reached.
  ~StagedFile();
  StagedFile(const StagedFile&) = delete;
  StagedFile& operator=(const StagedFile&) = delete;

  std::ostream& stream() { return out_; }
  const std::string& path() const { return path_; }
  // Flushes, closes and renames; throws std::runtime_error naming the path on failure.
  void commit();

 private:
  std::string path_;
  std::string temporary_;
  std::ofstream out_;
  bool committed_ = false;
};

}  // namespace mpo::verify
