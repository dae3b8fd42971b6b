#pragma once
/// @file
/// The lockstep tick protocol (docs/lockstep.md; docs/architecture.md, execution modes). The plant is the time master:
///  1. before tick 0 every participant repeats hello_t (its schedule) until the first tick;
///  2. at a barrier tick k the master publishes tick_t with, per channel, the last sequence
///     number published so far (what it published itself, and what participants reported);
///  3. a participant scheduled at k waits until it has received those messages on the
///     channels it subscribes to, acts, and answers done_t listing what it published;
///  4. the master waits for every scheduled participant's done_t and the messages it lists.
/// A datagram can be lost but never silently: gaps and barriers that cannot be reached are
/// requested again from the publisher's history (and a tick without answer is sent again);
/// what cannot be repaired within the timeout fails the run, naming channel, participant
/// and tick.

#include <chrono>
#include <cstdint>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "aerocosim/done_t.hpp"
#include "aerocosim/health_t.hpp"
#include "aerocosim/hello_t.hpp"
#include "aerocosim/run_meta_t.hpp"
#include "aerocosim/tick_t.hpp"

#include "cosim/bus.h"
#include "cosim/realtime.h"
#include "cosim/scenario.h"

namespace aerocosim {

class LockstepError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// When a participant acts: ticks k with k % period == offset.
struct Schedule {
  int64_t period = 1;
  int64_t offset = 0;
  bool at(int64_t tick) const { return tick % period == offset % period; }
};

using WallClock = std::chrono::steady_clock;
/// How long a barrier may wait before the missing messages are requested again.
constexpr auto kRepairAfter = std::chrono::milliseconds(10);

/// A component's bus counts (repairs, resend requests, refused messages and sends) as a
/// health_t for `participant`; the caller adds progress and status.
health_t busHealth(const std::string& participant, const Inbox& inbox, const Publisher& publisher);

/// Base of every component except the plant: it takes part in the barrier protocol and
/// calls onTick() on its scheduled ticks once the inputs up to the barrier have arrived.
/// In real time (RunMode, cosim/realtime.h) it runs free: onTick() as soon as the TICK of one
/// of its ticks arrives, on the newest inputs (nothing gated, no done_t).
class LockstepParticipant {
 public:
  enum class Listen { Subscribed, Everything };

  /// The run id and the lockstep settings come from the scenario.
  LockstepParticipant(BusRef bus, std::string name, Schedule schedule, const Scenario& scenario,
                      Listen listen = Listen::Subscribed, RunMode mode = {});
  virtual ~LockstepParticipant() = default;

  /// Timers: repeats hello before tick 0, fails on timeouts. Call between lcm handles.
  void poll();
  /// After the final tick, a participant stays to answer resend requests until the plant
  /// says the run is over (or a grace period passes, if that word is lost).
  bool finished() const;
  bool realtime() const { return mode_.realtime(); }
  const std::string& name() const { return name_; }
  const Schedule& schedule() const { return schedule_; }

 protected:
  virtual void onTick(const tick_t& tick) = 0;
  /// After onTick on the final tick (flush files...).
  virtual void onFinal(const tick_t& tick) {}
  /// Real time: when the plant has said the run is over (or the grace period passed); what
  /// arrived after the final tick has been heard.
  virtual void onEnd() {}
  /// Listen::Everything only: every message, raw (channel: its id on inbox().bus()).
  virtual void onRawMessage(ChannelId channel, const lcm::ReceiveBuffer* rbuf) {}
  /// Real time only: whether to act on a tick that is not one of its schedule's. A split
  /// controller's stage says yes until it has published: in real time its first tick can come
  /// before the measurements it needs, and a slow stage would leave the law without a command
  /// for a whole period (in lockstep the barrier of its first tick covers them).
  virtual bool actsOffSchedule(int64_t tick) const {
    (void)tick;
    return false;
  }
  /// In onTick: the last seq the tick's barrier covers on a channel (-1: none).
  int64_t covered(ChannelId channel) const {
    const auto c = static_cast<std::size_t>(channel);
    return c < covered_.size() ? covered_[c] : -1;
  }

  Inbox& inbox() { return inbox_; }
  Publisher& publisher() { return publisher_; }

 private:
  void onTickMessage(const tick_t& tick);
  void tryAct();
  void sayHello();
  /// RUN_META of this run: the plant's scenario must be this participant's (LockstepError if not).
  void checkPlantScenario(const run_meta_t& meta) const;
  /// Index in the pending tick of the first barrier channel whose messages have not all
  /// arrived, or -1.
  int missingInput() const;
  /// The pending tick's channel ids, resolved from its names (called when they change).
  void resolvePendingChannels();
  /// HEALTH_<NAME>: this participant's bus counts, once a second of sim time and on its last
  /// tick before the final one (so the final barrier covers it and the log holds it).
  void publishHealth(int64_t tick, int64_t sim_time_ns);

  /// How much longer than lockstep.timeout_s a participant waits for the first tick [s].
  static constexpr double kStartupMarginS = 3.0;

  std::string name_;
  Schedule schedule_;
  RunMode mode_;
  double timeout_s_;
  Inbox inbox_;
  Publisher publisher_;
  ChannelId tick_channel_, done_channel_, hello_channel_, health_channel_;
  int64_t n_ticks_, health_every_, last_health_tick_ = INT64_MIN / 2;
  bool started_ = false, finished_ = false, has_pending_ = false, shutdown_ = false, ended_ = false;
  tick_t pending_;
  std::vector<ChannelId> pending_ids_;
  std::vector<int64_t> covered_;  ///< by channel id: what the acted-on tick covers
  done_t done_;                   ///< reused: its names change only with the channels
  int64_t done_version_ = -1;
  std::vector<ChannelId> done_ids_;
  int64_t last_tick_seen_ = -1;
  WallClock::time_point last_progress_, last_hello_, last_repair_, finished_at_;
  WallClock::duration hello_interval_ = std::chrono::milliseconds(2);  ///< until the next hello (it grows)
  int64_t scenario_hash_;
  std::string scenario_label_, scenario_text_;
  ChannelId run_meta_channel_;
};

/// tick_t.final_tick values.
constexpr int8_t kTickNormal = 0, kTickFinal = 1, kTickShutdown = 2;

/// The experiment the plant runs, which every participant's hello must state (or leave 0).
struct ScenarioIdentity {
  int64_t hash = 0;
  std::string label;
};

/// The master's side, used by the plant: hellos, barriers, and waiting for done_t.
class LockstepMaster {
 public:
  LockstepMaster(Inbox& inbox, Publisher& publisher, std::vector<std::string> participants, double timeout_s,
                 ScenarioIdentity identity = {});

  /// True once every expected participant has said hello.
  bool allPresent() const;
  /// Why a participant's hello does not fit the plant's scenario ("" while every one fits).
  const std::string& scenarioMismatch() const { return mismatch_; }
  /// Whether tick k needs a barrier (someone is scheduled, or it is the last tick).
  bool isBarrier(int64_t tick, bool final) const;
  /// Publishes tick_t for k and starts waiting for the scheduled participants.
  void publishTick(int64_t tick, int64_t sim_time_ns, bool final);
  /// Real time: tick_t for k as a clock (no barrier, nobody waited for).
  void publishClock(int64_t tick, int64_t sim_time_ns, bool final);
  /// True when every participant scheduled at the pending tick has answered and the
  /// messages it lists (on channels the plant subscribes to) have arrived.
  bool tickComplete() const;
  /// Fails loudly when a participant is late beyond the timeout, or before start-up ends.
  void checkTimeout(const char* phase) const;
  /// While waiting: sends the tick again and asks for the answers and messages not yet here.
  void repairIfStalled();
  /// After the final tick: tells the participants they may exit.
  void publishShutdown(int64_t tick, int64_t sim_time_ns);

 private:
  struct Peer {
    std::string name;
    ChannelId done_channel = -1;
    Schedule schedule;
    bool present = false;
    int64_t last_done_tick = -1;
    /// From its done_t's (cumulative): channel ids and their last seqs, in first-seen order.
    std::vector<std::pair<ChannelId, int64_t>> published;
    std::vector<std::string> done_names;  ///< the names of its last done_t, resolved to done_ids
    std::vector<ChannelId> done_ids;
  };
  void onDone(Peer& p, const done_t& d);
  /// Puts a channel's seq into the barrier (a new channel takes its place in name order).
  void setBarrier(ChannelId channel, int64_t seq);

  Inbox& inbox_;
  Publisher& publisher_;
  std::vector<Peer> peers_;
  ChannelId tick_channel_;
  std::vector<int64_t> barrier_;    ///< by channel id
  std::vector<int8_t> in_barrier_;  ///< by channel id: 1 in the barrier, -1 never (HELLO_*), 0 not yet
  std::vector<ChannelId> order_;    ///< the barrier's channels in name order (as tick_t lists them)
  bool names_changed_ = true;
  tick_t tick_;  ///< reused: its names change only with the channels
  double timeout_s_;
  int64_t pending_tick_ = -1;
  bool pending_final_ = false;
  WallClock::time_point since_, last_repair_;
  ScenarioIdentity identity_;
  std::string mismatch_;
};

}  // namespace aerocosim
