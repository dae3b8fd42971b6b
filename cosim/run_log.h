#pragma once
/// @file
/// One run's events from a log that may hold more: two logs concatenated or interleaved, a
/// plain lcm-logger capture of two launches on one URL, every event written twice. Every tool
/// that reads a log reads it through this, so none mixes runs or counts a tick twice.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "cosim/bus.h"
#include "cosim/lcm_log_reader.h"

namespace aerocosim {

/// A log whose run cannot be told apart: a --run-id it does not hold, two launches that share a
/// run id. Tools exit 1 for it.
struct AmbiguousLog : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Decodes a logged message of type Msg without trusting its counts: false if the bytes are not
/// one whole Msg (another fingerprint, an array count the bytes cannot hold, a decode that ends
/// short of the bytes or past them).
template <typename Msg>
bool decodeChecked(const void* data, int32_t size, Msg& out) {
  if (size < 0 || checkMessage(data, static_cast<std::size_t>(size), Msg::getHash(), nullptr)) return false;
  try {
    return out.decode(data, 0, size) == size;
  } catch (const std::exception&) {  // an allocation the counts asked for
    return false;
  }
}

class RunLog {
 public:
  using Event = LcmLogReader::Event;
  /// What was left out of the chosen run, by why.
  struct Skipped {
    std::map<int64_t, int64_t> other_runs;      ///< run id -> events
    std::map<std::string, int64_t> duplicates;  ///< channel -> events whose seq was taken already
    int64_t unreadable = 0;                     ///< events too short for an aerocosim header
    int64_t damaged_bytes = 0;                  ///< bytes where no event started (the file reader's)
    bool truncated = false;                     ///< the file ends inside an event
    int64_t truncated_bytes = 0;                ///< the bytes of that last, cut event
    int64_t total() const;
  };

  /// Opens the log and finds the runs it holds (the run ids of its RUN_META messages). `run_id`:
  /// the run to take; by default the first RUN_META's. Throws AmbiguousLog for a run id the log
  /// does not hold or one shared by two launches (RUN_META messages that differ), and
  /// std::runtime_error for a file that cannot be read.
  explicit RunLog(const std::string& path, std::optional<int64_t> run_id = std::nullopt);

  /// The chosen run's next event, each (channel, seq) once and in file order; nullptr at the
  /// end. Before the chosen run is known (a log with no RUN_META) every readable event is taken.
  const Event* next();
  /// Back to the first event (the skip counts start again).
  void rewind();

  const std::string& path() const { return file_.path(); }
  int64_t fileBytes() const { return file_.fileBytes(); }
  /// The names of the events' channel_id (the file's channels met so far).
  const std::deque<std::string>& channelNames() const { return file_.channelNames(); }
  /// The run ids of the log's RUN_META messages, in order of first appearance.
  const std::vector<int64_t>& runIds() const { return run_ids_; }
  /// The run taken; nullopt for a log without RUN_META.
  std::optional<int64_t> runId() const { return run_id_; }
  const Skipped& skipped() const;
  /// True when the file reader skipped bytes that are no whole event or met an event cut by the
  /// end of the file: what it read is right, but something that was written is missing.
  bool damaged() const { return file_.skippedBytes() > 0 || file_.truncated(); }
  /// One line naming what was skipped ("" if nothing), e.g. "log.lcm holds 2 runs (7, 9): took
  /// run 7; skipped 3001 events of run 9, 12 duplicates (PLANT_STATE 12)", or "log.lcm: run 7;
  /// skipped 96 bytes that are no whole event (damaged)".
  std::string skippedSummary() const;

 private:
  LcmLogReader file_;
  std::vector<int64_t> run_ids_;
  std::optional<int64_t> run_id_;
  static constexpr int64_t kNoSeq = INT64_MIN;
  std::vector<int64_t> last_seq_;  // channel_id -> last seq taken (kNoSeq: none yet)
  mutable Skipped skipped_;
};

}  // namespace aerocosim
