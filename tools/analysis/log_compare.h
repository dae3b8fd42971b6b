#pragma once
/// @file
/// Compares two runs message by message: per channel, the sequence of payloads must be
/// byte-identical but for the header's run id and RUN_META's provenance, which differ between
/// launches by design (the order between channels may differ with the transport).

#include <set>
#include <string>
#include <vector>

namespace aerocosim {

struct LogComparison {
  bool identical = true;
  std::string first_difference;  ///< empty when identical
  long messages_compared = 0;
  std::vector<std::string> log_notes;  ///< what each log's reader skipped (RunLog::skippedSummary), if anything
};

/// ignore: channels left out (e.g. HEALTH, which carries wall-clock facts); timing-dependent
/// chatter (hellos, resend requests, LCM_SELF_TEST) is always left out.
LogComparison compareLogs(const std::string& log_a, const std::string& log_b, const std::set<std::string>& ignore);

}  // namespace aerocosim
