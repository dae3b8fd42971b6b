#pragma once
/// @file
/// Output files that appear only when complete.

#include <fstream>
#include <string>

namespace aerocosim {

/// A file written through a temporary beside it and renamed into place by commit(): a
/// command that fails before committing leaves nothing behind (no empty or half file, and an
/// existing file untouched).
/// Closes a stream written in place and throws std::runtime_error naming `path` if any of it
/// (the last buffer included) could not be written: a full disk is an error, not an empty file.
void closeOrThrow(std::ofstream& out, const std::string& path);

class OutputFile {
 public:
  /// Throws std::runtime_error naming the path if the temporary cannot be created.
  explicit OutputFile(std::string path);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  std::ostream& stream() { return out_; }
  /// Flushes and renames into place; throws std::runtime_error naming the path on failure.
  void commit();

 private:
  std::string path_, temporary_;
  std::ofstream out_;
  bool committed_ = false;
};

}  // namespace aerocosim
