#pragma once
/// @file
/// Small habits of the command line shared by its tools: a "did you mean" hint, numbers in
/// their shortest round-trip form, and output files that appear only when complete.

#include <fstream>
#include <string>
#include <vector>

namespace aerocosim {

/// The candidate nearest to `word` by edit distance, if near enough to be a likely typo
/// (at most a third of its length, and at least 1 edit allowed); "" otherwise.
std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates);
/// " (did you mean 'x'?)" for closestMatch, or "".
std::string didYouMean(const std::string& word, const std::vector<std::string>& candidates);

/// The shortest text that reads back as exactly `x` ("0.2", not "0.20000000000000001");
/// "nan", "inf", "-inf" for the non-finite.
std::string shortestNumber(double x);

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
