// The runtime's own udpm transport (cosim/udpm_transport.h) against liblcm's, over real
// multicast (run inside a private network namespace by bus_udpm_in_netns.sh): the same wire
// both ways, short and fragmented; the kernel filter passes exactly what is subscribed; and
// garbage is counted, never delivered.
#include <arpa/inet.h>
#include <netinet/in.h>

#include <chrono>
#include <cstdlib>
#include <map>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "aerocosim/event_t.hpp"

#include "cosim/bus.h"
#include "cosim/udpm_transport.h"
#include "integration/raw_datagram.h"

namespace aerocosim {
namespace {

/// The namespace's URL, with a receive buffer that holds a 200 kB message (as the runs' URLs do).
std::string url() {
  const char* u = std::getenv("AEROCOSIM_TEST_UDPM_URL");
  return std::string(u ? u : "udpm://239.255.76.67:7667?ttl=0") + "&recv_buf_size=4194304";
}

bool haveUdpm() {
  lcm::LCM probe(url());
  return probe.good();
}

/// What a transport's subscribers were handed: channel -> the payloads, in order.
struct Received {
  std::map<std::string, std::vector<std::string>> by_channel;
  Transport* t = nullptr;
  static void on(void* self, ChannelId channel, const lcm::ReceiveBuffer* rb) {
    auto* r = static_cast<Received*>(self);
    r->by_channel[r->t->channelName(channel)].emplace_back(static_cast<const char*>(rb->data), rb->data_size);
  }
};

void pump(Transport& t, int ms) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(ms);
  while (std::chrono::steady_clock::now() < end) t.handleTimeout(2);
}
void pump(lcm::LCM& l, int ms) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(ms);
  while (std::chrono::steady_clock::now() < end) l.handleTimeout(2);
}

std::string randomBytes(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::string s(n, '\0');
  for (auto& c : s) c = static_cast<char>(rng());
  return s;
}

void sendRaw(const std::string& bytes) { sendRawDatagram(url(), bytes); }

const std::vector<std::size_t> kSizes = {0, 1, 100, 1400, 3000, 65499 - 10, 65499 - 9, 70000, 200000};

TEST(UdpmTransport, ReceivesWhatLiblcmSendsShortAndFragmented) {
  if (!haveUdpm()) GTEST_SKIP() << "no udpm at " << url() << " (run inside a namespace with a multicast route)";
  UdpmTransport dut(url());
  Received got;
  got.t = &dut;
  dut.subscribe(dut.channelId("PAYLOAD"), &Received::on, &got);  // 7 letters + '\0': 65499 - 9 is the last short one
  lcm::LCM sender(url());
  std::vector<std::string> sent;
  for (std::size_t i = 0; i < kSizes.size(); ++i) {
    sent.push_back(randomBytes(kSizes[i], static_cast<unsigned>(i)));
    sender.publish("PAYLOAD", sent.back().data(), static_cast<unsigned>(sent.back().size()));
    sender.publish("OTHER", "x", 1);
    pump(dut, 20);  // one at a time: a receive buffer need not hold 200 kB twice
  }
  pump(dut, 50);
  EXPECT_EQ(got.by_channel["PAYLOAD"], sent);
  EXPECT_EQ(got.by_channel.count("OTHER"), 0u);
}

TEST(UdpmTransport, LiblcmReceivesWhatItSendsShortAndFragmented) {
  if (!haveUdpm()) GTEST_SKIP() << "no udpm at " << url();
  lcm::LCM listener(url());
  std::vector<std::string> heard;
  struct Handler {
    std::vector<std::string>* out;
    void on(const lcm::ReceiveBuffer* rb, const std::string&) {
      out->emplace_back(static_cast<const char*>(rb->data), rb->data_size);
    }
  } h{&heard};
  listener.subscribe("PAYLOAD", &Handler::on, &h);
  UdpmTransport dut(url());
  const ChannelId channel = dut.channelId("PAYLOAD");
  std::vector<std::string> sent;
  for (std::size_t i = 0; i < kSizes.size(); ++i) {
    sent.push_back(randomBytes(kSizes[i], static_cast<unsigned>(100 + i)));
    ASSERT_TRUE(dut.publish(channel, sent.back().data(), sent.back().size()));
    pump(listener, 20);
  }
  pump(listener, 50);
  EXPECT_EQ(heard, sent);
}

TEST(UdpmTransport, TheKernelPassesOnlyTheSubscribedChannels) {
  if (!haveUdpm()) GTEST_SKIP() << "no udpm at " << url();
  UdpmTransport dut(url());
  Received got;
  got.t = &dut;
  for (const char* name : {"TICK", "SENSOR_ATTITUDE", "A"}) dut.subscribe(dut.channelId(name), &Received::on, &got);
  dut.subscribePattern("RESEND_.*", &Received::on, &got);
  EXPECT_TRUE(dut.kernelFilterActive());
  UdpmTransport sender(url());
  // Names that share a beginning with a subscribed one, or are one of them cut short, must
  // not pass; names the pattern covers must.
  const std::vector<std::string> others = {"TIC", "TICKS",       "TICK_",  "SENSOR_ATTITUDEX", "SENSOR_ATTITUD",
                                           "AB",  "PLANT_STATE", "RESEND", "XRESEND_A",        "B"};
  const std::vector<std::string> wanted = {"TICK", "SENSOR_ATTITUDE", "A", "RESEND_", "RESEND_CONTROLLER"};
  for (int round = 0; round < 3; ++round) {
    for (const auto& n : others) sender.publish(sender.channelId(n), "abcd", 4);
    for (const auto& n : wanted) sender.publish(sender.channelId(n), "wxyz", 4);
  }
  sendRaw("not LCM at all");
  sendRaw("LC0");
  pump(dut, 100);
  for (const auto& n : wanted) EXPECT_EQ(got.by_channel[n].size(), 3u) << n;
  for (const auto& n : others) EXPECT_EQ(got.by_channel.count(n), 0u) << n;
  // The kernel dropped them: only the wanted datagrams reached the process.
  EXPECT_EQ(dut.datagramsReceived(), static_cast<int64_t>(3 * wanted.size()));
  EXPECT_EQ(dut.malformedDatagrams(), 0);
}

TEST(UdpmTransport, AProcessThatReadsEverythingCountsLcmFramedGarbageAndDeliversTheRest) {
  if (!haveUdpm()) GTEST_SKIP() << "no udpm at " << url();
  UdpmTransport dut(url());
  Received got;
  got.t = &dut;
  dut.subscribePattern(".*", &Received::on, &got);
  // ".*" is the prefix "": every LCM datagram passes, what is not LCM's stays in the kernel.
  EXPECT_TRUE(dut.kernelFilterActive());
  sendRaw("not LCM at all");
  sendRaw("LC0");
  sendRaw(std::string("LC02", 4) + std::string(4, '\0') + "NO_TERMINATOR");
  sendRaw(std::string("LC02", 4) + std::string(4, '\0') + std::string(80, 'L') + std::string(1, '\0') + "x");
  sendRaw(std::string("LC03", 4) + std::string(8, '\0'));  // a fragment header cut short
  sendRaw(std::string("LC02", 4) + std::string(4, '\0') + "GOOD" + std::string(1, '\0') + "payload");
  pump(dut, 100);
  EXPECT_EQ(dut.datagramsReceived(), 4);
  EXPECT_EQ(dut.malformedDatagrams(), 3);
  ASSERT_EQ(got.by_channel.size(), 1u);
  EXPECT_EQ(got.by_channel["GOOD"], std::vector<std::string>{"payload"});
}

/// An LC03 fragment header: seqno, message size, offset, fragment number and count.
std::string fragment(uint32_t seqno, uint32_t size, uint32_t offset, uint16_t number, uint16_t count) {
  std::string d = "LC03";
  for (uint32_t v : {seqno, size, offset}) {
    const uint32_t be = htonl(v);
    d.append(reinterpret_cast<const char*>(&be), 4);
  }
  for (uint16_t v : {number, count}) {
    const uint16_t be = htons(v);
    d.append(reinterpret_cast<const char*>(&be), 2);
  }
  return d;
}

// liblcm 1.3.1 checks a fragment with 32-bit sums that wrap (an offset near 2^32 made it copy
// gigabytes in its receive thread); none of these may crash, hang or deliver anything.
TEST(UdpmTransport, ForgedFragmentsAreDroppedAndAWholeMessageStillComesThrough) {
  if (!haveUdpm()) GTEST_SKIP() << "no udpm at " << url();
  UdpmTransport dut(url());
  Received got;
  got.t = &dut;
  dut.subscribe(dut.channelId("BIG"), &Received::on, &got);
  const std::string body(100, 'b');
  sendRaw(fragment(1, 200, 0xfffffff0u, 0, 2) + "BIG" + std::string(1, '\0') + body);         // offset wraps
  sendRaw(fragment(2, 200, 0, 0, 2) + "BIG" + std::string(1, '\0') + std::string(300, 'x'));  // more than its size
  sendRaw(fragment(3, 200, 0, 0, 0) + "BIG" + std::string(1, '\0') + body);                   // no fragments
  sendRaw(fragment(4, 200, 0, 3, 2) + body);                                                  // number beyond the count
  sendRaw(fragment(5, 200, 0, 0, 2) + "BIG_UNTERMINATED");  // fragment 0 without its name's end
  sendRaw(fragment(6, 200, 100, 1, 2) + body);              // its first fragment never came
  sendRaw(fragment(7, 0xffffffffu, 0, 0, 2) + "BIG" + std::string(1, '\0') + body);  // beyond 16 MB
  // Then a real two-fragment message of 70 kB from liblcm.
  lcm::LCM sender(url());
  const std::string big = randomBytes(70000, 3);
  sender.publish("BIG", big.data(), static_cast<unsigned>(big.size()));
  pump(dut, 100);
  EXPECT_EQ(got.by_channel["BIG"], std::vector<std::string>{big});
  EXPECT_EQ(dut.malformedDatagrams(), 6);  // all but the orphan second fragment, which is only dropped
}

// First fragments of 8 MB messages from many senders, never completed: what waits stays within
// liblcm's 16 MB in all, and a real long message still comes through.
TEST(UdpmTransport, ForgedFirstFragmentsHoldNoMoreThanSixteenMegabytes) {
  if (!haveUdpm()) GTEST_SKIP() << "no udpm at " << url();
  UdpmTransport dut(url());
  Received got;
  got.t = &dut;
  dut.subscribe(dut.channelId("BIG"), &Received::on, &got);
  for (uint32_t k = 0; k < 8; ++k) {  // each from a socket of its own: 8 senders
    sendRaw(fragment(k, 8u << 20, 0, 0, 200) + "BIG" + std::string(1, '\0') + "x");
    pump(dut, 5);
    EXPECT_LE(dut.heldFragmentBytes(), std::size_t{16} << 20);
  }
  EXPECT_GT(dut.heldFragmentBytes(), 0u);
  lcm::LCM sender(url());
  const std::string big = randomBytes(70000, 4);
  sender.publish("BIG", big.data(), static_cast<unsigned>(big.size()));
  pump(dut, 100);
  EXPECT_EQ(got.by_channel["BIG"], std::vector<std::string>{big});
}

TEST(UdpmTransport, ThePublisherAndTheInboxRunOverIt) {
  if (!haveUdpm()) GTEST_SKIP() << "no udpm at " << url();
  UdpmTransport a(url()), b(url());
  Publisher pub(a, "plant", 9);
  Inbox in(b);
  in.expectRun(9);
  std::vector<int64_t> seqs;
  in.on<event_t>("EVENT_PLANT", [&](const event_t& e) { seqs.push_back(e.header.seq); });
  event_t e{};
  for (int k = 0; k < 50; ++k) pub.publish("EVENT_PLANT", e, k, k);
  pump(b, 100);
  std::vector<int64_t> expected;
  for (int k = 0; k < 50; ++k) expected.push_back(k);
  EXPECT_EQ(seqs, expected);
}

TEST(UdpmUrl, BadUrlsNameWhatIsWrong) {
  const auto message = [](const std::string& u) {
    try {
      parseUdpmUrl(u);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message("udpm://10.0.0.1:7667").find("not a multicast"), std::string::npos);
  EXPECT_NE(message("udpm://239.255.76.67:0").find("port '0'"), std::string::npos);
  EXPECT_NE(message("udpm://239.255.76.67:7667?ttl=300").find("ttl '300'"), std::string::npos);
  EXPECT_NE(message("udpm://239.255.76.67:7667?rcvbuf=1").find("unknown option 'rcvbuf'"), std::string::npos);
  const UdpmAddress d = parseUdpmUrl("udpm://");
  EXPECT_EQ(d.port, 7667);
  EXPECT_EQ(std::string(inet_ntoa(d.group)), "239.255.76.67");
  const UdpmAddress a = parseUdpmUrl("udpm://239.1.2.3:9000?ttl=1&recv_buf_size=65536");
  EXPECT_EQ(a.port, 9000);
  EXPECT_EQ(a.ttl, 1);
  EXPECT_EQ(a.recv_buf_size, 65536);
}

}  // namespace
}  // namespace aerocosim
