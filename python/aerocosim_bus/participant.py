"""The participant's side of aerocosim's message contract (docs/messages.md), for any component
written in Python: the time header on every message (this run's id, one numbering per channel),
the hellos before tick 0, the plant's TICK as the clock, resends from a history, and in lockstep
the barrier (act once the tick's inputs are in, then answer done_t).

A component says which channels it reads and what it does at its ticks::

    class Component:
        def on_message(self, channel, data, seq): ...   # a message of this run, in order
        def on_tick(self, tick): ...                    # act on the newest inputs, publish

One thread, no callbacks from elsewhere: ``run()`` waits on the socket and calls the
component between datagrams. Everything heard that is not for us (another run, too short,
undecodable, a duplicate) is counted in ``ignored`` and dropped.
"""

import os
import struct
import sys
import time

from aerocosim import done_t, header_t, hello_t, resend_t, tick_t

from .udpm import UdpmBus

HISTORY = 4096  # messages kept per channel for resend requests (as the C++ side)
TICK_NORMAL, TICK_FINAL, TICK_SHUTDOWN = 0, 1, 2
REPAIR_AFTER_S = 0.010  # a barrier not reached by then: ask for what is missing
LINGER_AFTER_FINAL_S = 2.0  # if the plant's shutdown word is lost


def peek_header(data):
    """(sim_time_ns, tick, seq, run_id) of any aerocosim message (after the 8-byte type
    fingerprint, big-endian as LCM encodes), or None when it is too short."""
    if len(data) < 8 + 32:
        return None
    return struct.unpack_from(">qqqq", data, 8)


class RunEnvironmentError(RuntimeError):
    """A variable `aerocosim run --controller-cmd` sets is missing or not a number."""


def run_environment(environ=None):
    """What ``aerocosim run ... --controller-cmd`` tells the process (docs/messages.md), as a
    dict: url, run_id, lockstep, plant_hz, controller_hz, period_ticks, offset_ticks, delay_ticks,
    n_ticks, scenario_hash, scenario_label, component (the part it is in place of: "controller",
    or a split controller's stage, "reference" or "outer"), stage, stage_hz. In a stage's place
    period_ticks and offset_ticks are the stage's (docs/controller_processes.md). Raises
    RunEnvironmentError naming the variable."""
    env = os.environ if environ is None else environ

    def need(key):
        value = env.get(key, "")
        if not value:
            raise RunEnvironmentError("%s is not set (start this with aerocosim run ... --controller-cmd)" % key)
        return value

    def number(key, kind):
        text = need(key)
        try:
            return kind(text)
        except ValueError:
            raise RunEnvironmentError("%s=%s is not a number" % (key, text)) from None

    plant_hz, controller_hz = number("AEROCOSIM_PLANT_HZ", float), number("AEROCOSIM_CONTROLLER_HZ", float)
    if not (plant_hz > 0 and controller_hz > 0):
        raise RunEnvironmentError("AEROCOSIM_PLANT_HZ=%g and AEROCOSIM_CONTROLLER_HZ=%g must be positive rates" %
                                  (plant_hz, controller_hz))
    mode = need("AEROCOSIM_MODE")
    if mode not in ("lockstep", "realtime"):
        raise RunEnvironmentError("AEROCOSIM_MODE=%s is neither lockstep nor realtime" % mode)
    component = env.get("AEROCOSIM_COMPONENT") or "controller"
    stage = env.get("AEROCOSIM_STAGE", "")
    period, offset, stage_hz = max(1, round(plant_hz / controller_hz)), 0, 0.0
    if stage:
        stage_hz = number("AEROCOSIM_STAGE_HZ", float)
        if not stage_hz > 0:
            raise RunEnvironmentError("AEROCOSIM_STAGE_HZ=%g must be a positive rate" % stage_hz)
        if component == stage:
            period, offset = max(1, round(plant_hz / stage_hz)), number("AEROCOSIM_STAGE_FIRST_TICK", int)
    return {
        "url": need("AEROCOSIM_LCM_URL"),
        "run_id": number("AEROCOSIM_RUN_ID", int),
        "lockstep": mode == "lockstep",
        "plant_hz": plant_hz,
        "controller_hz": controller_hz,
        "period_ticks": period,
        "offset_ticks": offset,
        "component": component,
        "stage": stage,
        "stage_hz": stage_hz,
        "delay_ticks": number("AEROCOSIM_DELAY_TICKS", int),
        "n_ticks": number("AEROCOSIM_N_TICKS", int),
        "scenario_hash": int(env.get("AEROCOSIM_SCENARIO_HASH") or 0),
        "scenario_label": env.get("AEROCOSIM_SCENARIO_LABEL", ""),
    }


class Participant:
    """One component on the bus: ``stamp`` and ``publish`` its messages, ``run()`` until the
    plant says the run is over."""

    def __init__(self, bus, name, run_id, lockstep, period_ticks, inputs, component, scenario_hash=0,
                 scenario_label="", offset_ticks=0):
        self.bus = bus
        self.name = name
        self.run_id = run_id
        self.lockstep = lockstep
        self.period_ticks = period_ticks
        self.offset_ticks = offset_ticks  # it acts at ticks k with k % period == offset % period
        self.inputs = list(inputs)
        self.component = component
        self.scenario_hash = scenario_hash
        self.scenario_label = scenario_label
        self.ignored = {"other_run": 0, "too_short": 0, "undecodable": 0, "duplicate": 0}
        self.resends_served = 0
        self.resends_asked = 0
        self._published = {}  # channel -> last seq
        self._history = {}  # channel -> [bytes] * HISTORY
        self._received = {ch: -1 for ch in self.inputs}  # input channel -> last seq delivered
        self._waiting = {ch: [] for ch in self.inputs}  # lockstep: (seq, bytes) past the barrier
        self._hello_seq = -1
        self._last_tick = -1
        self._newest_input_tick = -1
        self._pending = None  # a tick whose barrier has not been reached yet
        self._pending_since = 0.0
        self.started = self.finished = self.shutdown = False

    @classmethod
    def from_environment(cls, name, inputs, component, run_env=None):
        """The participant of a process started by ``aerocosim run ... --controller-cmd``
        (`run_env`: what ``run_environment()`` returned, if the caller read it already)."""
        e = run_env or run_environment()
        return cls(UdpmBus(e["url"]), name, e["run_id"], e["lockstep"], e["period_ticks"], inputs, component,
                   e["scenario_hash"], e["scenario_label"], e["offset_ticks"])

    # ---------------------------------------------------------------- publishing

    def stamp(self, channel, tick, sim_time_ns):
        """The header of the next message on `channel`, stamped with tick k."""
        h = header_t()
        h.sim_time_ns = sim_time_ns
        h.tick = tick
        h.seq = self._published.get(channel, -1) + 1
        h.run_id = self.run_id
        return h

    def publish(self, channel, msg):
        """Publishes a message whose header came from ``stamp(channel, ...)`` and keeps it for
        resends."""
        data = msg.encode()
        seq = msg.header.seq
        self._history.setdefault(channel, [None] * HISTORY)[seq % HISTORY] = data
        self._published[channel] = seq
        self.bus.publish(channel, data)

    # ---------------------------------------------------------------- the loop

    def run(self):
        """Hellos until the first tick, then the run, until the plant's shutdown word (or 2 s
        after the final tick if that word is lost)."""
        hello_pause, next_hello = 0.002, 0.0
        finished_at = None
        while not self.shutdown:
            now = time.monotonic()
            if not self.started and now >= next_hello:
                self._say_hello()
                next_hello = now + hello_pause
                hello_pause = min(2 * hello_pause, 0.050)  # after 2 ms, then twice as long, up to 50 ms
            if self.finished:
                finished_at = finished_at or now
                if now - finished_at > LINGER_AFTER_FINAL_S:
                    return
            self._repair_barrier(now)
            wait = max(0.0, next_hello - now) if not self.started else REPAIR_AFTER_S
            for channel, data in self.bus.receive(wait):
                self._on_message(channel, data)

    def _say_hello(self):
        h = hello_t()
        self._hello_seq += 1
        h.header = header_t()
        h.header.seq = self._hello_seq
        h.header.run_id = self.run_id
        h.participant = self.name
        h.period_ticks = self.period_ticks
        h.offset_ticks = self.offset_ticks
        # The experiment we were given, which the plant checks against its own (0: say nothing).
        h.scenario_hash = self.scenario_hash
        h.scenario = self.scenario_label
        self.bus.publish("HELLO_" + self.name.upper(), h.encode())

    def _on_message(self, channel, data):
        if channel != "TICK" and channel not in self._received and not channel.startswith("RESEND_"):
            return  # another component's traffic: nothing for us
        h = peek_header(data)
        if h is None:
            self.ignored["too_short"] += 1
            return
        _, tick, seq, run_id = h
        if run_id != self.run_id:
            self.ignored["other_run"] += 1
            return
        try:
            if channel == "TICK":
                self._on_tick_message(tick_t.decode(data))
            elif channel.startswith("RESEND_"):
                self._serve(resend_t.decode(data))
            else:
                last = self._received[channel]
                if seq <= last:
                    self.ignored["duplicate"] += 1  # or a resend we had
                    return
                if seq > last + 1:
                    self._request(channel, last + 1, seq - 1)  # a gap: ask for it, keep the newest
                self._received[channel] = seq
                self._newest_input_tick = max(self._newest_input_tick, tick)
                if self.lockstep:  # gated: it reaches the component once a barrier covers it
                    self._waiting[channel].append((seq, data))
                else:  # real time: as it comes
                    self.component.on_message(channel, data, seq)
        except (ValueError, struct.error) as e:  # lcm-gen's decode: a bad fingerprint, short bytes
            self.ignored["undecodable"] += 1
            if self.ignored["undecodable"] == 1:
                print("%s (python): a message on %s does not decode: %s" % (self.name, channel, e), file=sys.stderr)
            return
        self._try_act()

    def _on_tick_message(self, t):
        if t.final_tick == TICK_SHUTDOWN:
            self.shutdown = True
            return
        if self.finished or t.header.tick <= self._last_tick:
            return  # the plant sends a tick again when an answer is late: we had it
        self._last_tick = t.header.tick
        self.started = True
        if t.final_tick == TICK_NORMAL and t.header.tick % self.period_ticks != self.offset_ticks % self.period_ticks:
            return
        # Real time: a tick older than inputs already here is stale (we fell behind): the newer
        # TICK is on its way, act on that one.
        if not self.lockstep and t.final_tick == TICK_NORMAL and t.header.tick < self._newest_input_tick:
            return
        self._pending = t
        self._pending_since = time.monotonic()

    @staticmethod
    def _barrier_of(t, channel):
        for name, seq in zip(t.channel, t.last_seq):
            if name == channel:
                return seq
        return -1

    def _try_act(self):
        """Lockstep: once every input the barrier lists has arrived, hand over what it covers
        and act."""
        t = self._pending
        if t is None:
            return
        if self.lockstep:
            barriers = {ch: self._barrier_of(t, ch) for ch in self.inputs}
            if any(self._received[ch] < barriers[ch] for ch in self.inputs):
                return
            for ch in self.inputs:  # in arrival order, what the barrier covers; the rest waits
                later = []
                for seq, data in self._waiting[ch]:
                    if seq <= barriers[ch]:
                        self.component.on_message(ch, data, seq)
                    else:
                        later.append((seq, data))
                self._waiting[ch] = later
        self._pending = None
        self.component.on_tick(t)
        if t.final_tick == TICK_FINAL:
            self.finished = True
        if self.lockstep:
            self._answer(t)

    def _answer(self, t):
        """done_t: what we published so far (hellos and our done_t aside), so the plant waits
        for it."""
        channel = "DONE_" + self.name.upper()
        d = done_t()
        d.header = self.stamp(channel, t.header.tick, t.header.sim_time_ns)
        d.participant = self.name
        names = sorted(ch for ch in self._published if ch != channel)
        d.n_channels = len(names)
        d.channel = names
        d.last_seq = [self._published[ch] for ch in names]
        self.publish(channel, d)

    def _repair_barrier(self, now):
        """Lockstep: a barrier not reached within 10 ms: ask for what is missing."""
        if not self.lockstep or self._pending is None or now - self._pending_since < REPAIR_AFTER_S:
            return
        for ch in self.inputs:
            have, need = self._received[ch], self._barrier_of(self._pending, ch)
            if have < need:
                self._request(ch, have + 1, need)
        self._pending_since = now

    def _request(self, channel, first, last):
        r = resend_t()
        r.header = header_t()
        r.header.run_id = self.run_id
        r.requester = self.name
        r.channel = channel
        r.first_seq = first
        r.last_seq = last
        self.resends_asked += 1
        self.bus.publish("RESEND_" + self.name.upper(), r.encode())

    def _serve(self, r):
        """Someone missed our messages: the same bytes again, from the history."""
        kept, newest = self._history.get(r.channel), self._published.get(r.channel)
        if kept is None or newest is None:
            return  # not ours
        last = newest if r.last_seq < 0 else min(r.last_seq, newest)
        for s in range(max(r.first_seq, max(0, newest - HISTORY + 1)), last + 1):
            self.bus.publish(r.channel, kept[s % HISTORY])
            self.resends_served += 1

    def report(self):
        """One line of what was heard and dropped, for the end of the run."""
        dropped = ", ".join("%d %s" % (n, k.replace("_", " ")) for k, n in self.ignored.items() if n)
        return "%s (python): %d malformed datagrams, ignored: %s; resends asked %d, served %d" % (
            self.name, self.bus.malformed, dropped or "nothing", self.resends_asked, self.resends_served)
