#pragma once
/// @file
/// Small habits of the command line shared by its tools: a "did you mean" hint and output
/// files that appear only when complete (cosim/output_file.h; numbers: cosim/number_text.h).

#include <sys/types.h>

#include <string>
#include <vector>

#include "cosim/number_text.h"  // shortestNumber
#include "cosim/output_file.h"

namespace aerocosim {

/// The candidate nearest to `word` by edit distance, if near enough to be a likely typo
/// (at most a third of its length, and at least 1 edit allowed); "" otherwise.
std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates);
/// " (did you mean 'x'?)" for closestMatch, or "".
std::string didYouMean(const std::string& word, const std::vector<std::string>& candidates);

/// Where `text` stops being valid UTF-8 (a byte offset), or npos if it is valid throughout.
std::size_t invalidUtf8At(const std::string& text);
/// Throws std::invalid_argument if an argument of the command line is not valid UTF-8: the run
/// directory, the scenario and the launch as typed go into JSON files, which hold UTF-8 only.
void requireUtf8Arguments(const std::vector<std::string>& argv);

/// Starts args[0] with args, its standard output and error into log_path (truncated), ending
/// when this process ends (PR_SET_PDEATHSIG). Returns the child's pid; throws if fork fails.
/// `who` names the command in the child's message when the program cannot be started (exit 127).
pid_t startLogged(const std::vector<std::string>& args, const std::string& log_path, const std::string& who);

}  // namespace aerocosim
