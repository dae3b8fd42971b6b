#include "logger/log_writer.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace aerocosim {
namespace {

constexpr uint32_t kMagic = 0xEDA1DA01u;

char* putBigEndian(char* p, uint64_t v, int bytes) {
  for (int i = bytes - 1; i >= 0; --i) *p++ = static_cast<char>((v >> (8 * i)) & 0xff);
  return p;
}

}  // namespace

LogWriter::LogWriter(const std::string& path) : path_(path), buffer_(kBufferBytes) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error("logger: cannot create " + path + ": " + std::strerror(errno));
}

LogWriter::~LogWriter() {
  try {
    close();
  } catch (const std::exception&) {  // a destructor cannot report it: close() does
  }
}

void LogWriter::write(int64_t timestamp_us, const std::string& channel, const void* data, std::size_t size) {
  const std::size_t need = 4 + 8 + 8 + 4 + 4 + channel.size() + size;
  if (used_ + need > buffer_.size()) {
    flush();
    if (need > buffer_.size()) buffer_.resize(need);
  }
  char* p = buffer_.data() + used_;
  p = putBigEndian(p, kMagic, 4);
  p = putBigEndian(p, static_cast<uint64_t>(events_), 8);
  p = putBigEndian(p, static_cast<uint64_t>(timestamp_us), 8);
  p = putBigEndian(p, channel.size(), 4);
  p = putBigEndian(p, size, 4);
  std::memcpy(p, channel.data(), channel.size());
  p += channel.size();
  if (size > 0) std::memcpy(p, data, size);
  used_ += need;
  ++events_;
}

void LogWriter::flush() {
  std::size_t done = 0;
  while (done < used_) {
    const ssize_t n = ::write(fd_, buffer_.data() + done, used_ - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw std::runtime_error("logger: write failed on " + path_ + " (disk full?): " + std::strerror(errno));
    done += static_cast<std::size_t>(n);
  }
  used_ = 0;
}

void LogWriter::close() {
  if (fd_ < 0) return;
  const int fd = fd_;
  try {
    flush();
  } catch (...) {
    ::close(fd);
    fd_ = -1;
    throw;
  }
  fd_ = -1;
  if (::close(fd) != 0) throw std::runtime_error("logger: closing " + path_ + " failed: " + std::strerror(errno));
}

}  // namespace aerocosim
