// The log readers take one run: two runs concatenated or interleaved, a log written twice, two
// launches that share a run id, a --run-id the log does not hold; and they trust no length in
// the file (a corrupt event length of 0x7fffffff, a cut file, random bytes in between).
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <deque>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "aerocosim/event_t.hpp"
#include "aerocosim/plant_state_t.hpp"
#include "aerocosim/run_meta_t.hpp"

#include "cosim/channels.h"
#include "cosim/run_log.h"

namespace aerocosim {
namespace {

struct Logged {
  std::string channel, bytes;
};

template <typename Msg>
std::string encoded(Msg& m) {
  std::string s(static_cast<std::size_t>(m.getEncodedSize()), '\0');
  m.encode(s.data(), 0, static_cast<int>(s.size()));
  return s;
}

void putBigEndian(std::string& out, uint64_t v, int bytes) {
  for (int i = bytes - 1; i >= 0; --i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}

/// The LCM log format: sync word, event number, time stamp, channel and data lengths, channel, data.
std::string eventBytes(const Logged& e, int64_t number) {
  std::string out;
  putBigEndian(out, 0xEDA1DA01u, 4);
  putBigEndian(out, static_cast<uint64_t>(number), 8);
  putBigEndian(out, 0, 8);
  putBigEndian(out, e.channel.size(), 4);
  putBigEndian(out, e.bytes.size(), 4);
  return out + e.channel + e.bytes;
}

/// One run's log: RUN_META, then `ticks` PLANT_STATEs and an EVENT_plant, each channel numbered from 0.
std::vector<Logged> runEvents(int64_t run_id, int ticks, const std::string& started = "2026-12-18T10:00:00Z") {
  std::vector<Logged> out;
  run_meta_t meta{};
  meta.header.run_id = run_id;
  meta.scenario_yaml = "name: test\n";
  meta.n_ticks = ticks - 1;
  meta.started_utc = started;
  out.push_back({channels::kRunMeta, encoded(meta)});
  for (int k = 0; k < ticks; ++k) {
    plant_state_t s{};
    s.header.run_id = run_id;
    s.header.tick = k;
    s.header.seq = k;
    s.nq = 1;
    s.q = {0.1 * k};
    out.push_back({channels::kPlantState, encoded(s)});
  }
  event_t e{};
  e.header.run_id = run_id;
  e.kind = "release";
  out.push_back({"EVENT_plant", encoded(e)});
  return out;
}

std::string logBytes(const std::vector<Logged>& events) {
  std::string out;
  for (std::size_t i = 0; i < events.size(); ++i) out += eventBytes(events[i], static_cast<int64_t>(i));
  return out;
}

class RunLogTest : public ::testing::Test {
 protected:
  std::string write(const std::string& bytes) {
    // Its own name: ctest runs the tests of this file in parallel processes, and a file one of
    // them truncates while another has it mapped would end that one with SIGBUS.
    const std::string path = ::testing::TempDir() + "/run_log_" +
                             ::testing::UnitTest::GetInstance()->current_test_info()->name() + "_" +
                             std::to_string(::getpid()) + "_" + std::to_string(files_++) + ".lcm";
    std::ofstream(path, std::ios::binary) << bytes;
    paths_.push_back(path);
    return path;
  }
  void TearDown() override {
    for (const auto& p : paths_) std::remove(p.c_str());
  }
  /// (channel, tick) of every event the reader takes.
  static std::vector<std::pair<std::string, int64_t>> taken(RunLog& log) {
    std::vector<std::pair<std::string, int64_t>> out;
    while (const RunLog::Event* ev = log.next()) {
      RawHeader h;
      EXPECT_TRUE(peekHeader(ev->data, static_cast<std::size_t>(ev->datalen), h));
      out.emplace_back(ev->channel, h.tick);
    }
    return out;
  }

 private:
  int files_ = 0;
  std::vector<std::string> paths_;
};

TEST_F(RunLogTest, OneRunIsReadAsItIs) {
  RunLog log(write(logBytes(runEvents(7, 5))));
  EXPECT_EQ(log.runIds(), std::vector<int64_t>({7}));
  EXPECT_EQ(taken(log).size(), 7u);
  EXPECT_EQ(log.skipped().total(), 0);
  EXPECT_EQ(log.skippedSummary(), "");
}

TEST_F(RunLogTest, TwoConcatenatedRunsGiveTheFirstOrTheOneAskedFor) {
  const std::string path = write(logBytes(runEvents(7, 5)) + logBytes(runEvents(9, 3)));
  RunLog first(path);
  EXPECT_EQ(first.runIds(), std::vector<int64_t>({7, 9}));
  EXPECT_EQ(*first.runId(), 7);
  EXPECT_EQ(taken(first).size(), 7u);
  EXPECT_EQ(first.skipped().other_runs.at(9), 5);
  const std::string note = first.skippedSummary();
  EXPECT_NE(note.find("holds 2 runs (7, 9)"), std::string::npos) << note;
  EXPECT_NE(note.find("5 events of run 9"), std::string::npos) << note;

  RunLog second(path, 9);
  const auto events = taken(second);
  ASSERT_EQ(events.size(), 5u);
  EXPECT_EQ(events[1], std::make_pair(channels::kPlantState, int64_t{0}));
  EXPECT_EQ(second.skipped().other_runs.at(7), 7);
}

TEST_F(RunLogTest, InterleavedRunsAreToldApartByRunId) {
  const auto a = runEvents(7, 20), b = runEvents(9, 20);
  std::vector<Logged> mixed;
  for (std::size_t i = 0; i < a.size(); ++i) {
    mixed.push_back(a[i]);
    mixed.push_back(b[i]);
  }
  RunLog log(write(logBytes(mixed)));
  const auto events = taken(log);
  ASSERT_EQ(events.size(), a.size());
  for (int k = 0; k < 20; ++k) EXPECT_EQ(events[1 + k].second, k);  // every tick once, in order
}

TEST_F(RunLogTest, ALogWrittenTwiceGivesEachMessageOnceAndCountsTheCopies) {
  auto once = runEvents(7, 10);
  std::vector<Logged> twice;
  for (const auto& e : once) {
    twice.push_back(e);
    twice.push_back(e);
  }
  RunLog log(write(logBytes(twice)));
  EXPECT_EQ(taken(log).size(), once.size());
  EXPECT_EQ(log.skipped().duplicates.at(channels::kPlantState), 10);
  EXPECT_NE(log.skippedSummary().find("duplicates (EVENT_plant 1, PLANT_STATE 10, RUN_META 1)"), std::string::npos)
      << log.skippedSummary();
  // Appended to itself: the second copy is all duplicates.
  RunLog appended(write(logBytes(once) + logBytes(once)));
  EXPECT_EQ(taken(appended).size(), once.size());
}

TEST_F(RunLogTest, TwoLaunchesSharingARunIdCannotBeToldApart) {
  const std::string path = write(logBytes(runEvents(77, 5)) + logBytes(runEvents(77, 5, "2026-12-18T11:00:00Z")));
  EXPECT_THROW(RunLog{path}, AmbiguousLog);
  try {
    RunLog log(path);
  } catch (const AmbiguousLog& e) {
    EXPECT_NE(std::string(e.what()).find("two launches share run id 77"), std::string::npos) << e.what();
  }
}

TEST_F(RunLogTest, ARunIdTheLogDoesNotHoldIsRefusedNamingTheOnesItHolds) {
  const std::string path = write(logBytes(runEvents(7, 3)) + logBytes(runEvents(9, 3)));
  try {
    RunLog log(path, 8);
    FAIL() << "run 8 accepted";
  } catch (const AmbiguousLog& e) {
    EXPECT_NE(std::string(e.what()).find("holds no run 8 (its runs: 7, 9"), std::string::npos) << e.what();
  }
}

TEST_F(RunLogTest, AnAbsurdEventLengthIsSkippedNotAllocated) {
  std::string bytes = logBytes(runEvents(7, 5));
  const std::size_t second = eventBytes(runEvents(7, 5)[0], 0).size();  // the first PLANT_STATE
  for (int i = 0; i < 4; ++i) bytes[second + 24 + static_cast<std::size_t>(i)] = i == 0 ? '\x7f' : '\xff';
  RunLog log(write(bytes));
  const auto events = taken(log);
  EXPECT_EQ(events.size(), 6u);  // all but the damaged one
  EXPECT_GT(log.skipped().damaged_bytes, 0);
  EXPECT_FALSE(log.skipped().truncated);
}

TEST_F(RunLogTest, ACutFileEndsAtItsLastWholeEvent) {
  const std::string bytes = logBytes(runEvents(7, 5));
  RunLog log(write(bytes.substr(0, bytes.size() - 3)));
  EXPECT_EQ(taken(log).size(), 6u);
  EXPECT_TRUE(log.skipped().truncated);
}

TEST_F(RunLogTest, RandomDamageNeverCrashesAReader) {
  const std::string clean = logBytes(runEvents(7, 50));
  std::mt19937 rng(5);
  for (int trial = 0; trial < 200; ++trial) {
    std::string bytes = clean;
    for (int k = 0; k < 8; ++k) bytes[rng() % bytes.size()] = static_cast<char>(rng());
    if (trial % 3 == 0) bytes.resize(rng() % bytes.size());
    try {
      RunLog log(write(bytes));
      int n = 0;
      while (const RunLog::Event* ev = log.next()) {
        ASSERT_GE(ev->datalen, 0);
        ASSERT_LE(ev->offset + static_cast<int64_t>(ev->datalen), log.fileBytes());
        plant_state_t s;
        decodeChecked(ev->data, ev->datalen, s);  // false or a whole message, never a crash
        ++n;
      }
      EXPECT_LE(n, 52);
    } catch (const AmbiguousLog&) {  // damaged RUN_META copies may differ: refused, not mixed
    }
  }
}

TEST_F(RunLogTest, EachChannelKeepsOneIdWhateverTheOrderOfEvents) {
  // The ids follow first appearance; the reader guesses each event's channel from the one that
  // followed the previous channel last, so an order that breaks the pattern must still be right.
  std::vector<Logged> events = runEvents(7, 4);
  std::rotate(events.begin() + 2, events.end() - 1, events.end());  // EVENT_plant between two PLANT_STATEs
  RunLog log(write(logBytes(events)));
  std::vector<std::pair<int32_t, std::string>> seen;
  while (const RunLog::Event* ev = log.next()) seen.emplace_back(ev->channel_id, ev->channel);
  ASSERT_EQ(seen.size(), events.size());
  for (const auto& [id, name] : seen) {
    ASSERT_GE(id, 0);
    ASSERT_LT(static_cast<std::size_t>(id), log.channelNames().size());
    EXPECT_EQ(log.channelNames()[static_cast<std::size_t>(id)], name);
  }
  EXPECT_EQ(log.channelNames(), std::deque<std::string>({channels::kRunMeta, channels::kPlantState, "EVENT_plant"}));
}

TEST_F(RunLogTest, ALogOfManyChannelsIsReadInLinearTime) {
  // A foreign or damaged log may name a new channel in every event: 200,000 of them must not
  // cost a search through all the names met before (a hang, not a crash, if they did).
  std::string bytes;
  plant_state_t s{};
  const std::string body = encoded(s);
  for (int i = 0; i < 200000; ++i) bytes += eventBytes({"CH_" + std::to_string(i), body}, i);
  LcmLogReader reader(write(bytes));
  int64_t n = 0;
  while (const LcmLogReader::Event* ev = reader.next()) {
    if (ev->channel_id != n) break;
    ++n;
  }
  EXPECT_EQ(n, 200000);
  EXPECT_EQ(reader.channelNames().size(), 200000u);
}

TEST_F(RunLogTest, DecodeCheckedRefusesACountTheBytesCannotHold) {
  run_meta_t meta{};
  meta.nq = 2;
  meta.q_names = {"x_m[m]", "z_m[m]"};
  std::string bytes = encoded(meta);
  run_meta_t back{};
  EXPECT_TRUE(decodeChecked(bytes.data(), static_cast<int32_t>(bytes.size()), back));
  EXPECT_EQ(back.q_names, meta.q_names);
  // nq sits after the header, four strings, two int64, two more strings... find it by re-encoding.
  run_meta_t forged = meta;
  forged.nq = 0;
  forged.q_names.clear();
  const std::string without = encoded(forged);
  // The bytes agree up to nq; there, write 2^31 - 1.
  std::size_t at = 0;
  while (at < without.size() && bytes[at] == without[at]) ++at;
  ASSERT_GE(at, 3u);
  at -= 3;  // the int32's first byte (0, 0, 0, 2 vs 0, 0, 0, 0)
  bytes[at] = '\x7f';
  bytes[at + 1] = bytes[at + 2] = bytes[at + 3] = '\xff';
  EXPECT_FALSE(decodeChecked(bytes.data(), static_cast<int32_t>(bytes.size()), back));
}

}  // namespace
}  // namespace aerocosim
