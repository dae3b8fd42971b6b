#include "tools/analysis/log_compare.h"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <vector>

#include "aerocosim/run_meta_t.hpp"

#include "cosim/channels.h"
#include "cosim/run_log.h"

namespace aerocosim {
namespace {

using Payloads = std::map<std::string, std::vector<std::string>>;

/// Where header_t.run_id sits in an encoded message: after the 8-byte type fingerprint and
/// three int64 fields (sim_time_ns, tick, seq).
constexpr std::size_t kRunIdOffset = 8 + 3 * 8;

/// RUN_META's bytes with the launch's provenance (build, host, command line, start time) blanked:
/// like the run id, it differs between launches of one experiment. Undecodable bytes stay as
/// they are (and differ, or not, as they are).
std::string withoutProvenance(std::string bytes) {
  run_meta_t m;
  if (!decodeChecked(bytes.data(), static_cast<int32_t>(bytes.size()), m)) return bytes;
  m.revision.clear();
  m.revision_dirty = false;
  m.version.clear();
  m.build_type.clear();
  m.build_date.clear();
  m.host.clear();
  m.command_line.clear();
  m.started_utc.clear();
  std::string out(static_cast<std::size_t>(m.getEncodedSize()), '\0');
  m.encode(out.data(), 0, static_cast<int>(out.size()));
  return out;
}

Payloads readPayloads(const std::string& path, const std::set<std::string>& ignore, std::vector<std::string>& notes) {
  RunLog log(path);  // the first run of the log, each message once
  Payloads p;
  while (const RunLog::Event* ev = log.next()) {
    if (ignore.count(ev->channel) || channels::isTimingDependent(ev->channel) || channels::isWallClock(ev->channel))
      continue;
    std::string bytes(reinterpret_cast<const char*>(ev->data), static_cast<std::size_t>(ev->datalen));
    // The run id differs between launches by design: compare payloads without it.
    if (bytes.size() >= kRunIdOffset + 8) std::fill(bytes.begin() + kRunIdOffset, bytes.begin() + kRunIdOffset + 8, 0);
    if (ev->channel == channels::kRunMeta) bytes = withoutProvenance(std::move(bytes));
    p[ev->channel].push_back(std::move(bytes));
  }
  if (std::string note = log.skippedSummary(); !note.empty()) notes.push_back(std::move(note));
  return p;
}

}  // namespace

LogComparison compareLogs(const std::string& log_a, const std::string& log_b, const std::set<std::string>& ignore) {
  LogComparison r;
  const Payloads a = readPayloads(log_a, ignore, r.log_notes), b = readPayloads(log_b, ignore, r.log_notes);
  auto differ = [&](const std::string& what) {
    r.identical = false;
    r.first_difference = what;
    return r;
  };
  for (const auto& [ch, msgs] : a) {
    const auto it = b.find(ch);
    if (it == b.end()) return differ("channel " + ch + " only in " + log_a);
    if (it->second.size() != msgs.size())
      return differ("channel " + ch + ": " + std::to_string(msgs.size()) + " vs " + std::to_string(it->second.size()) +
                    " messages");
    for (std::size_t i = 0; i < msgs.size(); ++i) {
      if (msgs[i] != it->second[i]) return differ("channel " + ch + ": message " + std::to_string(i) + " differs");
      ++r.messages_compared;
    }
  }
  for (const auto& [ch, msgs] : b)
    if (!a.count(ch)) return differ("channel " + ch + " only in " + log_b);
  return r;
}

}  // namespace aerocosim
