#pragma once
/// @file
/// `aerocosim compare`: runs side by side, as the paper's Table VI compares the rigid and the
/// elastic designs: tracking error, control effort, peak link and motor rates.

#include <string>
#include <vector>

namespace aerocosim {

/// Prints the table (or JSON); table_vi: the paper's Table VI instead (tools/table_vi.h).
/// Returns the exit code.
int compareCommand(const std::vector<std::string>& run_dirs, bool json, bool table_vi = false);

}  // namespace aerocosim
