#pragma once
/// @file
/// Writes an LCM event log (the format lcm::LogFile writes and lcm-logplayer reads: per event
/// the magic 0xEDA1DA01, event number, time stamp, channel and data lengths, big-endian, then
/// the channel name and the data) through one large buffer: a write(2) per megabyte instead of
/// five stdio calls per event, and never a seek.

#include <cstdint>
#include <string>
#include <vector>

namespace aerocosim {

class LogWriter {
 public:
  /// Creates `path` (an existing file is an error: nothing is overwritten). Throws on failure.
  explicit LogWriter(const std::string& path);
  ~LogWriter();
  LogWriter(const LogWriter&) = delete;
  LogWriter& operator=(const LogWriter&) = delete;

  /// Appends one event (numbered from 0); throws std::runtime_error if the disk refuses.
  void write(int64_t timestamp_us, const std::string& channel, const void* data, std::size_t size);
  /// Hands what is buffered to the kernel (a crash of this process then loses nothing).
  void flush();
  /// Flushes and closes; throws if the last write fails.
  void close();
  int64_t events() const { return events_; }

 private:
  static constexpr std::size_t kBufferBytes = 1 << 20;
  std::string path_;
  int fd_ = -1;
  std::vector<char> buffer_;
  std::size_t used_ = 0;
  int64_t events_ = 0;
};

}  // namespace aerocosim
