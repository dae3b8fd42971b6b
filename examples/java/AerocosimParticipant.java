import aerocosim.done_t;
import aerocosim.header_t;
import aerocosim.hello_t;
import aerocosim.resend_t;
import aerocosim.tick_t;
import java.io.IOException;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import lcm.lcm.LCM;
import lcm.lcm.LCMDataInputStream;
import lcm.lcm.LCMDataOutputStream;
import lcm.lcm.LCMEncodable;
import lcm.lcm.LCMSubscriber;

/**
 * The participant's side of aerocosim's message contract (docs/messages.md), for any component
 * written in Java: the time header on every message (this run's id, one numbering per channel),
 * the hellos before tick 0, the plant's TICK as the clock, resends from a history, and in lockstep
 * the barrier (act once the tick's inputs are in, then answer done_t). A component says which
 * channels it reads and what it does at its ticks (Component).
 */
public final class AerocosimParticipant implements LCMSubscriber {
  /** What a component does. Called on LCM's receive thread, one call at a time. */
  public interface Component {
    /** A message of a channel it reads, of this run, in order (decode it from the bytes). */
    void onMessage(String channel, byte[] data, long seq) throws IOException;
    /** One of its ticks: act on the newest inputs, publish through the participant. */
    void onTick(tick_t tick) throws IOException;
  }

  static final int HISTORY = 4096;  // messages kept per channel for resend requests (as the C++ side)

  final LCM lcm;
  final String name;
  final long runId;
  final boolean lockstep;
  final long periodTicks;
  private final Component component;
  private final List<String> inputs;
  private final Map<String, Long> published = new TreeMap<>();  // channel -> last seq (name order, as done_t lists)
  private final Map<String, byte[][]> history = new HashMap<>();
  private final Map<String, Long> received = new HashMap<>();   // input channel -> last seq delivered
  private final Map<String, List<Object[]>> waiting = new HashMap<>();  // lockstep: {seq, bytes} past the barrier
  private long helloSeq = -1;
  private long lastTick = -1, newestInputTick = -1;
  private tick_t pending;        // lockstep: a tick whose barrier has not been reached yet
  private volatile boolean started = false, finished = false, shutdown = false;
  private long pendingSince = 0;

  AerocosimParticipant(LCM lcm, String name, long runId, boolean lockstep, long periodTicks, List<String> inputs,
                       Component component) {
    this.lcm = lcm;
    this.name = name;
    this.runId = runId;
    this.lockstep = lockstep;
    this.periodTicks = periodTicks;
    this.inputs = inputs;
    this.component = component;
    lcm.subscribe("TICK", this);
    lcm.subscribe("RESEND_.*", this);
    for (String ch : inputs) lcm.subscribe(ch, this);
  }

  String upperName() { return name.toUpperCase(); }

  /** The header of the next message on `channel`, stamped with tick k. */
  synchronized header_t stamp(String channel, long tick, long simTimeNs) {
    header_t h = new header_t();
    h.sim_time_ns = simTimeNs;
    h.tick = tick;
    h.seq = published.getOrDefault(channel, -1L) + 1;
    h.run_id = runId;
    return h;
  }

  /** Publishes a message whose header came from stamp(channel, ...) and keeps it for resends. */
  synchronized void publish(String channel, LCMEncodable msg, long seq) throws IOException {
    LCMDataOutputStream out = new LCMDataOutputStream();
    msg.encode(out);
    byte[] bytes = out.toByteArray();
    history.computeIfAbsent(channel, c -> new byte[HISTORY][])[(int) (seq % HISTORY)] = bytes;
    published.put(channel, seq);
    lcm.publish(channel, bytes, 0, bytes.length);
  }

  /**
   * Before tick 0, after 2 ms, then twice as long each time up to every 50 ms: who we are and
   * when we act (HELLO_<NAME>). The plant may start listening after the first one.
   */
  void sayHelloUntilStarted() throws IOException, InterruptedException {
    long pauseMs = 2;
    while (!started && !shutdown) {
      hello_t h = new hello_t();
      h.header = new header_t();
      h.header.seq = ++helloSeq;
      h.header.run_id = runId;
      h.participant = name;
      h.period_ticks = periodTicks;
      h.offset_ticks = 0;
      // The experiment we were given, which the plant checks against its own (0: say nothing).
      final String hash = System.getenv("AEROCOSIM_SCENARIO_HASH");
      final String label = System.getenv("AEROCOSIM_SCENARIO_LABEL");
      h.scenario_hash = hash == null ? 0 : Long.parseLong(hash);
      h.scenario = label == null ? "" : label;
      LCMDataOutputStream out = new LCMDataOutputStream();
      h.encode(out);
      byte[] b = out.toByteArray();
      lcm.publish("HELLO_" + upperName(), b, 0, b.length);
      Thread.sleep(pauseMs);
      pauseMs = Math.min(2 * pauseMs, 50);
    }
  }

  /** Until the plant says the run is over (or 2 s after the final tick, if that word is lost). */
  void waitForTheEnd() throws InterruptedException {
    long finishedAt = 0;
    while (!shutdown) {
      Thread.sleep(10);
      synchronized (this) {
        if (finished && finishedAt == 0) finishedAt = System.nanoTime();
        if (finishedAt != 0 && System.nanoTime() - finishedAt > 2_000_000_000L) return;
        repairBarrier();
      }
    }
  }

  @Override
  public synchronized void messageReceived(LCM lcm, String channel, LCMDataInputStream ins) {
    try {
      byte[] data = new byte[ins.available()];
      ins.readFully(data);
      header_t h = peekHeader(data);
      if (h == null || h.run_id != runId) return;  // too short, or another run's: not ours
      if (channel.equals("TICK")) {
        onTickMessage(new tick_t(data));
      } else if (channel.startsWith("RESEND_")) {
        serve(new resend_t(data));
      } else if (inputs.contains(channel)) {
        final long last = received.getOrDefault(channel, -1L);
        if (h.seq <= last) return;  // a duplicate (or a resend we had)
        if (h.seq > last + 1) request(channel, last + 1, h.seq - 1);  // a gap: ask for it, keep the newest
        received.put(channel, h.seq);
        newestInputTick = Math.max(newestInputTick, h.tick);
        if (lockstep)  // gated: it reaches the component once a barrier covers it
          waiting.computeIfAbsent(channel, c -> new ArrayList<>()).add(new Object[] {h.seq, data});
        else  // real time: as it comes
          component.onMessage(channel, data, h.seq);
      }
      tryAct();
    } catch (IOException e) {
      System.err.println(name + " (java): a message on " + channel + " does not decode: " + e.getMessage());
    }
  }

  private void onTickMessage(tick_t t) throws IOException {
    if (t.final_tick == 2) {  // shutdown
      shutdown = true;
      return;
    }
    if (finished || t.header.tick <= lastTick) return;
    lastTick = t.header.tick;
    started = true;
    if (t.final_tick == 0 && t.header.tick % periodTicks != 0) return;
    // Real time: a tick older than inputs already here is stale (we fell behind): the newer
    // TICK is on its way, act on that one.
    if (!lockstep && t.final_tick == 0 && t.header.tick < newestInputTick) return;
    pending = t;
    pendingSince = System.nanoTime();
  }

  /** Lockstep: once every input the barrier lists has arrived, hand over what it covers and act. */
  private void tryAct() throws IOException {
    if (pending == null) return;
    if (lockstep) {
      for (String ch : inputs)
        if (received.getOrDefault(ch, -1L) < barrierOf(pending, ch)) return;
      for (String ch : inputs) {  // in arrival order, what the barrier covers; the rest waits
        List<Object[]> list = waiting.getOrDefault(ch, new ArrayList<>());
        List<Object[]> later = new ArrayList<>();
        for (Object[] m : list) {
          if ((Long) m[0] <= barrierOf(pending, ch)) component.onMessage(ch, (byte[]) m[1], (Long) m[0]);
          else later.add(m);
        }
        waiting.put(ch, later);
      }
    }
    tick_t t = pending;
    pending = null;
    component.onTick(t);
    if (t.final_tick == 1) finished = true;
    if (lockstep) answer(t);
  }

  /** done_t: what we published so far (hellos aside), so the plant waits for it. */
  private void answer(tick_t t) throws IOException {
    String channel = "DONE_" + upperName();
    done_t d = new done_t();
    d.header = stamp(channel, t.header.tick, t.header.sim_time_ns);
    d.participant = name;
    d.n_channels = published.size();
    d.channel = published.keySet().toArray(new String[0]);
    d.last_seq = new long[d.n_channels];
    int i = 0;
    for (long s : published.values()) d.last_seq[i++] = s;
    publish(channel, d, d.header.seq);
  }

  private static long barrierOf(tick_t t, String channel) {
    for (int i = 0; i < t.n_channels; ++i)
      if (t.channel[i].equals(channel)) return t.last_seq[i];
    return -1;
  }

  /** Lockstep: a barrier not reached within 10 ms: ask for what is missing. */
  private void repairBarrier() {
    if (!lockstep || pending == null || System.nanoTime() - pendingSince < 10_000_000L) return;
    for (String ch : inputs) {
      final long have = received.getOrDefault(ch, -1L), need = barrierOf(pending, ch);
      if (have < need) request(ch, have + 1, need);
    }
    pendingSince = System.nanoTime();
  }

  private void request(String channel, long first, long last) {
    try {
      resend_t r = new resend_t();
      r.header = new header_t();
      r.header.run_id = runId;
      r.requester = name;
      r.channel = channel;
      r.first_seq = first;
      r.last_seq = last;
      LCMDataOutputStream out = new LCMDataOutputStream();
      r.encode(out);
      byte[] b = out.toByteArray();
      lcm.publish("RESEND_" + upperName(), b, 0, b.length);
    } catch (IOException e) {
      System.err.println(name + " (java): cannot send a resend request: " + e.getMessage());
    }
  }

  /** Someone missed our messages: the same bytes again, from the history. */
  private void serve(resend_t r) throws IOException {
    byte[][] kept = history.get(r.channel);
    Long newest = published.get(r.channel);
    if (kept == null || newest == null) return;  // not ours
    final long last = r.last_seq < 0 ? newest : Math.min(r.last_seq, newest);
    for (long s = Math.max(r.first_seq, Math.max(0, newest - HISTORY + 1)); s <= last; ++s) {
      byte[] b = kept[(int) (s % HISTORY)];
      lcm.publish(r.channel, b, 0, b.length);
    }
  }

  /** The time header that leads every aerocosim message (after the 8-byte type fingerprint). */
  static header_t peekHeader(byte[] data) {
    if (data.length < 8 + 32) return null;
    java.nio.ByteBuffer b = java.nio.ByteBuffer.wrap(data, 8, 32);  // big-endian, as LCM encodes
    header_t h = new header_t();
    h.sim_time_ns = b.getLong();
    h.tick = b.getLong();
    h.seq = b.getLong();
    h.run_id = b.getLong();
    return h;
  }
}
