#include "cosim/lockstep.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "cosim/channels.h"
#include "cosim/progress.h"
#include "cosim/run_identity.h"

namespace aerocosim {
namespace {

/// A participant repeats its hello until the plant starts the run: at first after 2 ms
/// (hello_interval_'s start), then twice as long each time up to this. The processes of a run
/// start together and the plant listens a few milliseconds after the others said their first
/// hello, so a fixed 50 ms made every launch wait most of 50 ms for the second.
constexpr auto kHelloInterval = std::chrono::milliseconds(50);
constexpr auto kShutdownGrace = std::chrono::seconds(2);

double secondsSince(WallClock::time_point t) { return std::chrono::duration<double>(WallClock::now() - t).count(); }

}  // namespace

health_t busHealth(const std::string& participant, const Inbox& inbox, const Publisher& publisher) {
  health_t h{};
  h.participant = participant;
  h.repaired_gaps = inbox.repairedGaps();
  h.resend_requests = publisher.resendRequests();
  h.resends_served = publisher.resendsServed();
  h.rejected_messages = inbox.rejectedMessages();
  h.foreign_messages = inbox.foreignMessages();
  h.failed_sends = publisher.failedSends();
  h.refused_send_attempts = publisher.refusedSendAttempts();
  return h;
}

// ---------------------------------------------------------------- participant

LockstepParticipant::LockstepParticipant(BusRef bus, std::string name, Schedule schedule, const Scenario& scenario,
                                         Listen listen, RunMode mode)
    : name_(std::move(name)),
      schedule_(schedule),
      mode_(mode),
      timeout_s_(scenario.lockstep.timeout_s),
      inbox_(bus),
      publisher_(bus, name_, runIdOf(scenario)),
      tick_channel_(bus->channelId(channels::kTick)),
      done_channel_(bus->channelId(channels::forParticipant(channels::kDonePrefix, name_))),
      hello_channel_(bus->channelId(channels::forParticipant(channels::kHelloPrefix, name_))),
      health_channel_(bus->channelId(channels::forParticipant(channels::kHealthPrefix, name_))),
      n_ticks_(scenario.numTicks()),
      health_every_(std::max<int64_t>(1, std::llround(scenario.rates.plant_hz))),
      scenario_hash_(scenarioHash(scenario)),
      scenario_label_(scenarioLabel(scenario)),
      scenario_text_(dumpScenario(scenario, false)),
      run_meta_channel_(bus->channelId(channels::kRunMeta)) {
  if (listen == Listen::Everything) {
    inbox_.onEvery([this, tick = tick_t{}](ChannelId id, const std::string&, const lcm::ReceiveBuffer* rbuf) mutable {
      onRawMessage(id, rbuf);
      if (id == tick_channel_) {
        if (decodeKeepingNames(tick, rbuf->data, static_cast<int>(rbuf->data_size)) < 0)
          throw LockstepError(name_ + ": cannot decode TICK");
        onTickMessage(tick);
      } else if (id == run_meta_channel_) {
        run_meta_t meta;
        if (meta.decode(rbuf->data, 0, static_cast<int>(rbuf->data_size)) >= 0) checkPlantScenario(meta);
      }
    });
  } else {
    inbox_.on<tick_t>(channels::kTick, [this](const tick_t& t) { onTickMessage(t); });
    inbox_.on<run_meta_t>(channels::kRunMeta, [this](const run_meta_t& m) { checkPlantScenario(m); });
    // Inputs reach onTick only as far as the barrier covers them; in real time, as they come.
    if (!mode.realtime()) {
      inbox_.gate(channels::kTick);
      inbox_.ungate(channels::kRunMeta);  // heard at once: a plant of another scenario sends no tick
    }
  }
  // Lockstep: act as soon as the barrier is reached. Real time: in poll(), once the loop has
  // taken every message waiting, so a participant that fell behind acts on its newest tick only.
  if (!mode.realtime()) inbox_.afterEach([this] { tryAct(); });
  inbox_.expectRun(publisher_.runId());
  inbox_.onGap(
      [this](const std::string& ch, int64_t first, int64_t last) { publisher_.requestResend(ch, first, last); });
  publisher_.dropOneIn(scenario.lockstep.drop_one_in);
  inbox_.loseOneIn(scenario.lockstep.receive_drop_one_in);
  last_progress_ = WallClock::now();
  sayHello();
}

void LockstepParticipant::checkPlantScenario(const run_meta_t& meta) const {
  // Every host of a split run loads the scenario itself: with another file or other --set
  // overrides under one --run-id, the halves would run two experiments as one (a controller
  // whose commands the plant refuses, a tracking error against nothing).
  if (meta.scenario_hash == scenario_hash_) return;
  const std::string where = firstDifference(scenario_text_, meta.scenario_yaml);
  throw LockstepError(name_ + " runs scenario " + scenario_label_ + " (hash " + std::to_string(scenario_hash_) +
                      "), the plant another (hash " + std::to_string(meta.scenario_hash) + ")" +
                      (where.empty() ? std::string() : ", first difference at " + where + " (at the plant)") +
                      ": every host of a split run must load the same scenario with the same --set overrides");
}

void LockstepParticipant::sayHello() {
  hello_t h;
  h.participant = name_;
  h.period_ticks = schedule_.period;
  h.offset_ticks = schedule_.offset;
  h.scenario_hash = scenario_hash_;
  h.scenario = scenario_label_;
  publisher_.publish(hello_channel_, h, -1, 0);
  last_hello_ = WallClock::now();
}

bool LockstepParticipant::finished() const {
  if (realtime()) return ended_;
  return finished_ && (shutdown_ || WallClock::now() - finished_at_ > kShutdownGrace);
}

void LockstepParticipant::poll() {
  if (realtime()) tryAct();
  if (finished_) {
    // Real time: messages sent on the final tick are still coming until the plant's last word.
    if (realtime() && !ended_ && (shutdown_ || WallClock::now() - finished_at_ > kShutdownGrace)) {
      onEnd();
      ended_ = true;
    }
    return;
  }
  // One reading of the clock per poll (the in-process loop polls every participant after
  // every barrier: each reading is a vDSO call).
  const auto now = WallClock::now();
  if (!started_ && now - last_hello_ > hello_interval_) {
    sayHello();
    hello_interval_ = std::min<WallClock::duration>(2 * hello_interval_, kHelloInterval);
  }
  if (now - last_repair_ > kRepairAfter) {
    if (has_pending_ && now - last_progress_ > kRepairAfter) {
      // A barrier we cannot reach: the messages after our last one never came.
      for (int i = 0; i < pending_.n_channels; ++i) {
        const ChannelId ch = pending_ids_[static_cast<std::size_t>(i)];
        if (inbox_.subscribesTo(ch) && inbox_.lastSeq(ch) < pending_.last_seq[i])
          publisher_.requestResend(pending_.channel[i], inbox_.lastSeq(ch) + 1, pending_.last_seq[i]);
      }
      last_repair_ = now;
    }
    // A gap held open (the tick itself may wait behind it) is asked for again, pending or
    // not: the first request, or its answer, can be lost too.
    if (inbox_.hasOpenGaps()) {
      inbox_.requestOpenGaps();
      last_repair_ = now;
    }
  }
  // Before the first tick the plant waits for the hellos and knows who is missing: the
  // participants wait longer than it does, so a run whose controller never started is reported
  // by the plant naming the controller, not by whichever participant timed out first.
  const double limit = started_ ? timeout_s_ : timeout_s_ + kStartupMarginS;
  if (std::chrono::duration<double>(now - last_progress_).count() > limit) {
    std::ostringstream msg;
    msg << name_ << ": ";
    if (has_pending_) {
      const int i = missingInput();
      const std::string ch = i < 0 ? std::string() : pending_.channel[i];
      msg << "tick " << pending_.header.tick << " waits " << timeout_s_ << " s for " << ch << " (have seq "
          << inbox_.lastSeq(ch) << "; " << (inbox_.pendingGaps().empty() ? "no gap" : inbox_.pendingGaps()) << ")";
    } else {
      msg << "no tick from the plant for " << limit << " s" << (started_ ? "" : " (it never started)");
    }
    throw LockstepError(msg.str());
  }
}

void LockstepParticipant::onTickMessage(const tick_t& tick) {
  if (tick.final_tick == kTickShutdown) {
    shutdown_ = true;
    if (realtime() && !finished_) {  // the final tick itself was lost: nobody waits for it
      finished_ = true;
      finished_at_ = WallClock::now();
    }
    return;
  }
  if (finished_ || tick.header.tick <= last_tick_seen_) return;
  last_tick_seen_ = tick.header.tick;
  started_ = true;
  last_progress_ = WallClock::now();
  if (!tick.final_tick && !schedule_.at(tick.header.tick) && !(realtime() && actsOffSchedule(tick.header.tick))) return;
  // A copy whose names (the usual tick lists the same channels as the last) are assigned and
  // resolved only when they changed.
  pending_.header = tick.header;
  pending_.final_tick = tick.final_tick;
  pending_.n_channels = tick.n_channels;
  pending_.last_seq = tick.last_seq;
  if (pending_.channel != tick.channel) {
    pending_.channel = tick.channel;
    resolvePendingChannels();
  }
  has_pending_ = true;  // acted on after this message (afterEach); in real time at the next poll()
}

void LockstepParticipant::resolvePendingChannels() {
  pending_ids_.clear();
  for (const auto& ch : pending_.channel) pending_ids_.push_back(inbox_.bus().channelId(ch));
}

int LockstepParticipant::missingInput() const {
  for (int i = 0; i < pending_.n_channels; ++i) {
    const ChannelId ch = pending_ids_[static_cast<std::size_t>(i)];
    if (inbox_.subscribesTo(ch) && inbox_.lastSeq(ch) < pending_.last_seq[i]) return i;
  }
  return -1;
}

void LockstepParticipant::tryAct() {
  if (!has_pending_ || finished_) return;
  if (missingInput() >= 0) return;
  has_pending_ = false;
  if (!realtime()) {
    std::fill(covered_.begin(), covered_.end(), -1);
    covered_.resize(inbox_.bus().channelCount(), -1);
    for (int i = 0; i < pending_.n_channels; ++i)
      covered_[static_cast<std::size_t>(pending_ids_[static_cast<std::size_t>(i)])] = pending_.last_seq[i];
    inbox_.release(covered_);
  }
  const int64_t tick = pending_.header.tick;
  noteProgress(tick);
  stallIfInjected(name_, tick);
  onTick(pending_);
  if (!pending_.final_tick && (tick - last_health_tick_ >= health_every_ || tick + schedule_.period >= n_ticks_))
    publishHealth(tick, pending_.header.sim_time_ns);
  if (pending_.final_tick) {
    onFinal(pending_);
    finished_ = true;
    finished_at_ = WallClock::now();
  }
  if (realtime()) {  // nobody waits for an answer
    last_progress_ = WallClock::now();
    return;
  }
  // What we published so far (hellos aside): the names only change when a channel is added.
  if (done_version_ != publisher_.version()) {
    done_version_ = publisher_.version();
    done_ids_.clear();
    done_.channel.clear();
    for (ChannelId id : publisher_.channelsByName()) {
      const std::string& ch = inbox_.bus().channelName(id);
      if (channels::startsWith(ch, channels::kHelloPrefix)) continue;
      done_ids_.push_back(id);
      done_.channel.push_back(ch);
    }
    done_.n_channels = static_cast<int32_t>(done_ids_.size());
    done_.last_seq.resize(done_ids_.size());
    done_.participant = name_;
  }
  for (std::size_t i = 0; i < done_ids_.size(); ++i) done_.last_seq[i] = publisher_.lastSeq(done_ids_[i]);
  publisher_.publish(done_channel_, done_, pending_.header.tick, pending_.header.sim_time_ns);
  last_progress_ = WallClock::now();
}

void LockstepParticipant::publishHealth(int64_t tick, int64_t sim_time_ns) {
  health_t h = busHealth(name_, inbox_, publisher_);
  h.ticks_done = tick;
  h.n_ticks = n_ticks_;
  h.status = "running";
  publisher_.publish(health_channel_, h, tick, sim_time_ns);
  last_health_tick_ = tick;
}

// ---------------------------------------------------------------- master

LockstepMaster::LockstepMaster(Inbox& inbox, Publisher& publisher, std::vector<std::string> participants,
                               double timeout_s, ScenarioIdentity identity)
    : inbox_(inbox),
      publisher_(publisher),
      tick_channel_(inbox.bus().channelId(channels::kTick)),
      timeout_s_(timeout_s),
      identity_(std::move(identity)) {
  inbox_.expectRun(publisher_.runId());
  inbox_.onGap(
      [this](const std::string& ch, int64_t first, int64_t last) { publisher_.requestResend(ch, first, last); });
  peers_.reserve(participants.size());
  for (const auto& name : participants) {
    const std::string done = channels::forParticipant(channels::kDonePrefix, name);
    peers_.push_back(Peer{name, inbox_.bus().channelId(done), {}, false, -1, {}, {}, {}});
    const std::size_t i = peers_.size() - 1;
    inbox_.on<hello_t>(channels::forParticipant(channels::kHelloPrefix, name), [this, i](const hello_t& h) {
      Peer& p = peers_[i];
      if (h.participant != p.name || p.present) return;
      if (h.period_ticks < 1)
        throw LockstepError(h.participant + ": hello with period " + std::to_string(h.period_ticks));
      if (h.scenario_hash != 0 && h.scenario_hash != identity_.hash && mismatch_.empty())
        mismatch_ = h.participant + " runs scenario " + h.scenario + " (hash " + std::to_string(h.scenario_hash) +
                    "), the plant " + identity_.label + " (hash " + std::to_string(identity_.hash) +
                    "): every host of a split run must load the same scenario with the same --set overrides";
      p.present = true;
      p.schedule = Schedule{h.period_ticks, h.offset_ticks};
    });
    inbox_.on<done_t>(done, [this, i](const done_t& d) { onDone(peers_[i], d); });
  }
  since_ = WallClock::now();
}

void LockstepMaster::onDone(Peer& p, const done_t& d) {
  if (d.participant != p.name) return;
  p.last_done_tick = d.header.tick;
  if (d.channel != p.done_names) {  // a channel was added (rare): resolve the names again
    p.done_names = d.channel;
    p.done_ids.clear();
    for (const auto& ch : d.channel) p.done_ids.push_back(inbox_.bus().channelId(ch));
  }
  for (int i = 0; i < d.n_channels; ++i) {
    const ChannelId id = p.done_ids[static_cast<std::size_t>(i)];
    auto it = std::find_if(p.published.begin(), p.published.end(), [&](const auto& e) { return e.first == id; });
    if (it == p.published.end())
      p.published.emplace_back(id, d.last_seq[i]);
    else
      it->second = d.last_seq[i];
  }
}

bool LockstepMaster::allPresent() const {
  for (const auto& p : peers_)
    if (!p.present) return false;
  return true;
}

bool LockstepMaster::isBarrier(int64_t tick, bool final) const {
  if (final) return true;
  for (const auto& p : peers_)
    if (p.schedule.at(tick)) return true;
  return false;
}

void LockstepMaster::setBarrier(ChannelId channel, int64_t seq) {
  const auto c = static_cast<std::size_t>(channel);
  if (c >= in_barrier_.size()) {
    in_barrier_.resize(c + 1, 0);
    barrier_.resize(c + 1, -1);
  }
  if (in_barrier_[c] == 0) {
    const std::string& name = inbox_.bus().channelName(channel);
    if (channels::startsWith(name, channels::kHelloPrefix)) {
      in_barrier_[c] = -1;  // start-up chatter, never in a barrier
    } else {
      in_barrier_[c] = 1;
      const auto at = std::lower_bound(order_.begin(), order_.end(), name, [&](ChannelId id, const std::string& n) {
        return inbox_.bus().channelName(id) < n;
      });
      order_.insert(at, channel);
      names_changed_ = true;
    }
  }
  barrier_[c] = seq;
}

void LockstepMaster::publishTick(int64_t tick, int64_t sim_time_ns, bool final) {
  // The barrier: what the plant published, then what each peer reported and its last done_t.
  for (ChannelId id : publisher_.channelsByName()) setBarrier(id, publisher_.lastSeq(id));
  for (const auto& p : peers_) {
    for (const auto& [id, seq] : p.published) setBarrier(id, seq);
    const int64_t done = inbox_.lastSeq(p.done_channel);
    if (done >= 0) setBarrier(p.done_channel, done);
  }
  tick_t& t = tick_;
  t.final_tick = final ? kTickFinal : kTickNormal;
  if (names_changed_) {
    names_changed_ = false;
    t.channel.clear();
    for (ChannelId id : order_) t.channel.push_back(inbox_.bus().channelName(id));
    t.n_channels = static_cast<int32_t>(order_.size());
    t.last_seq.resize(order_.size());
  }
  for (std::size_t i = 0; i < order_.size(); ++i) t.last_seq[i] = barrier_[static_cast<std::size_t>(order_[i])];
  pending_tick_ = tick;
  pending_final_ = final;
  since_ = WallClock::now();
  publisher_.publish(tick_channel_, t, tick, sim_time_ns);
}

bool LockstepMaster::tickComplete() const {
  for (const auto& p : peers_) {
    if (!pending_final_ && !p.schedule.at(pending_tick_)) continue;
    if (p.last_done_tick < pending_tick_) return false;
    for (const auto& [id, seq] : p.published)
      if (inbox_.subscribesTo(id) && inbox_.lastSeq(id) < seq) return false;
  }
  return true;
}

void LockstepMaster::checkTimeout(const char* phase) const {
  if (secondsSince(since_) <= timeout_s_) return;
  std::ostringstream msg;
  msg << "plant: " << phase << ": ";
  if (!allPresent()) {
    msg << "no hello within " << timeout_s_ << " s from:";
    for (const auto& p : peers_)
      if (!p.present) msg << " " << p.name;
  } else {
    msg << "tick " << pending_tick_ << " not finished within " << timeout_s_ << " s by:";
    for (const auto& p : peers_)
      if ((pending_final_ || p.schedule.at(pending_tick_)) && p.last_done_tick < pending_tick_) msg << " " << p.name;
  }
  throw LockstepError(msg.str());
}

void LockstepMaster::repairIfStalled() {
  const auto now = WallClock::now();
  if (pending_tick_ < 0 || now - since_ < kRepairAfter || now - last_repair_ < kRepairAfter) return;
  last_repair_ = now;
  publisher_.republishLatest(tick_channel_);  // receivers drop it if they had it
  for (const auto& p : peers_) {
    if (!pending_final_ && !p.schedule.at(pending_tick_)) continue;
    if (p.last_done_tick < pending_tick_)
      publisher_.requestResend(inbox_.bus().channelName(p.done_channel), inbox_.lastSeq(p.done_channel) + 1, -1);
    for (const auto& [id, seq] : p.published)
      if (inbox_.subscribesTo(id) && inbox_.lastSeq(id) < seq)
        publisher_.requestResend(inbox_.bus().channelName(id), inbox_.lastSeq(id) + 1, seq);
  }
  inbox_.requestOpenGaps();
}

void LockstepMaster::publishClock(int64_t tick, int64_t sim_time_ns, bool final) {
  tick_t& t = tick_;
  t.final_tick = final ? kTickFinal : kTickNormal;
  t.n_channels = 0;
  t.channel.clear();
  t.last_seq.clear();
  names_changed_ = true;  // publishTick would have to list its channels again
  publisher_.publish(tick_channel_, t, tick, sim_time_ns);
  if (final) publisher_.republishLatest(tick_channel_);  // the end must not hang on one datagram
}

void LockstepMaster::publishShutdown(int64_t tick, int64_t sim_time_ns) {
  tick_t t;
  t.final_tick = kTickShutdown;
  t.n_channels = 0;
  publisher_.publish(tick_channel_, t, tick, sim_time_ns);
  publisher_.republishLatest(tick_channel_);  // a lost word only costs the grace period
}

}  // namespace aerocosim
