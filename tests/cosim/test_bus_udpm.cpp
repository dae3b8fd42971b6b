// The bus over real udpm (run inside a private network namespace by bus_udpm_in_netns.sh).
//
// liblcm 1.3.1's udpm provider takes each received datagram from a ring buffer that may only
// be released at its oldest or newest end. An exception thrown by a subscription handler
// unwinds through lcm_handle() without releasing the buffer being dispatched, so the next
// release (the following handle(), or the LCM destructor with datagrams still queued, which
// is what a process does when its main catches the error) aborts the process:
//   ringbuffer.c:212: lcm_ringbuf_dealloc: Assertion `rec == ring->head || rec == ring->tail'
// (or lcm.c: lcm_handle: Assertion `!lcm->in_handle', the flag the unwinding left set).
// The old Inbox threw on a short datagram; these tests feed it garbage and failing handlers
// over udpm and then do exactly that: handle on, and destroy the LCM with datagrams queued.
#include <chrono>
#include <cstdlib>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "aerocosim/event_t.hpp"

#include "cosim/bus.h"
#include "integration/raw_datagram.h"

namespace aerocosim {
namespace {

std::string url() {
  const char* u = std::getenv("AEROCOSIM_TEST_UDPM_URL");
  return u ? u : "udpm://239.255.76.67:7667?ttl=0";
}

void pump(lcm::LCM& lcm, int ms) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(ms);
  while (std::chrono::steady_clock::now() < end) lcm.handleTimeout(5);
}

void sendRaw(const std::string& bytes) { sendRawDatagram(url(), bytes); }

TEST(BusUdpm, GarbageAndAFailingHandlerNeitherThrowThroughLcmNorAbortIt) {
  const auto t0 = std::chrono::steady_clock::now();
  int64_t rejected = 0;
  bool rethrown = false;
  std::vector<int64_t> seen;
  {
    lcm::LCM lcm(url());
    if (!lcm.good()) GTEST_SKIP() << "no udpm at " << url() << " (run inside a namespace with a multicast route)";
    lcm::LCM sender(url());
    Publisher pub(sender, "plant", 5);
    Inbox dut(lcm);
    dut.expectRun(5);
    dut.on<event_t>("EVENT_PLANT", [&](const event_t& e) {
      seen.push_back(e.header.seq);
      if (e.header.seq == 3) throw std::runtime_error("handler failed");
    });
    event_t e{};
    for (int k = 0; k < 3; ++k) {
      sender.publish("EVENT_PLANT", "tiny", 4);                                // short, the old killer
      sender.publish("EVENT_PLANT", std::string(64, '\x7f').data(), 64);       // wrong fingerprint
      sendRaw(std::string("LC02", 4) + std::string(4, '\0') + "EVENT_PLANT");  // name runs off the end
      pub.publish("EVENT_PLANT", e, k, k);
    }
    pump(lcm, 100);
    EXPECT_EQ(seen, (std::vector<int64_t>{0, 1, 2}));
    // Now a failing handler with datagrams queued behind it, caught outside handle() as a
    // process main does, then more handling, then the destructor with datagrams queued.
    for (int k = 3; k < 40; ++k) pub.publish("EVENT_PLANT", e, k, k);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    try {
      for (int k = 0; k < 10; ++k) lcm.handleTimeout(5);
    } catch (...) {
      ADD_FAILURE() << "an exception crossed lcm_handle()";
    }
    try {
      dut.hasOpenGaps();
    } catch (const std::runtime_error&) {
      rethrown = true;
    }
    pump(lcm, 50);
    for (int k = 40; k < 60; ++k) pub.publish("EVENT_PLANT", e, k, k);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));  // queued, never handled
    rejected = dut.rejectedMessages();
  }  // ~LCM with datagrams queued: the old code aborted here
  EXPECT_TRUE(rethrown);
  EXPECT_GE(rejected, 6);  // 3 short + 3 wrong fingerprint (the unterminated names liblcm may drop)
  EXPECT_EQ(seen.front(), 0);
  EXPECT_EQ(seen.at(3), 3);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(5));
}

// What a process did when a handler threw: its main caught the error outside handle() and the
// LCM object was destroyed with datagrams still queued (the old ringbuffer.c:212 abort).
TEST(BusUdpm, DestroyingTheBusRightAfterAFailingHandlerIsClean) {
  bool rethrown = false;
  {
    lcm::LCM lcm(url());
    if (!lcm.good()) GTEST_SKIP() << "no udpm at " << url();
    lcm::LCM sender(url());
    Publisher pub(sender, "plant", 5);
    Inbox dut(lcm);
    dut.on<event_t>("EVENT_PLANT", [](const event_t&) { throw std::runtime_error("first message fails"); });
    event_t e{};
    for (int k = 0; k < 20; ++k) pub.publish("EVENT_PLANT", e, k, k);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    try {
      handleTimeout(lcm, 100);  // as the process loop should: the failure comes out here
    } catch (const std::runtime_error&) {
      rethrown = true;
    }
  }  // 19 datagrams still queued
  EXPECT_TRUE(rethrown);
}

}  // namespace
}  // namespace aerocosim
