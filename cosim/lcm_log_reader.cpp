#include "cosim/lcm_log_reader.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace aerocosim {
namespace {

constexpr uint32_t kSyncWord = 0xEDA1DA01u;
/// The same, byte by byte as it stands in the file (big-endian): what a cut one begins with.
constexpr uint8_t kSyncBytes[4] = {0xED, 0xA1, 0xDA, 0x01};
constexpr std::size_t kPrefetchBytes = 4096;

uint64_t bigEndian(const uint8_t* p, int bytes) {
  uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) v = (v << 8) | p[i];
  return v;
}

}  // namespace

LcmLogReader::LcmLogReader(const std::string& path) : path_(path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error(path + ": cannot open the log: " + std::strerror(errno));
  struct stat st;
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw std::runtime_error(path + ": not a regular file (a log is one)");
  }
  size_ = static_cast<std::size_t>(st.st_size);
  if (size_ > 0) {
    void* m = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE, fd, 0);
    if (m == MAP_FAILED) {
      const int err = errno;
      ::close(fd);
      throw std::runtime_error(path + ": cannot map the log: " + std::strerror(err));
    }
    base_ = static_cast<const uint8_t*>(m);
    ::madvise(m, size_, MADV_SEQUENTIAL);
  }
  ::close(fd);
}

LcmLogReader::~LcmLogReader() {
  if (base_) ::munmap(const_cast<uint8_t*>(base_), size_);
}

bool LcmLogReader::syncAt(std::size_t at) const { return at + 4 <= size_ && bigEndian(base_ + at, 4) == kSyncWord; }

std::size_t LcmLogReader::nextSync(std::size_t from) const {
  while (from < size_ && !syncAt(from)) ++from;
  return std::min(from, size_);
}

int32_t LcmLogReader::internChannel(const uint8_t* name, int32_t length) {
  const std::string_view view(reinterpret_cast<const char*>(name), static_cast<std::size_t>(length));
  const int32_t previous = event_.channel_id;
  if (previous >= 0) {
    const int32_t guess = successor_[static_cast<std::size_t>(previous)];
    if (guess >= 0 && channel_names_[static_cast<std::size_t>(guess)] == view) return guess;
  }
  auto it = channel_ids_.find(view);
  if (it == channel_ids_.end()) {  // a new channel (the map's keys view the deque's names, which never move)
    channel_names_.emplace_back(view);
    successor_.push_back(-1);
    it = channel_ids_.emplace(channel_names_.back(), static_cast<int32_t>(channel_names_.size() - 1)).first;
  }
  if (previous >= 0) successor_[static_cast<std::size_t>(previous)] = it->second;
  return it->second;
}

void LcmLogReader::rewind() {
  at_ = 0;
  prefetched_ = 0;
  released_ = 0;
  skipped_bytes_ = 0;
  truncated_ = false;
}

void LcmLogReader::prefetchAhead() {
  // Each event's header is the first touch of its bytes, at a stride the hardware prefetcher
  // does not follow across pages: waiting for it was most of the reader's time (an event
  // every ~300 bytes, a cache miss each). Every cache line up to kPrefetchBytes ahead is asked
  // for once, while the caller works on this event.
  const std::size_t until = std::min(size_, at_ + kPrefetchBytes);
  if (prefetched_ < at_) prefetched_ = at_;
  for (; prefetched_ < until; prefetched_ += 64) __builtin_prefetch(base_ + prefetched_);
}

void LcmLogReader::releaseReadPages() {
  if (at_ < released_ + kReleaseBytes) return;
  static const std::size_t page = static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
  const std::size_t to = at_ / page * page;  // the page the next event starts in is kept
  if (to > released_) ::madvise(const_cast<uint8_t*>(base_) + released_, to - released_, MADV_DONTNEED);
  released_ = to;
}

const LcmLogReader::Event* LcmLogReader::next() {
  releaseReadPages();
  while (at_ < size_ && !truncated_) {
    if (!syncAt(at_)) {  // garbage: on to the next sync word, unless a cut sync word ends the file
      if (size_ - at_ < 4 && std::memcmp(base_ + at_, kSyncBytes, size_ - at_) == 0) {
        truncated_ = true;
        break;
      }
      const std::size_t found = nextSync(at_ + 1);
      skipped_bytes_ += static_cast<int64_t>(found - at_);
      at_ = found;
      continue;
    }
    if (size_ - at_ < kEventHeaderBytes) {
      truncated_ = true;
      break;
    }
    const uint8_t* h = base_ + at_;
    const auto channel_len = static_cast<int32_t>(bigEndian(h + 20, 4));
    const auto data_len = static_cast<int32_t>(bigEndian(h + 24, 4));
    if (channel_len <= 0 || channel_len > kMaxChannelLength || data_len < 0) {
      // A sync word inside a message's bytes, or a damaged header: not an event.
      skipped_bytes_ += 1;
      ++at_;
      continue;
    }
    const std::size_t left = size_ - at_ - kEventHeaderBytes;
    if (static_cast<std::size_t>(channel_len) + static_cast<std::size_t>(data_len) > left) {
      // The lengths run past the end: a damaged length if another event follows, else a cut file.
      const std::size_t found = nextSync(at_ + 1);
      if (found >= size_) {
        truncated_ = true;
        break;
      }
      skipped_bytes_ += static_cast<int64_t>(found - at_);
      at_ = found;
      continue;
    }
    event_.eventnum = static_cast<int64_t>(bigEndian(h + 4, 8));
    event_.timestamp = static_cast<int64_t>(bigEndian(h + 12, 8));
    const int32_t id = internChannel(h + kEventHeaderBytes, channel_len);
    if (id != event_.channel_id) event_.channel = channel_names_[static_cast<std::size_t>(id)];
    event_.channel_id = id;
    event_.data = h + kEventHeaderBytes + channel_len;
    event_.datalen = data_len;
    event_.offset = static_cast<int64_t>(at_);
    at_ += kEventHeaderBytes + static_cast<std::size_t>(channel_len) + static_cast<std::size_t>(data_len);
    prefetchAhead();
    return &event_;
  }
  return nullptr;
}

}  // namespace aerocosim
