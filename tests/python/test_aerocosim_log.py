"""The Python log reader against the C++ tools on a real run made here.

Run by ctest (tests/CMakeLists.txt) as `python3 -m unittest` with PYTHONPATH=<build>/python and
AEROCOSIM_BIN (the aerocosim executable) and AEROCOSIM_SOURCE_DIR in the environment.
"""

import csv
import json
import math
import os
import shutil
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


if __name__ == "__main__":
    unittest.main()
