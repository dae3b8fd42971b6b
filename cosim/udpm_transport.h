#pragma once
/// @file
/// The transport between processes: LCM's udpm wire protocol (liblcm 1.3.1's, so lcm-spy,
/// lcm-logger, the Java bindings and any liblcm program share the bus), on a socket of our own:
///  - one thread: no receive thread and notify pipe as in liblcm's udpm, where every datagram
///    costs two wake-ups (the receive thread's and then the main thread's);
///  - the kernel drops what the process does not read (lcm_channel_filter.h), so a process
///    wakes only for its own inputs: the controller no longer wakes for each plant tick's truth;
///  - a process about to sleep first looks for datagrams a few tens of microseconds
///    (`spin_us`), yielding its core meanwhile: on a virtual machine the wake-up of a halted
///    core costs tens of microseconds, as much as the peer's whole answer, and in lockstep the
///    answer usually comes within that time;
///  - datagrams are taken in batches (recvmmsg) when several wait.
/// What is handed to the subscribers (channel and bytes) is what liblcm hands them, in arrival
/// order, so payloads and logs are unchanged.

#include <netinet/in.h>
#include <sys/socket.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "cosim/subscription_table.h"
#include "cosim/transport.h"

namespace aerocosim {

/// The parts of a udpm URL: udpm://GROUP:PORT?ttl=N&recv_buf_size=BYTES (liblcm's syntax and
/// defaults: 239.255.76.67:7667, ttl 0).
struct UdpmAddress {
  in_addr group{};
  uint16_t port = 7667;
  int ttl = 0;
  int recv_buf_size = 0;  ///< 0: the system's default
};
/// Parses a udpm:// URL; throws std::invalid_argument naming the part that is wrong.
UdpmAddress parseUdpmUrl(const std::string& url);
bool isUdpmUrl(const std::string& url);
/// How long a process looks for a datagram before it sleeps: 50 us, or AEROCOSIM_SPIN_US from
/// the environment (0: never; for a machine where every core is wanted). Throws
/// std::invalid_argument naming the variable if it is not a number of microseconds.
int udpmSpinMicros();

class UdpmTransport final : public Transport {
 public:
  /// Joins the URL's group; throws std::runtime_error with the reason if it cannot.
  /// spin_us: how long handleTimeout looks for a datagram before it sleeps (0: sleeps at once).
  explicit UdpmTransport(const std::string& url, int spin_us = 0);
  ~UdpmTransport() override;

  bool publish(ChannelId channel, const void* data, std::size_t size) override;
  int subscribe(ChannelId channel, Handler handler, void* context) override;
  int subscribePattern(const std::string& regex, Handler handler, void* context) override;
  void unsubscribe(int handle) override;
  /// Dispatches one message to its subscribers (waiting up to timeout_ms for one): 1, 0 if
  /// none came, -1 on a socket error.
  int handleTimeout(int timeout_ms) override;
  int waitFd() override { return fd_; }

  /// As for LcmTransport: names heard through a pattern are interned up to this many channels.
  static constexpr std::size_t kMaxChannels = 4096;
  int64_t refusedNewChannels() const { return refused_new_channels_; }
  /// What the kernel handed us (after its filter), and of that what was not LCM's or was cut.
  int64_t datagramsReceived() const { return datagrams_; }
  int64_t malformedDatagrams() const { return malformed_; }
  /// Bytes held for long messages whose fragments are still to come (at most 16 MB in all).
  std::size_t heldFragmentBytes() const;
  /// Whether the kernel filters for us (false: it refused the program; every datagram comes).
  bool kernelFilterActive() const { return filter_active_; }

 private:
  /// A long message being put together from the fragments of one sender.
  struct Reassembly {
    sockaddr_in from{};
    uint32_t seqno = 0;
    std::string channel;
    std::vector<char> data;
    uint16_t fragments_left = 0;
    bool used = false;
  };
  static constexpr int kBatch = 16;
  static constexpr std::size_t kDatagramMax = 65536;

  void onNewChannel(ChannelId id) override { table_.onNewChannel(*this, id); }
  void installFilter();
  /// Takes what waits in the socket (without blocking) into the batch; false on a socket error.
  bool receiveBatch();
  /// Hands datagram i of the batch to its subscribers: true if anyone had it.
  bool deliver(int i);
  bool dispatch(std::string_view channel, const char* data, std::size_t size, int64_t recv_utime);
  void release(Reassembly& r);
  bool deliverFragment(const char* p, std::size_t n, const sockaddr_in& from, int64_t recv_utime);
  ChannelId routeOf(std::string_view channel);

  int fd_ = -1;
  int spin_us_ = 0;
  sockaddr_in dest_{};
  uint32_t send_seqno_ = 0;
  bool filter_active_ = false;

  SubscriptionTable table_;

  std::vector<char> buffers_;  ///< kBatch datagrams of kDatagramMax bytes
  std::vector<mmsghdr> msgs_;
  std::vector<iovec> iovs_;
  std::vector<sockaddr_in> froms_;
  int batch_size_ = 0, batch_next_ = 0;
  int64_t batch_utime_ = 0;
  std::vector<Reassembly> reassembly_;

  int64_t refused_new_channels_ = 0;
  int64_t datagrams_ = 0;
  int64_t malformed_ = 0;
};

}  // namespace aerocosim
