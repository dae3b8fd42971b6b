"""aerocosim_bus without a network: the udpm datagrams (LC02, LC03) against the format as liblcm
1.3 sends it, the URL's checks, and the participant's lockstep rules on a bus kept in memory.

Run by ctest as `python3 -m unittest` with PYTHONPATH=<build>/python. That it speaks to liblcm
itself is python_bus_speaks_lcm.sh; that it flies a run, external_controller_run.sh.
"""

import struct
import unittest

from aerocosim import done_t, header_t, hello_t, resend_t, sensor_attitude_t, tick_t
from aerocosim_bus import Participant, RunEnvironmentError, UdpmUrlError, parse_udpm_url, peek_header, run_environment
from aerocosim_bus.udpm import Reassembly, fragment_datagrams, short_datagram

RUN_ID = 424242


class Url(unittest.TestCase):
    def test_defaults_and_options_as_liblcm(self):
        self.assertEqual(parse_udpm_url("udpm://"), ("239.255.76.67", 7667, 0, 0))
        self.assertEqual(parse_udpm_url("udpm://239.255.1.2:4000?ttl=1&recv_buf_size=4194304"),
                         ("239.255.1.2", 4000, 1, 4194304))

    def test_a_bad_url_names_its_part(self):
        for url, part in (("udp://1.2.3.4", "not a udpm"), ("udpm://10.0.0.1:7667", "not a multicast"),
                          ("udpm://239.255.76.67:0", "port '0'"), ("udpm://239.255.76.67:7667?ttl=300", "ttl '300'"),
                          ("udpm://239.255.76.67:7667?mode=w", "unknown option 'mode'")):
            with self.assertRaises(UdpmUrlError) as e:
                parse_udpm_url(url)
            self.assertIn(part, str(e.exception))


class Datagrams(unittest.TestCase):
    def test_a_short_message_is_magic_seqno_channel_nul_payload(self):
        d = short_datagram(7, "TICK", b"\x01\x02")
        self.assertEqual(d, b"LC02" + struct.pack(">I", 7) + b"TICK\0\x01\x02")

    def test_a_long_message_is_split_as_liblcm_splits_it(self):
        data = bytes(i % 256 for i in range(200_003))
        frags = fragment_datagrams(3, "BIG", data)
        # 65,487 bytes after each 20-byte header; the first fragment's count includes "BIG\0".
        self.assertEqual(len(frags), 4)
        self.assertEqual([len(f) - 20 for f in frags[:3]], [65487] * 3)
        magic, seqno, size, offset, number, count = struct.unpack_from(">IIIIHH", frags[1])
        self.assertEqual((magic, seqno, size, offset, number, count), (0x4C433033, 3, 200_003, 65487 - 4, 1, 4))
        self.assertEqual(frags[0][20:24], b"BIG\0")
        r = Reassembly()
        got = [r.add(f, ("127.0.0.1", 1)) for f in frags]
        self.assertEqual(got[:3], [None] * 3)
        self.assertEqual(got[3], ("BIG", data))

    def test_a_message_whose_first_fragment_is_lost_is_lost(self):
        frags = fragment_datagrams(9, "BIG", bytes(100_000))
        r = Reassembly()
        self.assertIsNone(r.add(frags[1], ("h", 1)))

    def test_fragments_of_two_senders_do_not_mix(self):
        a = fragment_datagrams(1, "A", b"a" * 70_000)
        b = fragment_datagrams(1, "B", b"b" * 70_000)
        r = Reassembly()
        self.assertIsNone(r.add(a[0], ("h", 1)))
        self.assertIsNone(r.add(b[0], ("h", 2)))
        self.assertEqual(r.add(b[1], ("h", 2)), ("B", b"b" * 70_000))
        self.assertEqual(r.add(a[1], ("h", 1)), ("A", b"a" * 70_000))

    def test_a_malformed_fragment_is_refused(self):
        good = fragment_datagrams(1, "A", b"a" * 70_000)[0]
        r = Reassembly()
        for bad in (good[:10], good[:16] + struct.pack(">HH", 2, 2), good[:8] + struct.pack(">I", 1 << 30) + good[12:]):
            with self.assertRaises(ValueError):
                r.add(bad, ("h", 1))


class MemoryBus:
    """What a participant published, decoded by channel; nothing is received."""

    def __init__(self):
        self.sent = []
        self.malformed = 0

    def publish(self, channel, data):
        self.sent.append((channel, bytes(data)))

    def on(self, channel):
        return [d for c, d in self.sent if c == channel]


def message(cls, channel_seq, tick, run_id=RUN_ID, **fields):
    m = cls()
    m.header = header_t()
    m.header.tick, m.header.seq, m.header.run_id, m.header.sim_time_ns = tick, channel_seq, run_id, tick * 1_000_000
    for k, v in fields.items():
        setattr(m, k, v)
    return m.encode()


def tick(k, barrier, seq=None, final=0, run_id=RUN_ID):
    names = sorted(barrier)
    return message(tick_t, k if seq is None else seq, k, run_id, final_tick=final, n_channels=len(names),
                   channel=names, last_seq=[barrier[n] for n in names])


def attitude(seq, k, run_id=RUN_ID):
    return message(sensor_attitude_t, seq, k, run_id, theta1=0.1 * seq, theta1_dot=0.0)


class Recorder:
    def __init__(self):
        self.events = []
        self.bus = None

    def on_message(self, channel, data, seq):
        self.events.append(("message", channel, seq))

    def on_tick(self, t):
        self.events.append(("tick", t.header.tick))
        h = self.bus.stamp("ACTUATOR_CMD", t.header.tick, t.header.sim_time_ns)
        cmd = sensor_attitude_t()  # any type with a header: the test reads only the header
        cmd.header = h
        self.bus.publish("ACTUATOR_CMD", cmd)


class LockstepRules(unittest.TestCase):
    def setUp(self):
        self.bus = MemoryBus()
        self.component = Recorder()
        self.p = Participant(self.bus, "controller", RUN_ID, True, 2, ["SENSOR_ATTITUDE"], self.component)
        self.component.bus = self.p

    def test_it_acts_once_the_barrier_is_in_and_answers_what_it_published(self):
        self.p._on_message("TICK", tick(0, {"SENSOR_ATTITUDE": 0}))
        self.assertEqual(self.component.events, [])  # the sample of tick 0 is not here yet
        self.p._on_message("SENSOR_ATTITUDE", attitude(0, 0))
        self.p._on_message("SENSOR_ATTITUDE", attitude(1, 1))  # past the barrier: held back
        self.assertEqual(self.component.events, [("message", "SENSOR_ATTITUDE", 0), ("tick", 0)])
        done = done_t.decode(self.bus.on("DONE_CONTROLLER")[0])
        self.assertEqual((done.participant, done.channel, list(done.last_seq)), ("controller", ["ACTUATOR_CMD"], [0]))
        self.assertEqual(done.header.run_id, RUN_ID)
        # Tick 1 is not its (period 2); tick 2 hands over seq 1 before acting.
        self.p._on_message("TICK", tick(1, {"SENSOR_ATTITUDE": 1}))
        self.p._on_message("TICK", tick(2, {"SENSOR_ATTITUDE": 1}))
        self.assertEqual(self.component.events[2:], [("message", "SENSOR_ATTITUDE", 1), ("tick", 2)])

    def test_an_offset_schedule_acts_on_its_own_ticks_and_says_so(self):
        bus, rec = MemoryBus(), Recorder()
        p = Participant(bus, "outer", RUN_ID, True, 100, [], rec, offset_ticks=1)
        rec.bus = p
        p._say_hello()
        h = hello_t.decode(bus.on("HELLO_OUTER")[0])
        self.assertEqual((h.period_ticks, h.offset_ticks), (100, 1))
        for k in (0, 1, 2, 101):
            p._on_message("TICK", tick(k, {}))
        self.assertEqual(rec.events, [("tick", 1), ("tick", 101)])

    def test_another_run_a_duplicate_and_garbage_are_counted_and_ignored(self):
        self.p._on_message("SENSOR_ATTITUDE", attitude(0, 0, run_id=RUN_ID + 1))
        self.p._on_message("SENSOR_ATTITUDE", attitude(0, 0))
        self.p._on_message("SENSOR_ATTITUDE", attitude(0, 0))
        self.p._on_message("SENSOR_ATTITUDE", b"\x00" * 12)
        self.p._on_message("TICK", b"\x00" * 8 + struct.pack(">qqqq", 0, 0, 0, RUN_ID) + b"\xff")
        self.assertEqual(self.p.ignored, {"other_run": 1, "too_short": 1, "undecodable": 1, "duplicate": 1})
        self.p._on_message("TICK", tick(0, {"SENSOR_ATTITUDE": 0}))
        self.assertEqual(self.component.events, [("message", "SENSOR_ATTITUDE", 0), ("tick", 0)])
        self.p._on_message("TICK", tick(0, {"SENSOR_ATTITUDE": 0}))  # the plant's repeat of a late tick
        self.assertEqual(len(self.bus.on("DONE_CONTROLLER")), 1)

    def test_a_gap_is_asked_for_and_our_own_messages_are_resent_byte_for_byte(self):
        self.p._on_message("SENSOR_ATTITUDE", attitude(2, 2))
        r = resend_t.decode(self.bus.on("RESEND_CONTROLLER")[0])
        self.assertEqual((r.requester, r.channel, r.first_seq, r.last_seq), ("controller", "SENSOR_ATTITUDE", 0, 1))
        self.p._on_message("TICK", tick(0, {"SENSOR_ATTITUDE": 2}))
        sent = self.bus.on("ACTUATOR_CMD")
        ask = resend_t()
        ask.header = header_t()
        ask.header.run_id = RUN_ID
        ask.requester, ask.channel, ask.first_seq, ask.last_seq = "plant", "ACTUATOR_CMD", 0, -1
        self.p._on_message("RESEND_PLANT", ask.encode())
        self.assertEqual(self.bus.on("ACTUATOR_CMD"), sent * 2)

    def test_the_final_tick_is_answered_and_shutdown_ends_it(self):
        self.p._on_message("SENSOR_ATTITUDE", attitude(0, 0))
        self.p._on_message("TICK", tick(3, {"SENSOR_ATTITUDE": 0}, final=1))  # final: acted on whatever its period
        self.assertEqual(self.component.events[-1], ("tick", 3))
        self.assertTrue(self.p.finished)
        self.p._on_message("TICK", tick(4, {}, final=2))
        self.assertTrue(self.p.shutdown)

    def test_the_header_is_read_from_any_message(self):
        self.assertEqual(peek_header(attitude(5, 9)), (9_000_000, 9, 5, RUN_ID))
        self.assertIsNone(peek_header(b"\x00" * 39))


class RunEnvironment(unittest.TestCase):
    ENV = {"AEROCOSIM_LCM_URL": "udpm://239.255.76.67:7667?ttl=0", "AEROCOSIM_RUN_ID": "17", "AEROCOSIM_MODE":
           "lockstep", "AEROCOSIM_PLANT_HZ": "1000", "AEROCOSIM_CONTROLLER_HZ": "500", "AEROCOSIM_DELAY_TICKS": "1",
           "AEROCOSIM_N_TICKS": "3000", "AEROCOSIM_SCENARIO_HASH": "-5", "AEROCOSIM_SCENARIO_LABEL": "rc_hover"}

    def test_it_reads_what_aerocosim_run_sets(self):
        e = run_environment(self.ENV)
        self.assertEqual((e["run_id"], e["lockstep"], e["period_ticks"], e["scenario_hash"]), (17, True, 2, -5))

    def test_in_a_stages_place_it_keeps_the_stages_schedule(self):
        split = dict(self.ENV, AEROCOSIM_STAGE="outer", AEROCOSIM_STAGE_HZ="10", AEROCOSIM_STAGE_FIRST_TICK="1")
        outer = run_environment(dict(split, AEROCOSIM_COMPONENT="outer"))
        self.assertEqual((outer["component"], outer["period_ticks"], outer["offset_ticks"]), ("outer", 100, 1))
        law = run_environment(dict(split, AEROCOSIM_COMPONENT="controller"))
        self.assertEqual((law["component"], law["period_ticks"], law["offset_ticks"], law["stage_hz"]),
                         ("controller", 2, 0, 10.0))
        single = run_environment(self.ENV)
        self.assertEqual((single["component"], single["stage"], single["offset_ticks"]), ("controller", "", 0))

    def test_a_missing_or_bad_variable_is_named(self):
        for key, value, said in (("AEROCOSIM_RUN_ID", "", "AEROCOSIM_RUN_ID is not set"),
                                 ("AEROCOSIM_PLANT_HZ", "fast", "AEROCOSIM_PLANT_HZ=fast is not a number"),
                                 ("AEROCOSIM_CONTROLLER_HZ", "0", "must be positive"),
                                 ("AEROCOSIM_MODE", "batch", "neither lockstep nor realtime")):
            with self.assertRaises(RunEnvironmentError) as e:
                run_environment(dict(self.ENV, **{key: value}))
            self.assertIn(said, str(e.exception))


if __name__ == "__main__":
    unittest.main()
