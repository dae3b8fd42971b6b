#pragma once
/// @file
/// Small habits of the command line shared by its tools: a "did you mean" hint and output
/// files that appear only when complete (numbers: cosim/number_text.h).

#include <fstream>
#include <string>
#include <vector>

#include "cosim/number_text.h"  // shortestNumber

namespace aerocosim {

/// The candidate nearest to `word` by edit distance, if near enough to be a likely typo
/// (at most a third of its length, and at least 1 edit allowed); "" otherwise.
std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates);
/// " (did you mean 'x'?)" for closestMatch, or "".
std::string didYouMean(const std::string& word, const std::vector<std::string>& candidates);

/// A file written through a temporary beside it and renamed into place by commit(): a
/// command that fails before committing leaves nothing behind (no empty or half file, and an
/// existing file untouched).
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
