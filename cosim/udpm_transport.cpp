#include "cosim/udpm_transport.h"

#include <arpa/inet.h>
#include <poll.h>
#include <sched.h>
#include <sys/uio.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>

#include "cosim/lcm_channel_filter.h"

namespace aerocosim {

namespace {

constexpr uint32_t kMagicShort = 0x4c433032;  // "LC02"
constexpr uint32_t kMagicLong = 0x4c433033;   // "LC03"
// liblcm 1.3.1 on Linux: a message whose channel, terminator and payload fit in this many bytes
// goes in one datagram; a longer one in fragments of at most kFragmentPayload bytes after the
// 20-byte header (the first fragment's count includes the channel and its terminator).
constexpr std::size_t kShortMessageMax = 65499;
constexpr std::size_t kFragmentPayload = 65487;
constexpr std::size_t kShortHeader = 8, kLongHeader = 20;
constexpr std::size_t kChannelMax = 63;                  // LCM_MAX_CHANNEL_NAME_LENGTH
constexpr uint32_t kLongMessageMax = 16u * 1024 * 1024;  // liblcm's bound on a reassembled message
constexpr std::size_t kReassemblySlots = 16;

uint32_t be32(const char* p) {
  uint32_t v;
  std::memcpy(&v, p, 4);
  return ntohl(v);
}
uint16_t be16(const char* p) {
  uint16_t v;
  std::memcpy(&v, p, 2);
  return ntohs(v);
}

int64_t wallMicros() {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<int64_t>(ts.tv_sec) * 1000000 + ts.tv_nsec / 1000;
}

std::string errnoText(const std::string& what) { return what + ": " + std::strerror(errno); }

bool parseInt(const std::string& text, long lo, long hi, long& out) {
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (errno != 0 || *end != '\0' || v < lo || v > hi) return false;
  out = v;
  return true;
}

}  // namespace

bool isUdpmUrl(const std::string& url) { return url.rfind("udpm://", 0) == 0; }

int udpmSpinMicros() {
  const char* text = std::getenv("AEROCOSIM_SPIN_US");
  if (!text) return 50;  // measured: docs/performance.md
  long v = 0;
  if (!parseInt(text, 0, 100000, v))
    throw std::invalid_argument(std::string("AEROCOSIM_SPIN_US='") + text +
                                "' is not a number of microseconds from 0 to 100000 (unset it for the default, 50)");
  return static_cast<int>(v);
}

UdpmAddress parseUdpmUrl(const std::string& url) {
  if (!isUdpmUrl(url)) throw std::invalid_argument("'" + url + "' is not a udpm:// URL");
  UdpmAddress a;
  const std::string rest = url.substr(7);
  const auto q = rest.find('?');
  const std::string network = rest.substr(0, q);
  std::string group = "239.255.76.67";
  if (!network.empty()) {
    const auto colon = network.find(':');
    group = network.substr(0, colon);
    if (colon != std::string::npos) {
      long port = 0;
      if (!parseInt(network.substr(colon + 1), 1, 65535, port))
        throw std::invalid_argument("in LCM URL '" + url + "': the port '" + network.substr(colon + 1) +
                                    "' is not a number from 1 to 65535");
      a.port = static_cast<uint16_t>(port);
    }
  }
  if (inet_aton(group.c_str(), &a.group) == 0 || (ntohl(a.group.s_addr) >> 28) != 0xe)
    throw std::invalid_argument("in LCM URL '" + url + "': '" + group +
                                "' is not a multicast IPv4 address (224.0.0.0 to 239.255.255.255)");
  if (q == std::string::npos) return a;
  std::size_t at = q + 1;
  while (at <= rest.size()) {
    const auto amp = rest.find('&', at);
    const std::string option = rest.substr(at, amp == std::string::npos ? std::string::npos : amp - at);
    at = amp == std::string::npos ? rest.size() + 1 : amp + 1;
    if (option.empty()) continue;
    const auto eq = option.find('=');
    const std::string key = option.substr(0, eq), value = eq == std::string::npos ? "" : option.substr(eq + 1);
    long v = 0;
    if (key == "ttl") {
      if (!parseInt(value, 0, 255, v))
        throw std::invalid_argument("in LCM URL '" + url + "': ttl '" + value + "' is not a number from 0 to 255");
      a.ttl = static_cast<int>(v);
    } else if (key == "recv_buf_size") {
      if (!parseInt(value, 0, 1L << 30, v))
        throw std::invalid_argument("in LCM URL '" + url + "': recv_buf_size '" + value +
                                    "' is not a number of bytes from 0 to 1073741824");
      a.recv_buf_size = static_cast<int>(v);
    } else {
      throw std::invalid_argument("in LCM URL '" + url + "': unknown option '" + key +
                                  "' (a udpm URL takes ttl and recv_buf_size)");
    }
  }
  return a;
}

UdpmTransport::UdpmTransport(const std::string& url, int spin_us) : spin_us_(std::max(spin_us, 0)) {
  const UdpmAddress a = parseUdpmUrl(url);
  fd_ = socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw std::runtime_error(errnoText("cannot open a UDP socket for " + url));
  const auto fail = [&](const std::string& what) {
    const std::string text = errnoText(what + " for " + url);
    close(fd_);
    fd_ = -1;
    throw std::runtime_error(text);
  };
  // Several processes of the host share the group's port, as with liblcm (which sets the same).
  const int one = 1, zero = 0;
  if (setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof(one)) < 0) fail("cannot share the port");
  if (a.recv_buf_size > 0) {
    // As root, beyond net.core.rmem_max (a full buffer loses datagrams: each is a resend).
    if (setsockopt(fd_, SOL_SOCKET, SO_RCVBUFFORCE, &a.recv_buf_size, sizeof(a.recv_buf_size)) < 0)
      setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &a.recv_buf_size, sizeof(a.recv_buf_size));
  }
  sockaddr_in any{};
  any.sin_family = AF_INET;
  any.sin_port = htons(a.port);
  any.sin_addr.s_addr = htonl(INADDR_ANY);
  if (bind(fd_, reinterpret_cast<const sockaddr*>(&any), sizeof(any)) < 0) fail("cannot bind the port");
  // Only our group, not every group some other socket of the host joined on this port.
  setsockopt(fd_, IPPROTO_IP, IP_MULTICAST_ALL, &zero, sizeof(zero));
  ip_mreq join{};
  join.imr_multiaddr = a.group;
  join.imr_interface.s_addr = htonl(INADDR_ANY);
  if (setsockopt(fd_, IPPROTO_IP, IP_ADD_MEMBERSHIP, &join, sizeof(join)) < 0)
    fail("cannot join the multicast group (no multicast route? run with --netns as root, or --inprocess)");
  const unsigned char ttl = static_cast<unsigned char>(a.ttl), loop = 1;
  if (setsockopt(fd_, IPPROTO_IP, IP_MULTICAST_TTL, &ttl, sizeof(ttl)) < 0) fail("cannot set the ttl");
  if (setsockopt(fd_, IPPROTO_IP, IP_MULTICAST_LOOP, &loop, sizeof(loop)) < 0)
    fail("cannot have the host's own datagrams delivered");
  dest_.sin_family = AF_INET;
  dest_.sin_port = htons(a.port);
  dest_.sin_addr = a.group;
  {  // A send needs a route to the group: say so now rather than refuse every message.
    const int probe = socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    const bool routed = probe >= 0 && connect(probe, reinterpret_cast<const sockaddr*>(&dest_), sizeof(dest_)) == 0;
    if (probe >= 0) close(probe);
    if (!routed) fail("no route to the multicast group (run with --netns as root, or --inprocess)");
  }
  buffers_.resize(static_cast<std::size_t>(kBatch) * kDatagramMax);
  msgs_.resize(kBatch);
  iovs_.resize(kBatch);
  froms_.resize(kBatch);
  for (std::size_t k = 0; k < static_cast<std::size_t>(kBatch); ++k) {  // where each datagram of a batch goes
    iovs_[k] = {buffers_.data() + k * kDatagramMax, kDatagramMax};
    msgs_[k].msg_hdr.msg_iov = &iovs_[k];
    msgs_[k].msg_hdr.msg_iovlen = 1;
    msgs_[k].msg_hdr.msg_name = &froms_[k];
  }
  reassembly_.resize(kReassemblySlots);
  installFilter();
}

UdpmTransport::~UdpmTransport() {
  if (fd_ >= 0) close(fd_);
}

// ------------------------------------------------------------------ sending

bool UdpmTransport::publish(ChannelId channel, const void* data, std::size_t size) {
  const std::string& name = channelName(channel);
  if (name.size() > kChannelMax) return false;  // liblcm refuses such names too
  const uint32_t seqno = send_seqno_++;
  const auto send = [&](iovec* iov, int n) {
    msghdr m{};
    m.msg_name = &dest_;
    m.msg_namelen = sizeof(dest_);
    m.msg_iov = iov;
    m.msg_iovlen = static_cast<std::size_t>(n);
    for (;;) {
      if (sendmsg(fd_, &m, 0) >= 0) return true;
      if (errno != EINTR) return false;
    }
  };
  auto* bytes = static_cast<char*>(const_cast<void*>(data));
  const std::size_t payload = name.size() + 1 + size;
  if (payload <= kShortMessageMax) {
    uint32_t header[2] = {htonl(kMagicShort), htonl(seqno)};
    iovec iov[3] = {{header, sizeof(header)}, {const_cast<char*>(name.c_str()), name.size() + 1}, {bytes, size}};
    return send(iov, 3);
  }
  const std::size_t fragments = (payload + kFragmentPayload - 1) / kFragmentPayload;
  if (fragments > 65535 || size > kLongMessageMax) return false;
  std::size_t offset = 0;
  for (std::size_t f = 0; f < fragments; ++f) {
    char header[kLongHeader];
    const uint32_t words[4] = {htonl(kMagicLong), htonl(seqno), htonl(static_cast<uint32_t>(size)),
                               htonl(static_cast<uint32_t>(offset))};
    const uint16_t counts[2] = {htons(static_cast<uint16_t>(f)), htons(static_cast<uint16_t>(fragments))};
    std::memcpy(header, words, 16);
    std::memcpy(header + 16, counts, 4);
    const std::size_t room = f == 0 ? kFragmentPayload - name.size() - 1 : kFragmentPayload;
    const std::size_t n = std::min(room, size - offset);
    iovec iov[3] = {
        {header, kLongHeader}, {const_cast<char*>(name.c_str()), f == 0 ? name.size() + 1 : 0}, {bytes + offset, n}};
    if (!send(iov, 3)) return false;
    offset += n;
  }
  return true;
}

// ------------------------------------------------------------------ subscriptions

int UdpmTransport::subscribe(ChannelId channel, Handler handler, void* context) {
  const int handle = table_.add(*this, channel, handler, context);
  installFilter();
  return handle;
}

int UdpmTransport::subscribePattern(const std::string& regex, Handler handler, void* context) {
  const int handle = table_.addPattern(*this, regex, handler, context);
  installFilter();
  return handle;
}

void UdpmTransport::unsubscribe(int handle) {
  table_.remove(handle);
  installFilter();
}

void UdpmTransport::installFilter() {
  LcmChannelSelection sel;
  for (const auto& s : table_.subscriptions()) {
    if (!s.active) continue;
    if (!s.pattern)
      sel.exact.push_back(channelName(s.channel));
    else if (s.literal_prefix)
      sel.prefixes.push_back(s.prefix);
    else
      sel.everything = true;
  }
  std::vector<sock_filter> program;
  try {
    program = lcmChannelFilter(sel);
  } catch (const std::invalid_argument&) {  // more than the kernel takes: filter here instead
    sel = LcmChannelSelection{};
    sel.everything = true;
    program = lcmChannelFilter(sel);
  }
  sock_fprog fprog{static_cast<unsigned short>(program.size()), program.data()};
  filter_active_ = !sel.everything && setsockopt(fd_, SOL_SOCKET, SO_ATTACH_FILTER, &fprog, sizeof(fprog)) == 0;
  if (!filter_active_) {
    // Everything comes (the kernel refused, or a regex it cannot express); the routes decide.
    int dummy = 0;
    setsockopt(fd_, SOL_SOCKET, SO_DETACH_FILTER, &dummy, sizeof(dummy));
  }
}

// ------------------------------------------------------------------ receiving

ChannelId UdpmTransport::routeOf(std::string_view channel) {
  const ChannelId known = findChannel(channel);
  if (known >= 0) return known;
  // A name we never saw: worth interning only if a pattern wants it (the kernel filter lets
  // through names no exact subscription has only for patterns, or when it is off).
  const std::string name(channel);
  if (!table_.patternWants(name)) return -1;
  if (channelCount() >= kMaxChannels) {
    ++refused_new_channels_;
    return -1;
  }
  return channelId(name);
}

bool UdpmTransport::dispatch(std::string_view channel, const char* data, std::size_t size, int64_t recv_utime) {
  const ChannelId id = routeOf(channel);
  if (id < 0) return false;
  return table_.deliver(id, lcm::ReceiveBuffer{const_cast<char*>(data), static_cast<uint32_t>(size), recv_utime});
}

std::size_t UdpmTransport::heldFragmentBytes() const {
  std::size_t held = 0;
  for (const auto& r : reassembly_)
    if (r.used) held += r.data.size();
  return held;
}

void UdpmTransport::release(Reassembly& r) {
  r.used = false;
  std::vector<char>().swap(r.data);  // long messages are rare: keep no megabytes between them
}

bool UdpmTransport::deliverFragment(const char* p, std::size_t n, const sockaddr_in& from, int64_t recv_utime) {
  if (n < kLongHeader) return ++malformed_, false;
  const uint32_t seqno = be32(p + 4), size = be32(p + 8), offset = be32(p + 12);
  const uint16_t number = be16(p + 16), count = be16(p + 18);
  const char* body = p + kLongHeader;
  std::size_t length = n - kLongHeader;
  if (count == 0 || number >= count || size > kLongMessageMax) return ++malformed_, false;
  Reassembly* slot = nullptr;
  for (auto& r : reassembly_)
    if (r.used && r.from.sin_addr.s_addr == from.sin_addr.s_addr && r.from.sin_port == from.sin_port) slot = &r;
  if (number == 0) {
    const std::size_t name_length = strnlen(body, std::min(length, kChannelMax + 1));
    if (name_length == length || name_length > kChannelMax) return ++malformed_, false;
    if (!slot) {  // a free slot, or the first one (the oldest sender's message is given up)
      slot = &reassembly_[0];
      for (auto& r : reassembly_)
        if (!r.used) {
          slot = &r;
          break;
        }
    }
    // As liblcm, at most 16 MB wait for their fragments in all: forged first fragments from many
    // senders cannot make a process hold more; the others' messages are given up for this one.
    if (heldFragmentBytes() - (slot->used ? slot->data.size() : 0) + size > kLongMessageMax)
      for (auto& r : reassembly_)
        if (&r != slot) release(r);
    slot->used = true;
    slot->from = from;
    slot->seqno = seqno;
    slot->channel.assign(body, name_length);
    slot->data.assign(size, 0);
    slot->fragments_left = count;
    body += name_length + 1;
    length -= name_length + 1;
  } else if (!slot || slot->seqno != seqno) {
    return false;  // its first fragment was lost: the message is (as with liblcm)
  }
  if (offset > size || length > size - offset) {
    release(*slot);
    return ++malformed_, false;
  }
  std::memcpy(slot->data.data() + offset, body, length);
  if (--slot->fragments_left > 0) return false;
  const bool delivered = dispatch(slot->channel, slot->data.data(), slot->data.size(), recv_utime);
  release(*slot);
  return delivered;
}

bool UdpmTransport::deliver(int i) {
  const char* p = buffers_.data() + static_cast<std::size_t>(i) * kDatagramMax;
  const std::size_t n = msgs_[static_cast<std::size_t>(i)].msg_len;
  if ((msgs_[static_cast<std::size_t>(i)].msg_hdr.msg_flags & MSG_TRUNC) || n < kShortHeader)
    return ++malformed_, false;
  const uint32_t magic = be32(p);
  if (magic == kMagicLong) return deliverFragment(p, n, froms_[static_cast<std::size_t>(i)], batch_utime_);
  if (magic != kMagicShort) return ++malformed_, false;
  const char* name = p + kShortHeader;
  const std::size_t room = n - kShortHeader;
  const std::size_t name_length = strnlen(name, std::min(room, kChannelMax + 1));
  if (name_length == room || name_length > kChannelMax) return ++malformed_, false;  // unterminated or too long
  return dispatch(std::string_view(name, name_length), name + name_length + 1, room - name_length - 1, batch_utime_);
}

bool UdpmTransport::receiveBatch() {
  for (auto& m : msgs_) m.msg_hdr.msg_namelen = sizeof(sockaddr_in);  // the kernel shortens it
  batch_next_ = batch_size_ = 0;
  for (;;) {
    const int got = recvmmsg(fd_, msgs_.data(), kBatch, MSG_DONTWAIT, nullptr);
    if (got >= 0) {
      batch_size_ = got;
      datagrams_ += got;
      if (got > 0) batch_utime_ = wallMicros();
      return true;
    }
    if (errno == EAGAIN || errno == EWOULDBLOCK) return true;
    if (errno != EINTR) return false;
  }
}

int UdpmTransport::handleTimeout(int timeout_ms) {
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::milliseconds(std::max(timeout_ms, 0));
  for (;;) {
    while (batch_next_ < batch_size_)
      if (deliver(batch_next_++)) return 1;
    if (!receiveBatch()) return -1;
    if (batch_size_ > 0) continue;
    const auto now = Clock::now();
    if (timeout_ms <= 0 || now >= deadline) return 0;
    if (spin_us_ > 0) {  // look a little longer before sleeping, giving the core to anyone who wants it
      const auto spin_end = std::min(deadline, now + std::chrono::microseconds(spin_us_));
      while (batch_size_ == 0 && Clock::now() < spin_end) {
        sched_yield();
        if (!receiveBatch()) return -1;
      }
      if (batch_size_ > 0) continue;
    }
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
    if (left.count() <= 0) return 0;
    pollfd p{fd_, POLLIN, 0};
    const int ready = poll(&p, 1, static_cast<int>(left.count()));
    if (ready == 0 || (ready < 0 && errno == EINTR)) return 0;  // a signal: let the loop look at it
    if (ready < 0) return -1;
  }
}

}  // namespace aerocosim
