#pragma once
/// @file
/// The last N encoded messages of one channel, kept to answer resend requests: slot s % N holds
/// seq s. All slots live in one allocation of N equal strides (twice the largest message so
/// far), so a channel's first message costs one allocation, not N, and the memory is left
/// untouched until messages fill it (a freshly allocated block of this size is mapped lazily).

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <vector>

namespace aerocosim {

class MessageHistory {
 public:
  explicit MessageHistory(std::size_t slots) : slots_(slots) {}

  /// Room for a message of `size` bytes as seq s; the caller writes exactly `size` bytes there.
  /// Only a message larger than every stride so far (a barrier gaining channels: rare)
  /// reallocates, moving the kept messages along.
  char* prepare(int64_t s, std::size_t size) {
    if (size > stride_ || !bytes_) grow(size);
    const std::size_t i = index(s);
    sizes_[i] = size;
    return bytes_.get() + i * stride_;
  }
  const char* data(int64_t s) const { return bytes_.get() + index(s) * stride_; }
  std::size_t size(int64_t s) const { return sizes_.empty() ? 0 : sizes_[index(s)]; }

 private:
  std::size_t index(int64_t s) const { return static_cast<std::size_t>(s) % slots_; }
  void grow(std::size_t size) {
    const std::size_t stride = std::max<std::size_t>(64, 2 * size);
    std::unique_ptr<char[]> bigger(new char[slots_ * stride]);  // not value-initialized: untouched
    if (sizes_.empty()) sizes_.assign(slots_, 0);
    for (std::size_t i = 0; i < slots_; ++i)
      if (sizes_[i] > 0) std::memcpy(bigger.get() + i * stride, bytes_.get() + i * stride_, sizes_[i]);
    bytes_ = std::move(bigger);
    stride_ = stride;
  }

  std::size_t slots_;
  std::size_t stride_ = 0;
  std::unique_ptr<char[]> bytes_;
  std::vector<std::size_t> sizes_;  ///< bytes in each slot (0: empty)
};

}  // namespace aerocosim
