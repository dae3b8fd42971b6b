// On the direct transport a raw listener (the logger) skips the decode of its check only for
// messages a Publisher encoded in this process: bytes handed to the transport itself are
// checked in full, as on any other transport.
#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "aerocosim/plant_state_t.hpp"

#include "cosim/bus.h"
#include "cosim/channels.h"

namespace aerocosim {
namespace {

plant_state_t someState() {
  plant_state_t m{};
  m.nq = m.nv = 2;
  m.q = {0.5, -0.25};
  m.v = {1.0, 2.0};
  m.nu = 1;
  m.u_cmd = {3.0};
  m.u_applied = {3.0};
  m.saturated = {0};
  m.input_power = {0.1};
  m.work = {0.2};
  m.n_extra = 0;
  return m;
}

TEST(DirectTransportChecks, OnlyPublisherEncodedMessagesSkipTheDecode) {
  DirectTransport bus;
  Publisher pub(bus, "plant", 7);
  Inbox logger(bus);
  std::vector<int64_t> heard_seqs;
  logger.onAny([&](const std::string&, const lcm::ReceiveBuffer* rbuf) {
    RawHeader h;
    ASSERT_TRUE(peekHeader(rbuf->data, rbuf->data_size, h));
    heard_seqs.push_back(h.seq);
  });
  plant_state_t m = someState();
  pub.publish(channels::kPlantState, m, 1, 1000);
  while (handleTimeout(bus, 0) > 0) {
  }
  ASSERT_EQ(heard_seqs, std::vector<int64_t>{0});

  // The next message with a byte after its end: the counts and lengths pass, only the decode
  // (which reads less than the message's size) can tell. Handed to the transport directly,
  // it must fail the full check.
  std::vector<char> bytes(static_cast<std::size_t>(m.getEncodedSize()));
  m.header.seq = 1;
  m.header.run_id = 7;
  ASSERT_GT(m.encode(bytes.data(), 0, static_cast<int>(bytes.size())), 0);
  bytes.push_back('\0');
  bus.publish(bus.channelId(channels::kPlantState), bytes.data(), bytes.size());
  while (handleTimeout(bus, 0) > 0) {
  }
  EXPECT_EQ(heard_seqs, std::vector<int64_t>{0});
  EXPECT_EQ(logger.rejectedMessages(Reject::Undecodable), 1);
}

}  // namespace
}  // namespace aerocosim
