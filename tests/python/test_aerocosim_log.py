"""The Python log reader against the C++ tools on a real run made here.

Run by ctest (tests/CMakeLists.txt) as `python3 -m unittest` with PYTHONPATH=<build>/python and
AEROCOSIM_BIN (the aerocosim executable) and AEROCOSIM_SOURCE_DIR in the environment.
"""

import csv
import json
import math
import os
import shutil
import struct
import subprocess
import sys
import tempfile
import unittest
import warnings

import aerocosim_log as al

try:
    import numpy as np
except ImportError:
    np = None
try:
    import pandas as pd
except ImportError:
    pd = None

AEROCOSIM = os.environ["AEROCOSIM_BIN"]
SOURCE_DIR = os.environ["AEROCOSIM_SOURCE_DIR"]


def aerocosim(*args):
    return subprocess.run([AEROCOSIM, *args], check=True, capture_output=True, text=True).stdout


def without_unit(name):
    return name.split("[")[0].strip()


class ReaderOnARealRun(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.work = tempfile.mkdtemp(prefix="aerocosim-pylog-")
        cls.run_dir = os.path.join(cls.work, "ec")
        aerocosim("run", "ec_tracking", "--inprocess", "--no-progress", "--set", "duration_s=1", "--out", cls.run_dir)
        cls.csv_path = os.path.join(cls.work, "ec.csv")
        aerocosim("export", cls.run_dir, "--out", cls.csv_path)
        with open(cls.csv_path, newline="") as f:
            cls.csv_rows = list(csv.DictReader(f))
        cls.info = json.loads(aerocosim("info", cls.run_dir, "--json"))

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.work, ignore_errors=True)

    def csv_column(self, name):
        """The export's column for a RUN_META name like "x_m[m]", with or without its unit."""
        header = list(self.csv_rows[0].keys())
        for h in header:
            if without_unit(h) == without_unit(name):
                return [float(r[h]) for r in self.csv_rows]
        self.fail("no column %s in the export's header %s" % (name, header))

    def test_every_channel_and_type_as_info_counts_them(self):
        counts, types = {}, {}
        for channel, _, msg in al.read_log(self.run_dir):
            counts[channel] = counts.get(channel, 0) + 1
            types[channel] = type(msg).__name__
        self.assertEqual(counts, {c["name"]: c["messages"] for c in self.info["channels"]})
        for c in self.info["channels"]:
            self.assertEqual(types[c["name"]], c["type"].split(".")[-1], c["name"])

    def test_channel_pattern_selects_whole_names(self):
        seen = {m.channel for m in al.read_log(self.run_dir, channels="PLANT_STATE|ACTUATOR_CMD")}
        self.assertEqual(seen, {"PLANT_STATE", "ACTUATOR_CMD"})
        self.assertEqual({m.channel for m in al.read_log(self.run_dir, channels="PLANT")}, set())

    def test_run_meta(self):
        meta = al.run_meta(self.run_dir)
        self.assertEqual(meta.vehicle, "pvtol_arm")
        self.assertEqual(meta.case_name, "EC")
        self.assertEqual(meta.seed, self.info["seed"])
        self.assertEqual(meta.nq, 5)

    def test_decoded_states_equal_the_export(self):
        meta = al.run_meta(self.run_dir)
        states = [m.message for m in al.read_log(self.run_dir, channels="PLANT_STATE")]
        self.assertEqual(len(states), len(self.csv_rows))
        self.assertEqual(len(states), meta.n_ticks + 1)
        for i, name in enumerate(meta.q_names):
            self.assertEqual([s.q[i] for s in states], self.csv_column(name), name)
        for i, name in enumerate(meta.v_names):
            self.assertEqual([s.v[i] for s in states], self.csv_column(name), name)
        for i, name in enumerate(meta.input_names):
            self.assertEqual([s.u_applied[i] for s in states], self.csv_column(name), name)
        self.assertEqual([s.energy for s in states], self.csv_column("energy"))

    @unittest.skipIf(np is None, "no numpy (Debian python3-numpy)")
    def test_arrays_equal_the_export(self):
        meta = al.run_meta(self.run_dir)
        state = al.arrays(self.run_dir, "PLANT_STATE")
        self.assertEqual(state["q"].shape, (meta.n_ticks + 1, meta.nq))
        t_name = next(iter(self.csv_rows[0]))
        self.assertTrue(t_name.startswith("t"), t_name)
        np.testing.assert_array_equal(state["t_s"], self.csv_column(t_name))
        np.testing.assert_array_equal(state["tick"], np.arange(meta.n_ticks + 1))
        for i, name in enumerate(meta.q_names):
            np.testing.assert_array_equal(state["q"][:, i], self.csv_column(name))
        np.testing.assert_array_equal(state["energy"], self.csv_column("energy"))
        cmd = al.arrays(self.run_dir, "ACTUATOR_CMD")
        self.assertEqual(cmd["u"].shape[1], meta.nu)
        self.assertTrue(np.all(np.diff(cmd["t_s"]) > 0))
        self.assertTrue(np.all(np.isfinite(cmd["u"])))

    @unittest.skipIf(pd is None, "no pandas (Debian python3-pandas)")
    def test_dataframe_columns_carry_the_runs_names_and_equal_the_export(self):
        meta = al.run_meta(self.run_dir)
        frame = al.to_dataframe(self.run_dir, "PLANT_STATE")
        self.assertEqual(frame.index.name, "t_s")
        self.assertEqual(len(frame), meta.n_ticks + 1)
        self.assertEqual((frame.attrs["vehicle"], frame.attrs["case"]), ("pvtol_arm", "EC"))
        t_name = next(iter(self.csv_rows[0]))
        np.testing.assert_array_equal(frame.index.to_numpy(), self.csv_column(t_name))
        # Each q, v and extra entry is a column named as RUN_META names it, with its unit aside;
        # q is also in the export under that name.
        state = al.arrays(self.run_dir, "PLANT_STATE")
        for field, names in (("q", meta.q_names), ("v", meta.v_names), ("extra", meta.extra_names)):
            for i, full in enumerate(names):
                name, unit = without_unit(full), full[full.index("[") + 1:-1] if "[" in full else ""
                self.assertIn(name, frame.columns)
                self.assertEqual(frame.attrs["units"][name], unit, name)
                np.testing.assert_array_equal(frame[name].to_numpy(), state[field][:, i], err_msg=name)
                if field == "q":
                    np.testing.assert_array_equal(frame[name].to_numpy(), self.csv_column(full), err_msg=name)
        # The per-input arrays carry the field: u_applied.u_t [N], work.u_t [J].
        for i, full in enumerate(meta.input_names):
            name = without_unit(full)
            np.testing.assert_array_equal(frame["u_applied." + name].to_numpy(), state["u_applied"][:, i])
            self.assertEqual(frame.attrs["units"]["work." + name], "J")
        np.testing.assert_array_equal(frame["energy"].to_numpy(), self.csv_column("energy"))
        cmd = al.to_dataframe(self.run_dir, "ACTUATOR_CMD")
        self.assertEqual([c for c in cmd.columns if c not in ("tick", "seq", "run_id", "timestamp_us", "nu")],
                         [without_unit(n) for n in meta.input_names])
        # A channel RUN_META does not name: entries by index.
        position = al.to_dataframe(self.run_dir, "SENSOR_POSITION")
        self.assertTrue(any(c.endswith("[0]") for c in position.columns), list(position.columns))

    @unittest.skipIf(np is None, "no numpy (Debian python3-numpy)")
    def test_arrays_in_one_numpy_call_equal_one_message_at_a_time(self):
        # arrays() reads a channel of one fixed layout with numpy.frombuffer (layouts.py); the
        # same channel decoded message by message (read_log) gives the same keys, dtypes, values.
        from aerocosim_log import layouts
        one_call = 0
        for channel in self.info["channels"]:
            name = channel["name"]
            messages = [m.message for m in al.read_log(self.run_dir, channels=name)]
            if isinstance(messages[0], bytes):
                continue
            fixed = layouts.fixed_layout(type(messages[0]).__name__, messages[0]) is not None
            one_call += fixed
            got = al.arrays(self.run_dir, name)
            self.assertEqual(got["t_s"].tolist(), [m.header.sim_time_ns / 1e9 for m in messages], name)
            for field in messages[0].__slots__:
                if field == "header":
                    continue
                want = [getattr(m, field) for m in messages]
                if isinstance(got[field], list):
                    self.assertFalse(fixed, "%s.%s: a list from a fixed layout" % (name, field))
                    self.assertEqual(got[field], want, name + "." + field)
                    continue
                self.assertEqual(got[field].shape[0], len(messages), name + "." + field)
                want = np.asarray(want).reshape(got[field].shape)
                self.assertEqual(got[field].dtype, want.dtype if want.size else np.float64, name + "." + field)
                np.testing.assert_array_equal(got[field], want, err_msg=name + "." + field)
        self.assertGreaterEqual(one_call, 6, "PLANT_STATE, ACTUATOR_CMD, REFERENCE, TICK, the sensors")
        # Strings have no fixed layout: run_meta_t (and event_t, health_t) are decoded one by one.
        self.assertIsNone(layouts.fixed_layout("run_meta_t", al.run_meta(self.run_dir)))
        self.assertIsNotNone(layouts.fixed_layout("plant_state_t",
                                                  next(al.read_log(self.run_dir, channels="PLANT_STATE")).message))

    @unittest.skipIf(np is None, "no numpy (Debian python3-numpy)")
    def test_arrays_of_an_empty_channel_is_an_error(self):
        with self.assertRaisesRegex(ValueError, "no message on channel NO_SUCH"):
            al.arrays(self.run_dir, "NO_SUCH")

    def all_events(self):
        return list(al.read_events(al.log_path(self.run_dir)))

    def test_truncated_last_event_is_left_out_with_a_warning(self):
        events = self.all_events()
        last = events[-1]
        cut = os.path.join(self.work, "cut.lcm")
        with open(al.log_path(self.run_dir), "rb") as f:
            blob = f.read()
        for keep in (last.offset + 3, last.offset + 20, last.offset + 28 + len(last.channel) + 5):
            with open(cut, "wb") as f:
                f.write(blob[:keep])
            with warnings.catch_warnings(record=True) as caught:
                warnings.simplefilter("always")
                got = list(al.read_log(cut))
            self.assertEqual(len(got), len(events) - 1, keep)
            self.assertEqual(len(caught), 1)
            self.assertIs(caught[0].category, al.TruncatedLogWarning)
            self.assertIn("byte offset %d" % last.offset, str(caught[0].message))
            with self.assertRaisesRegex(al.LogFormatError, "byte offset %d" % last.offset):
                list(al.read_log(cut, strict=True))
        # Each reader's warning points at the line that called it, not into the reader.
        for read in (lambda: list(al.read_log(cut)), lambda: list(al.read_events(cut)),
                     lambda: list(al.RunSelection(cut)), lambda: al.arrays(cut, "PLANT_STATE") if np else None):
            with warnings.catch_warnings(record=True) as caught:
                warnings.simplefilter("always")
                read()
            for w in caught:
                self.assertEqual(os.path.basename(w.filename), os.path.basename(__file__), w)

    def test_garbage_between_events_is_skipped_naming_its_offset(self):
        events = self.all_events()
        middle = events[len(events) // 2]
        with open(al.log_path(self.run_dir), "rb") as f:
            blob = f.read()
        junk = b"not an event \xed\xa1\xda" * 3
        bad = os.path.join(self.work, "garbage.lcm")
        with open(bad, "wb") as f:
            f.write(blob[:middle.offset] + junk + blob[middle.offset:])
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            got = list(al.read_events(bad))
        self.assertEqual([(e.channel, e.data) for e in got], [(e.channel, e.data) for e in events])
        self.assertEqual([w.category for w in caught], [al.GarbageSkippedWarning])
        self.assertIn("byte offset %d" % middle.offset, str(caught[0].message))
        self.assertIn("next sync word at %d" % (middle.offset + len(junk)), str(caught[0].message))
        with self.assertRaisesRegex(al.LogFormatError, "byte offset %d" % middle.offset):
            list(al.read_events(bad, strict=True))

    def test_a_file_that_is_no_log(self):
        text = os.path.join(self.work, "notes.txt")
        with open(text, "w") as f:
            f.write("hello\n")
        with self.assertRaisesRegex(al.LogFormatError, "no LCM sync word 0xEDA1DA01 at byte offset 0"):
            list(al.read_log(text, strict=True))
        with self.assertRaisesRegex(FileNotFoundError, "no such log"):
            list(al.read_log(os.path.join(self.work, "missing")))

    def test_example_script_runs(self):
        out = subprocess.run([sys.executable, os.path.join(SOURCE_DIR, "examples", "python", "plot_run.py"), self.run_dir,
                              "--out", os.path.join(self.work, "plot.png")],
                             check=True, capture_output=True, text=True).stdout
        self.assertIn("EC", out)
        self.assertIn("PLANT_STATE", out)


def write_log(path, events):
    """Writes `events` (Event or (channel, data, timestamp_us)) as an LCM log, numbered from 0."""
    with open(path, "wb") as f:
        for n, e in enumerate(events):
            channel = e.channel.encode("utf-8")
            f.write(struct.pack(">IqqII", 0xEDA1DA01, n, e.timestamp_us, len(channel), len(e.data)) + channel + e.data)


def rows(messages):
    """Decoded messages as comparable tuples (the generated types have no __eq__)."""
    return [(m.channel, m.timestamp_us, m.message.encode()) for m in messages]


def caught_warnings(fn):
    """fn()'s result and the warnings it gave."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        result = fn()
    return result, caught


class ReaderOnALogOfSeveralRuns(unittest.TestCase):
    """Two real runs a and b, and logs that hold both (a+b, interleaved), a twice over (every
    event duplicated), two launches sharing a run id: the reader takes one run, exactly."""

    @classmethod
    def setUpClass(cls):
        cls.work = tempfile.mkdtemp(prefix="aerocosim-pylog-runs-")
        cls.dirs = {}
        for name, seed in (("a", 1), ("b", 2)):
            cls.dirs[name] = os.path.join(cls.work, name)
            aerocosim("run", "rc_tracking", "--inprocess", "--no-progress", "--seed", str(seed), "--set", "duration_s=0.3",
                      "--out", cls.dirs[name])
        cls.events_a = list(al.read_events(al.log_path(cls.dirs["a"]), strict=True))
        cls.events_b = list(al.read_events(al.log_path(cls.dirs["b"]), strict=True))
        cls.id_a, = al.run_ids(cls.dirs["a"])
        cls.id_b, = al.run_ids(cls.dirs["b"])
        cls.concatenated = os.path.join(cls.work, "a+b.lcm")
        with open(cls.concatenated, "wb") as f:
            for name in ("a", "b"):
                with open(al.log_path(cls.dirs[name]), "rb") as part:
                    f.write(part.read())
        cls.interleaved = os.path.join(cls.work, "a_b_interleaved.lcm")
        interleaved = []
        for i in range(max(len(cls.events_a), len(cls.events_b))):
            interleaved += cls.events_a[i:i + 1] + cls.events_b[i:i + 1]
        write_log(cls.interleaved, interleaved)
        cls.doubled = os.path.join(cls.work, "a_doubled.lcm")
        write_log(cls.doubled, [e for e in cls.events_a for _ in (0, 1)])

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.work, ignore_errors=True)

    def log_of(self, name, events):
        path = os.path.join(self.work, name)
        write_log(path, events)
        return path

    def channel_counts(self, events):
        counts = {}
        for e in events:
            counts[e.channel] = counts.get(e.channel, 0) + 1
        return counts

    def test_run_ids(self):
        self.assertNotEqual(self.id_a, self.id_b)
        self.assertEqual(self.events_a[0].channel, "RUN_META")
        self.assertEqual(al.run_ids(self.concatenated), [self.id_a, self.id_b])
        self.assertEqual(al.run_ids(self.interleaved), [self.id_a, self.id_b])
        self.assertEqual(al.run_ids(self.doubled), [self.id_a])
        self.assertEqual(al.run_ids(self.log_of("b+a.lcm", self.events_b + self.events_a)), [self.id_b, self.id_a])
        self.assertEqual(al.run_ids(self.log_of("no_meta.lcm", self.events_a[1:])), [])

    def test_each_run_of_a_log_of_two_equals_its_own_log(self):
        alone = {"a": rows(al.read_log(self.dirs["a"])), "b": rows(al.read_log(self.dirs["b"]))}
        for path in (self.concatenated, self.interleaved):
            for name, run_id, other, n_other in (("a", None, self.id_b, len(self.events_b)),
                                                 ("b", self.id_b, self.id_a, len(self.events_a))):
                got, caught = caught_warnings(lambda: rows(al.read_log(path, run_id=run_id)))
                self.assertEqual(got, alone[name], (path, name))
                self.assertEqual([w.category for w in caught], [al.OtherRunsSkippedWarning], (path, name))
                taken = self.id_a if run_id is None else run_id
                self.assertEqual(str(caught[0].message), "%s holds runs [%d, %d]: took run %d; skipped %d events of run %d" % (
                    path, self.id_a, self.id_b, taken, n_other, other))

    def test_plant_states_of_run_a_equal_the_single_log(self):
        single = [m.message for m in al.read_log(self.dirs["a"], channels="PLANT_STATE")]
        for path in (self.concatenated, self.interleaved, self.doubled):
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", al.OtherRunsSkippedWarning)
                states = [m.message for m in al.read_log(path, channels="PLANT_STATE")]
            ticks = [s.header.tick for s in states]
            self.assertEqual(len(states), len(single), path)
            self.assertEqual(ticks, [s.header.tick for s in single], path)
            self.assertEqual(len(set(ticks)), len(ticks), path)
            self.assertEqual({s.header.run_id for s in states}, {self.id_a}, path)
            self.assertEqual([s.encode() for s in states], [s.encode() for s in single], path)

    def test_run_selection_counts_what_it_left_out(self):
        selection = al.RunSelection(self.interleaved, run_id=self.id_b, channels="PLANT_STATE|TICK")
        self.assertEqual((selection.run_id, selection.run_ids), (self.id_b, [self.id_a, self.id_b]))
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", al.OtherRunsSkippedWarning)
            got = list(selection)
        counts_a, counts_b = self.channel_counts(self.events_a), self.channel_counts(self.events_b)
        self.assertEqual(len(got), counts_b["PLANT_STATE"] + counts_b["TICK"])
        self.assertEqual(selection.skipped.other_runs, {self.id_a: counts_a["PLANT_STATE"] + counts_a["TICK"]})
        self.assertEqual((selection.skipped.duplicates, selection.skipped.unreadable), ({}, 0))

    def test_every_event_twice_yields_each_once_and_names_the_duplicates(self):
        selection = al.RunSelection(self.doubled)
        got, caught = caught_warnings(lambda: rows(selection))
        self.assertEqual(got, rows(al.read_log(self.dirs["a"])))
        counts = self.channel_counts(self.events_a)
        self.assertEqual(selection.skipped.duplicates, counts)
        self.assertEqual((selection.skipped.other_runs, selection.skipped.unreadable), ({}, 0))
        self.assertEqual([w.category for w in caught], [al.OtherRunsSkippedWarning])
        text = str(caught[0].message)
        self.assertIn("holds runs [%d]: took run %d; skipped %d duplicates (" % (self.id_a, self.id_a,
                                                                                  len(self.events_a)), text)
        self.assertIn("PLANT_STATE: %d" % counts["PLANT_STATE"], text)
        states, caught = caught_warnings(lambda: [m.message for m in al.read_log(self.doubled, channels="PLANT_STATE")])
        self.assertEqual([s.header.tick for s in states], list(range(len(states))))
        self.assertIn("(PLANT_STATE: %d)" % counts["PLANT_STATE"], str(caught[0].message))
        with self.assertRaisesRegex(al.LogFormatError, "byte offset %d on RUN_META has seq 0.*a duplicate" %
                                    (28 + 8 + len(self.events_a[0].data))):
            list(al.read_log(self.doubled, strict=True))

    def test_strict_takes_one_run_of_several(self):
        got, caught = caught_warnings(lambda: rows(al.read_log(self.concatenated, strict=True, run_id=self.id_b)))
        self.assertEqual(got, rows(al.read_log(self.dirs["b"])))
        self.assertEqual([w.category for w in caught], [al.OtherRunsSkippedWarning])

    def test_events_too_short_for_a_header(self):
        short = al.Event(0, 0, self.events_a[5].timestamp_us, "PLANT_STATE", self.events_a[5].data[:30])
        path = self.log_of("short.lcm", self.events_a[:5] + [short] + self.events_a[5:])
        selection = al.RunSelection(path)
        got, caught = caught_warnings(lambda: rows(selection))
        self.assertEqual(got, rows(al.read_log(self.dirs["a"])))
        self.assertEqual(selection.skipped.unreadable, 1)
        self.assertTrue(str(caught[0].message).endswith("skipped 1 unreadable"), caught[0].message)
        with self.assertRaisesRegex(al.LogFormatError, "on PLANT_STATE has 30 bytes, too few"):
            list(al.read_log(path, strict=True))

    def test_events_before_the_first_run_meta_are_the_run_s(self):
        path = self.log_of("meta_late.lcm", self.events_a[1:10] + self.events_b[1:4] + self.events_a[:1] + self.events_a[10:])
        got, caught = caught_warnings(lambda: rows(al.read_log(path)))
        self.assertEqual(sorted(got), sorted(rows(al.read_log(self.dirs["a"]))))
        self.assertEqual(got[:9], rows(al.read_log(self.dirs["a"]))[1:10])
        self.assertIn("skipped 3 events of run %d" % self.id_b, str(caught[0].message))

    def test_run_meta_and_arrays_of_each_run(self):
        self.assertEqual(al.run_meta(self.concatenated).seed, 1)
        self.assertEqual(al.run_meta(self.concatenated, run_id=self.id_b).seed, 2)
        self.assertEqual(al.run_meta(self.interleaved, run_id=self.id_b).header.run_id, self.id_b)
        if np is None:
            return
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", al.OtherRunsSkippedWarning)
            state = al.arrays(self.interleaved, "PLANT_STATE", run_id=self.id_b)
        alone = al.arrays(self.dirs["b"], "PLANT_STATE")
        np.testing.assert_array_equal(state["tick"], alone["tick"])
        np.testing.assert_array_equal(state["q"], alone["q"])
        self.assertTrue(np.all(state["run_id"] == self.id_b))

    def test_a_run_id_the_log_does_not_hold(self):
        unknown = self.id_a ^ self.id_b or 1
        ids = r"\[%d, %d\]" % (self.id_a, self.id_b)
        with self.assertRaisesRegex(al.LogFormatError, r"no run %d in this log; it holds runs %s" % (unknown, ids)):
            list(al.read_log(self.concatenated, run_id=unknown))
        with self.assertRaisesRegex(al.LogFormatError, ids):
            al.run_meta(self.concatenated, run_id=unknown)
        with self.assertRaisesRegex(al.LogFormatError, ids):
            al.RunSelection(self.interleaved, run_id=unknown)

    def test_a_log_without_run_meta(self):
        path = self.log_of("no_meta.lcm", self.events_a[1:])
        for read in (lambda: list(al.read_log(path)), lambda: al.run_meta(path)):
            with self.assertRaisesRegex(al.LogFormatError, "no RUN_META message"):
                read()

    def test_two_launches_sharing_a_run_id(self):
        meta = self.events_a[0]
        data = bytearray(meta.data)
        data[200] = ord("#") if data[200] != ord("#") else ord("%")
        altered = al.Event(0, 0, meta.timestamp_us, meta.channel, bytes(data))
        relaunched = al.run_meta(self.log_of("altered.lcm", [altered]))
        self.assertEqual(relaunched.header.run_id, self.id_a)
        self.assertNotEqual(relaunched.scenario_yaml, al.run_meta(self.dirs["a"]).scenario_yaml)
        path = self.log_of("two_launches.lcm", self.events_a + [altered] + self.events_a[1:])
        self.assertEqual(al.run_ids(path), [self.id_a])
        clash = "two launches share run id %d in this log; cannot tell them apart" % self.id_a
        reads = [lambda: list(al.read_log(path)), lambda: al.run_meta(path)]
        if np is not None:
            reads.append(lambda: al.arrays(path, "TICK"))
        for read in reads:
            with self.assertRaisesRegex(al.LogFormatError, clash):
                read()
        # Two launches of other ids beside it do not matter when the run taken is another one.
        path = self.log_of("two_launches_and_b.lcm", self.events_b + self.events_a + [altered])
        got, _ = caught_warnings(lambda: rows(al.read_log(path)))
        self.assertEqual(got, rows(al.read_log(self.dirs["b"])))
        with self.assertRaisesRegex(al.LogFormatError, clash):
            list(al.read_log(path, run_id=self.id_a))


if __name__ == "__main__":
    unittest.main()
