#include "cosim/lockstep.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "cosim/channels.h"
#include "cosim/progress.h"
#include "cosim/run_identity.h"

namespace aerocosim {
namespace {

constexpr auto kHelloInterval = std::chrono::milliseconds(50);
constexpr auto kShutdownGrace = std::chrono::seconds(2);

double secondsSince(WallClock::time_point t) {
  return std::chrono::duration<double>(WallClock::now() - t).count();
}

void fillSeqs(const SeqMap& seqs, const std::string& skip_prefix, int32_t& n, std::vector<std::string>& names,
              std::vector<int64_t>& last) {
  names.clear();
  last.clear();
  for (const auto& [ch, seq] : seqs) {
    if (channels::startsWith(ch, skip_prefix)) continue;
    names.push_back(ch);
    last.push_back(seq);
  }
  n = static_cast<int32_t>(names.size());
}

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

LockstepParticipant::LockstepParticipant(lcm::LCM& lcm, std::string name, Schedule schedule,
                                         const Scenario& scenario, Listen listen)
    : name_(std::move(name)),
      schedule_(schedule),
      timeout_s_(scenario.lockstep.timeout_s),
      inbox_(lcm),
      publisher_(lcm, name_, runIdOf(scenario)),
      done_channel_(channels::forParticipant(channels::kDonePrefix, name_)),
      hello_channel_(channels::forParticipant(channels::kHelloPrefix, name_)),
      health_channel_(channels::forParticipant(channels::kHealthPrefix, name_)),
      n_ticks_(scenario.numTicks()),
      health_every_(std::max<int64_t>(1, std::llround(scenario.rates.plant_hz))) {
  if (listen == Listen::Everything) {
    inbox_.onAny([this](const std::string& channel, const lcm::ReceiveBuffer* rbuf) {
      onRawMessage(channel, rbuf);
      if (channel == channels::kTick) {
        tick_t t;
        if (t.decode(rbuf->data, 0, rbuf->data_size) < 0) throw LockstepError(name_ + ": cannot decode TICK");
        onTickMessage(t);
      }
    });
  } else {
    inbox_.on<tick_t>(channels::kTick, [this](const tick_t& t) { onTickMessage(t); });
    inbox_.gate(channels::kTick);  // inputs reach onTick only as far as the barrier covers them
  }
  inbox_.afterEach([this] { tryAct(); });
  inbox_.expectRun(publisher_.runId());
  inbox_.onGap([this](const std::string& ch, int64_t first, int64_t last) { publisher_.requestResend(ch, first, last); });
  publisher_.dropOneIn(scenario.lockstep.drop_one_in);
  inbox_.loseOneIn(scenario.lockstep.receive_drop_one_in);
  last_progress_ = WallClock::now();
  sayHello();
}

void LockstepParticipant::sayHello() {
  hello_t h;
  h.participant = name_;
  h.period_ticks = schedule_.period;
  h.offset_ticks = schedule_.offset;
  publisher_.publish(hello_channel_, h, -1, 0);
  last_hello_ = WallClock::now();
}

bool LockstepParticipant::finished() const {
  return finished_ && (shutdown_ || WallClock::now() - finished_at_ > kShutdownGrace);
}

void LockstepParticipant::poll() {
  if (finished_) return;
  if (!started_ && WallClock::now() - last_hello_ > kHelloInterval) sayHello();
  const auto now = WallClock::now();
  if (now - last_repair_ > kRepairAfter) {
    if (has_pending_ && now - last_progress_ > kRepairAfter) {
      // A barrier we cannot reach: the messages after our last one never came.
      for (int i = 0; i < pending_.n_channels; ++i) {
        const std::string& ch = pending_.channel[i];
        if (inbox_.subscribesTo(ch) && inbox_.lastSeq(ch) < pending_.last_seq[i])
          publisher_.requestResend(ch, inbox_.lastSeq(ch) + 1, pending_.last_seq[i]);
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
  if (secondsSince(last_progress_) > timeout_s_) {
    std::ostringstream msg;
    msg << name_ << ": ";
    if (has_pending_) {
      const std::string ch = missingInput(pending_);
      msg << "tick " << pending_.header.tick << " waits " << timeout_s_ << " s for " << ch << " (have seq "
          << inbox_.lastSeq(ch) << "; " << (inbox_.pendingGaps().empty() ? "no gap" : inbox_.pendingGaps()) << ")";
    } else {
      msg << "no tick from the plant for " << timeout_s_ << " s" << (started_ ? "" : " (it never started)");
    }
    throw LockstepError(msg.str());
  }
}

void LockstepParticipant::onTickMessage(const tick_t& tick) {
  if (tick.final_tick == kTickShutdown) {
    shutdown_ = true;
    return;
  }
  if (finished_ || tick.header.tick <= last_tick_seen_) return;
  last_tick_seen_ = tick.header.tick;
  started_ = true;
  last_progress_ = WallClock::now();
  if (!tick.final_tick && !schedule_.at(tick.header.tick)) return;
  pending_ = tick;
  has_pending_ = true;
}

std::string LockstepParticipant::missingInput(const tick_t& tick) const {
  for (int i = 0; i < tick.n_channels; ++i) {
    const std::string& ch = tick.channel[i];
    if (inbox_.subscribesTo(ch) && inbox_.lastSeq(ch) < tick.last_seq[i]) return ch;
  }
  return {};
}

void LockstepParticipant::tryAct() {
  if (!has_pending_ || finished_) return;
  if (!missingInput(pending_).empty()) return;
  has_pending_ = false;
  SeqMap covered;
  for (int i = 0; i < pending_.n_channels; ++i) covered[pending_.channel[i]] = pending_.last_seq[i];
  inbox_.release(covered);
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
  done_t d;
  d.participant = name_;
  fillSeqs(publisher_.lastSeq(), channels::kHelloPrefix, d.n_channels, d.channel, d.last_seq);
  publisher_.publish(done_channel_, d, pending_.header.tick, pending_.header.sim_time_ns);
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
                               double timeout_s)
    : inbox_(inbox), publisher_(publisher), timeout_s_(timeout_s) {
  inbox_.expectRun(publisher_.runId());
  inbox_.onGap([this](const std::string& ch, int64_t first, int64_t last) { publisher_.requestResend(ch, first, last); });
  for (const auto& name : participants) {
    peers_.push_back(Peer{name, {}, false, -1, {}});
    inbox_.on<hello_t>(channels::forParticipant(channels::kHelloPrefix, name), [this](const hello_t& h) {
      Peer* p = find(h.participant);
      if (!p || p->present) return;
      if (h.period_ticks < 1) throw LockstepError(h.participant + ": hello with period " + std::to_string(h.period_ticks));
      p->present = true;
      p->schedule = Schedule{h.period_ticks, h.offset_ticks};
    });
    inbox_.on<done_t>(channels::forParticipant(channels::kDonePrefix, name), [this](const done_t& d) {
      Peer* p = find(d.participant);
      if (!p) return;
      p->last_done_tick = d.header.tick;
      for (int i = 0; i < d.n_channels; ++i) p->published[d.channel[i]] = d.last_seq[i];
    });
  }
  since_ = WallClock::now();
}

LockstepMaster::Peer* LockstepMaster::find(const std::string& name) {
  for (auto& p : peers_)
    if (p.name == name) return &p;
  return nullptr;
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

void LockstepMaster::publishTick(int64_t tick, int64_t sim_time_ns, bool final) {
  SeqMap barrier = publisher_.lastSeq();
  for (const auto& p : peers_) {
    for (const auto& [ch, seq] : p.published) barrier[ch] = seq;
    const std::string done = channels::forParticipant(channels::kDonePrefix, p.name);
    if (inbox_.lastSeq(done) >= 0) barrier[done] = inbox_.lastSeq(done);
  }
  tick_t t;
  t.final_tick = final ? kTickFinal : kTickNormal;
  fillSeqs(barrier, channels::kHelloPrefix, t.n_channels, t.channel, t.last_seq);
  pending_tick_ = tick;
  pending_final_ = final;
  since_ = WallClock::now();
  publisher_.publish(channels::kTick, t, tick, sim_time_ns);
}

bool LockstepMaster::tickComplete() const {
  for (const auto& p : peers_) {
    if (!pending_final_ && !p.schedule.at(pending_tick_)) continue;
    if (p.last_done_tick < pending_tick_) return false;
    for (const auto& [ch, seq] : p.published)
      if (inbox_.subscribesTo(ch) && inbox_.lastSeq(ch) < seq) return false;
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
  publisher_.republishLatest(channels::kTick);  // receivers drop it if they had it
  for (const auto& p : peers_) {
    if (!pending_final_ && !p.schedule.at(pending_tick_)) continue;
    if (p.last_done_tick < pending_tick_) {
      const std::string done = channels::forParticipant(channels::kDonePrefix, p.name);
      publisher_.requestResend(done, inbox_.lastSeq(done) + 1, -1);
    }
    for (const auto& [ch, seq] : p.published)
      if (inbox_.subscribesTo(ch) && inbox_.lastSeq(ch) < seq) publisher_.requestResend(ch, inbox_.lastSeq(ch) + 1, seq);
  }
  inbox_.requestOpenGaps();
}

void LockstepMaster::publishShutdown(int64_t tick, int64_t sim_time_ns) {
  tick_t t;
  t.final_tick = kTickShutdown;
  t.n_channels = 0;
  publisher_.publish(channels::kTick, t, tick, sim_time_ns);
  publisher_.republishLatest(channels::kTick);  // a lost word only costs the grace period
}

}  // namespace aerocosim
