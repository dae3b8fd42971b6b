#include "cosim/run_log.h"

#include <algorithm>
#include <functional>
#include <string_view>

#include "cosim/bus.h"
#include "cosim/channels.h"

namespace aerocosim {
namespace {

std::string idList(const std::vector<int64_t>& ids) {
  std::string s;
  for (int64_t id : ids) s += (s.empty() ? "" : ", ") + std::to_string(id);
  return s;
}

}  // namespace

int64_t RunLog::Skipped::total() const {
  int64_t n = unreadable;
  for (const auto& [id, count] : other_runs) n += count;
  for (const auto& [ch, count] : duplicates) n += count;
  return n;
}

RunLog::RunLog(const std::string& path, std::optional<int64_t> run_id) : file_(path) {
  // First pass: which runs the log holds, and whether two launches share one run id (their
  // RUN_META messages differ: another start time, seed or scenario).
  std::map<int64_t, std::size_t> meta_hash;
  std::vector<int64_t> shared;
  std::vector<bool> is_meta;  // by channel_id: the name compared once per channel, not per event
  while (const Event* ev = file_.next()) {
    const auto id = static_cast<std::size_t>(ev->channel_id);
    if (id >= is_meta.size()) {
      is_meta.resize(id + 1, false);
      is_meta[id] = ev->channel == channels::kRunMeta;
    }
    if (!is_meta[id]) continue;
    RawHeader h;
    if (!peekHeader(ev->data, static_cast<std::size_t>(ev->datalen), h)) continue;
    const std::size_t hash =
        std::hash<std::string_view>{}(std::string_view(reinterpret_cast<const char*>(ev->data), ev->datalen));
    const auto [it, first] = meta_hash.emplace(h.run_id, hash);
    if (first)
      run_ids_.push_back(h.run_id);
    else if (it->second != hash && std::find(shared.begin(), shared.end(), h.run_id) == shared.end())
      shared.push_back(h.run_id);
  }
  file_.rewind();
  if (run_id) {
    if (std::find(run_ids_.begin(), run_ids_.end(), *run_id) == run_ids_.end())
      throw AmbiguousLog(path + ": holds no run " + std::to_string(*run_id) +
                         (run_ids_.empty() ? std::string(" (no RUN_META at all)")
                                           : " (its runs: " + idList(run_ids_) + "; `aerocosim info` lists them)"));
    run_id_ = run_id;
  } else if (!run_ids_.empty()) {
    run_id_ = run_ids_.front();
  }
  if (run_id_ && std::find(shared.begin(), shared.end(), *run_id_) != shared.end())
    throw AmbiguousLog(path + ": two launches share run id " + std::to_string(*run_id_) +
                       " in this log (their RUN_META messages differ), so their messages cannot be told apart; "
                       "keep each launch's log apart");
}

const RunLog::Event* RunLog::next() {
  while (const Event* ev = file_.next()) {
    RawHeader h;
    if (!peekHeader(ev->data, static_cast<std::size_t>(ev->datalen), h)) {
      ++skipped_.unreadable;
      continue;
    }
    if (run_id_ && h.run_id != *run_id_) {
      ++skipped_.other_runs[h.run_id];
      continue;
    }
    // One publisher per channel numbers its messages from 0: a seq not above the last one
    // taken is a copy (a log written twice, or a run's log appended to itself).
    const auto id = static_cast<std::size_t>(ev->channel_id);
    if (id >= last_seq_.size()) last_seq_.resize(id + 1, kNoSeq);
    if (last_seq_[id] != kNoSeq && h.seq <= last_seq_[id]) {
      ++skipped_.duplicates[ev->channel];
      continue;
    }
    last_seq_[id] = h.seq;
    return ev;
  }
  return nullptr;
}

void RunLog::rewind() {
  file_.rewind();
  last_seq_.clear();
  skipped_ = Skipped{};
}

const RunLog::Skipped& RunLog::skipped() const {
  skipped_.damaged_bytes = file_.skippedBytes();
  skipped_.truncated = file_.truncated();
  skipped_.truncated_bytes = file_.truncatedBytes();
  return skipped_;
}

std::string RunLog::skippedSummary() const {
  const Skipped& s = skipped();
  if (s.total() == 0 && run_ids_.size() <= 1 && !damaged()) return "";
  std::string line = path();
  if (run_ids_.size() > 1) line += " holds " + std::to_string(run_ids_.size()) + " runs (" + idList(run_ids_) + ")";
  if (run_id_) line += (run_ids_.size() > 1 ? ": took run " : ": run ") + std::to_string(*run_id_);
  std::string parts;
  auto part = [&](const std::string& p) { parts += (parts.empty() ? "" : ", ") + p; };
  for (const auto& [id, n] : s.other_runs)
    part(std::to_string(n) + " events of " +
         (std::find(run_ids_.begin(), run_ids_.end(), id) == run_ids_.end()
              ? "run " + std::to_string(id) + " (no RUN_META)"
              : "run " + std::to_string(id)));
  int64_t dups = 0;
  std::string by_channel;
  for (const auto& [ch, n] : s.duplicates) {
    dups += n;
    by_channel += (by_channel.empty() ? "" : ", ") + ch + " " + std::to_string(n);
  }
  if (dups > 0) part(std::to_string(dups) + " duplicates (" + by_channel + ")");
  if (s.unreadable > 0) part(std::to_string(s.unreadable) + " events without an aerocosim header");
  if (s.damaged_bytes > 0) part(std::to_string(s.damaged_bytes) + " bytes that are no whole event (damaged)");
  if (s.truncated)
    part("the last " + std::to_string(s.truncated_bytes) +
         " bytes, an event cut short by the end of the file (truncated)");
  if (!parts.empty()) line += "; skipped " + parts;
  if (run_ids_.size() > 1) line += " (--run-id picks another run)";
  return line;
}

}  // namespace aerocosim
