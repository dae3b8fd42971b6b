/// @file
/// aerocosim-test-garbage (test only): sprays malformed traffic on every aerocosim channel of
/// a udpm URL for a while, as a stray or hostile LCM tool on the host could: short datagrams,
/// random bytes, wrong fingerprints with huge seqs, other types' valid messages (right run id),
/// right fingerprints with a garbage body, raw non-LCM datagrams, unterminated channel names and
/// bogus fragments of LCM's large-message framing (fields liblcm's own checks survive, see kind 8).
/// It learns the run id by listening, so the garbage also carries the run's own id.
///
/// usage: aerocosim-test-garbage GROUP PORT SECONDS RATE_HZ [SEED]
/// Sends to GROUP:PORT with ttl 0 (never off the host). Prints what it sent on stdout.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <lcm/lcm-cpp.hpp>

#include "aerocosim/actuator_cmd_t.hpp"
#include "aerocosim/sensor_joint_t.hpp"

#include "cosim/bus.h"
#include "vehicles/builtin_vehicles.h"

namespace {

std::atomic<bool> g_stop{false};
void onStop(int) { g_stop = true; }

const std::vector<std::string> kChannels = {"TICK",
                                            "PLANT_STATE",
                                            "RUN_META",
                                            "HEALTH",
                                            "SENSOR_POSITION",
                                            "SENSOR_ATTITUDE",
                                            "SENSOR_JOINT",
                                            "ACTUATOR_CMD",
                                            "REFERENCE",
                                            "EVENT_PLANT",
                                            "EVENT_CONTROLLER",
                                            "DONE_SENSOR",
                                            "DONE_CONTROLLER",
                                            "DONE_LOGGER",
                                            "HELLO_SENSOR",
                                            "HELLO_CONTROLLER",
                                            "HELLO_LOGGER",
                                            "RESEND_PLANT",
                                            "RESEND_SENSOR",
                                            "RESEND_CONTROLLER",
                                            "RESEND_LOGGER"};

void putBigEndian64(std::string& s, std::size_t at, int64_t v) {
  for (int i = 7; i >= 0; --i) {
    s[at + static_cast<std::size_t>(i)] = static_cast<char>(v & 0xff);
    v = static_cast<int64_t>(static_cast<uint64_t>(v) >> 8);
  }
}

struct RunIdListener {
  int64_t run_id = -1;
  void on(const lcm::ReceiveBuffer* rb, const std::string& channel) {
    int64_t hash = 0;
    bool (*decodes)(const void*, std::size_t) = nullptr;
    aerocosim::RawHeader h;
    if (run_id < 0 && aerocosim::expectedTypeOf(channel, hash, decodes) &&
        !aerocosim::checkMessage(rb->data, rb->data_size, hash, decodes) &&
        aerocosim::peekHeader(rb->data, rb->data_size, h))
      run_id = h.run_id;
  }
};

}  // namespace

int main(int argc, char** argv) {
  aerocosim::registerBuiltinVehicles();  // the vehicles' channels and types, as the components know them
  if (argc < 5) {
    std::fprintf(stderr, "usage: %s GROUP PORT SECONDS RATE_HZ [SEED]\n", argv[0]);
    return 2;
  }
  const std::string group = argv[1];
  const int port = std::atoi(argv[2]);
  const double seconds = std::atof(argv[3]);
  const double rate_hz = std::atof(argv[4]);
  std::mt19937_64 rng(argc > 5 ? std::strtoull(argv[5], nullptr, 10) : 1);
  std::signal(SIGTERM, onStop);  // stopped by the test when the run is over: still say what was sent
  std::signal(SIGINT, onStop);

  const std::string url = "udpm://" + group + ":" + std::to_string(port) + "?ttl=0";
  lcm::LCM lcm(url);
  if (!lcm.good()) {
    std::fprintf(stderr, "garbage: cannot open %s\n", url.c_str());
    return 1;
  }
  RunIdListener listener;
  lcm.subscribe(".*", &RunIdListener::on, &listener);

  // Raw datagrams (not LCM's framing) go through a plain socket, ttl 0, to the same group.
  const int fd = socket(AF_INET, SOCK_DGRAM, 0);
  unsigned char ttl = 0, loop = 1;
  setsockopt(fd, IPPROTO_IP, IP_MULTICAST_TTL, &ttl, sizeof(ttl));
  setsockopt(fd, IPPROTO_IP, IP_MULTICAST_LOOP, &loop, sizeof(loop));
  sockaddr_in dest{};
  dest.sin_family = AF_INET;
  dest.sin_port = htons(static_cast<uint16_t>(port));
  inet_aton(group.c_str(), &dest.sin_addr);

  auto bytes = [&](std::size_t n) {
    std::string s(n, '\0');
    for (auto& c : s) c = static_cast<char>(rng() & 0xff);
    return s;
  };
  auto withHeader = [&](int64_t fingerprint, std::size_t total) {
    std::string s = bytes(std::max<std::size_t>(total, aerocosim::kMinMessageBytes));
    putBigEndian64(s, 0, fingerprint);
    putBigEndian64(s, 8, 0);                                  // sim time
    putBigEndian64(s, 16, 0);                                 // tick
    putBigEndian64(s, 24, static_cast<int64_t>(rng() >> 2));  // a huge seq
    putBigEndian64(s, 32, listener.run_id);                   // the run's own id
    return s;
  };

  long sent[9] = {0};
  const auto start = std::chrono::steady_clock::now();
  const auto period = std::chrono::duration<double>(1.0 / rate_hz);
  auto next = start;
  while (!g_stop && std::chrono::steady_clock::now() - start < std::chrono::duration<double>(seconds)) {
    lcm.handleTimeout(0);
    const std::string& channel = kChannels[rng() % kChannels.size()];
    const int kind = static_cast<int>(rng() % 9);
    std::string m;
    switch (kind) {
      case 0:
        m = bytes(rng() % aerocosim::kMinMessageBytes);
        break;  // short
      case 1:
        m = bytes(aerocosim::kMinMessageBytes + rng() % 300);
        break;  // random
      case 2:
        m = withHeader(static_cast<int64_t>(rng()), 40 + rng() % 100);
        break;   // wrong fingerprint
      case 3: {  // a valid message of another type, with the run's id
        if (rng() % 2) {
          aerocosim::actuator_cmd_t a{};
          a.header.run_id = listener.run_id;
          a.header.seq = static_cast<int64_t>(rng() % 4);
          a.nu = 3;
          a.u = {1e9, 0.0, 0.0};
          m.resize(static_cast<std::size_t>(a.getEncodedSize()));
          a.encode(m.data(), 0, static_cast<int>(m.size()));
        } else {
          aerocosim::sensor_joint_t j{};
          j.header.run_id = listener.run_id;
          j.header.seq = static_cast<int64_t>(rng() % 4);
          m.resize(static_cast<std::size_t>(j.getEncodedSize()));
          j.encode(m.data(), 0, static_cast<int>(m.size()));
        }
        if (channel == "ACTUATOR_CMD" || channel == "SENSOR_JOINT") m[0] ^= 0x5a;  // keep it the wrong type
        break;
      }
      case 4: {  // the channel's own fingerprint, a garbage body (often a forged array count)
        int64_t hash = 0;
        bool (*decodes)(const void*, std::size_t) = nullptr;
        aerocosim::expectedTypeOf(channel, hash, decodes);
        m = withHeader(hash, 41 + rng() % 60);
        break;
      }
      default:
        break;  // raw kinds below
    }
    if (kind <= 4) {
      lcm.publish(channel, m.data(), static_cast<unsigned int>(m.size()));
    } else {
      std::string d;
      if (kind == 5) {  // not LCM at all
        d = bytes(rng() % 64);
      } else if (kind == 6) {  // LCM short framing, channel name not terminated in the datagram
        d = std::string("LC02", 4) + bytes(4) + channel;
      } else if (kind == 7) {  // LCM short framing, a channel name and a few bytes only
        d = std::string("LC02", 4) + bytes(4) + channel + std::string(1, '\0') + bytes(rng() % 40);
      } else {  // a fragment of a "large message" that never completes: random but sane fields
        // liblcm 1.3.1 checks a fragment with 32-bit arithmetic (offset + size <= message size):
        // an offset near 2^32, or a size below its 20-byte header or its channel name, wraps
        // and it memcpy()s ~4 GB in its receive thread (a crash no caller can prevent). Those are left out: offsets
        // stay far below 2^31.
        const uint32_t msg_size = 1000 + static_cast<uint32_t>(rng() % 100000);
        const uint32_t offset = static_cast<uint32_t>(rng() % (2 * msg_size));
        const uint16_t frag_no = static_cast<uint16_t>(rng() % 3), frags = static_cast<uint16_t>(50 + rng() % 50);
        d = std::string("LC03", 4) + bytes(4) + std::string(12, '\0');
        putBigEndian64(d, 8, (static_cast<int64_t>(msg_size) << 32) | offset);
        d[16] = static_cast<char>(frag_no >> 8);
        d[17] = static_cast<char>(frag_no & 0xff);
        d[18] = static_cast<char>(frags >> 8);
        d[19] = static_cast<char>(frags & 0xff);
        if (frag_no == 0) d += channel + std::string(1, '\0');
        d += bytes(rng() % 80);
      }
      sendto(fd, d.data(), d.size(), 0, reinterpret_cast<const sockaddr*>(&dest), sizeof(dest));
    }
    ++sent[kind];
    next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(period);
    std::this_thread::sleep_until(next);
  }
  close(fd);
  long total = 0;
  for (long n : sent) total += n;
  std::printf(
      "garbage: sent %ld datagrams (short %ld, random %ld, wrong fingerprint %ld, other type %ld, "
      "bad body %ld, raw %ld, unterminated channel %ld, short framed %ld, fragments %ld); run id %s\n",
      total, sent[0], sent[1], sent[2], sent[3], sent[4], sent[5], sent[6], sent[7], sent[8],
      listener.run_id >= 0 ? "learned" : "never heard");
  return 0;
}
