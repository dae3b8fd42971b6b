#pragma once
/// @file
/// An LCM log file read by its format, trusting no length it holds.
///
/// An event on disk is a 28-byte big-endian header, the channel name and the message bytes:
/// uint32 sync word 0xEDA1DA01, int64 event number, int64 time stamp [us], int32 channel length,
/// int32 data length, channel (no terminator), data. liblcm's own reader allocates whatever data
/// length it reads and, when that fails, reads into a null pointer (a corrupt length of
/// 0x7fffffff kills the reader). This one maps the file and checks every length against the
/// bytes that are left before it hands an event on.

#include <cstdint>
#include <deque>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace aerocosim {

class LcmLogReader {
 public:
  /// One event; `data` points into the mapped file and stays valid while the reader lives.
  struct Event {
    int64_t eventnum = 0;
    int64_t timestamp = 0;  ///< [us] as the logger stamped it
    std::string channel;
    /// The channel's number in this file: 0 for the first name met, 1 for the next new one, ...
    /// (the same name, the same number, for the reader's life): a per-channel table can be
    /// indexed by it instead of looked up by name.
    int32_t channel_id = -1;
    const uint8_t* data = nullptr;
    int32_t datalen = 0;
    int64_t offset = 0;  ///< where the event starts in the file [bytes]
  };
  /// liblcm refuses longer channel names (LCM_MAX_CHANNEL_NAME_LENGTH): a longer one is damage.
  static constexpr int32_t kMaxChannelLength = 63;
  static constexpr std::size_t kEventHeaderBytes = 4 + 8 + 8 + 4 + 4;

  /// Throws std::runtime_error naming the path if it cannot be opened or mapped.
  explicit LcmLogReader(const std::string& path);
  ~LcmLogReader();
  LcmLogReader(const LcmLogReader&) = delete;
  LcmLogReader& operator=(const LcmLogReader&) = delete;

  /// The next event, nullptr at the end of the file. Bytes where no event starts (no sync word,
  /// or a channel length over the limit) are skipped up to the next sync word; an event whose
  /// lengths run past the end of the file is damage when another event follows (skipped) and
  /// otherwise the end of a truncated file: both are counted.
  const Event* next();
  /// Back to the first event (the counts start again).
  void rewind();

  const std::string& path() const { return path_; }
  int64_t fileBytes() const { return static_cast<int64_t>(size_); }
  /// The channels met so far, by channel_id.
  const std::deque<std::string>& channelNames() const { return channel_names_; }
  /// Bytes skipped so far because no event started there.
  int64_t skippedBytes() const { return skipped_bytes_; }
  /// True once the reader met an event cut short by the end of the file.
  bool truncated() const { return truncated_; }
  /// The bytes of that cut event (0 while the log is not known to be cut).
  int64_t truncatedBytes() const { return truncated_ ? static_cast<int64_t>(size_ - at_) : 0; }

 private:
  bool syncAt(std::size_t at) const;
  /// The first offset from `from` on where a sync word starts, the file size if none.
  std::size_t nextSync(std::size_t from) const;

  /// Hands the pages read so far back to the page cache once they add up to kReleaseBytes, so
  /// reading a log costs a bounded resident set, not the log's size. The mapping is private
  /// and read-only: a page handed back is read again from the file if an earlier event's data
  /// is used after, so every pointer handed out stays valid.
  void releaseReadPages();
  /// The channel_id of the name at `name` (`length` bytes), given a new one if it is new.
  int32_t internChannel(const uint8_t* name, int32_t length);
  /// Asks the CPU for the file's bytes a little ahead of the next event (lcm_log_reader.cpp).
  void prefetchAhead();
  static constexpr std::size_t kReleaseBytes = std::size_t{8} << 20;

  std::string path_;
  const uint8_t* base_ = nullptr;
  std::size_t size_ = 0, at_ = 0;
  std::size_t released_ = 0;    ///< pages below this offset were handed back
  std::size_t prefetched_ = 0;  ///< cache lines below this offset were asked for
  int64_t skipped_bytes_ = 0;
  bool truncated_ = false;
  std::deque<std::string> channel_names_;
  std::unordered_map<std::string_view, int32_t> channel_ids_;  ///< name -> channel_id (a damaged log may hold many)
  /// For each channel, the channel of the event that followed it last: a log repeats one
  /// pattern of channels tick after tick, so this guess is right nearly always and costs one
  /// compare instead of a search.
  std::vector<int32_t> successor_;
  Event event_;
};

}  // namespace aerocosim
