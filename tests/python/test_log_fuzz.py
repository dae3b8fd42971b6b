"""The Python log reader on 10,000 damaged copies of two real logs (a PVTOL and an omni run).

The damages are those of the C++ readers' fuzz test (tests/integration/log_mutations.h), made
here again: random bytes, event lengths of 0x7fffffff, negative, zero or past the end, a cut in
every field of an event, a false sync word, bytes inserted or deleted, an event written twice,
and a changed byte in a message's body. For each copy: no exception but LogFormatError (strict)
or the documented ValueError, every byte of the file either in an event or in a warning's
account, and a body change read as it is, with no warning about the file.

Run by ctest as `python3 -m unittest test_log_fuzz` with PYTHONPATH=<build>/python, AEROCOSIM_BIN
and AEROCOSIM_SOURCE_DIR in the environment; AEROCOSIM_FUZZ_COPIES changes the number of copies.
"""

import os
import random
import shutil
import struct
import subprocess
import tempfile
import unittest
import warnings

import aerocosim_log as al
from aerocosim_log import log_file

try:
    import numpy as np
except ImportError:
    np = None

AEROCOSIM = os.environ["AEROCOSIM_BIN"]
COPIES = int(os.environ.get("AEROCOSIM_FUZZ_COPIES", "10000"))
HEADER = 28
SYNC = struct.pack(">I", 0xEDA1DA01)
COMPARED = ("PLANT_STATE", "ACTUATOR_CMD", "REFERENCE")


class Mutations:
    """Damaged copies of `original`, deterministic in `seed`."""

    def __init__(self, original, seed):
        self.original = original
        self.random = random.Random(seed)
        self.events = []  # (offset, channel_len, data_len, channel)
        at = 0
        while at + HEADER <= len(original):
            channel_len, data_len = struct.unpack_from(">II", original, at + 20)
            end = at + HEADER + channel_len + data_len
            if end > len(original):
                break
            self.events.append((at, channel_len, data_len, original[at + HEADER:at + HEADER + channel_len].decode()))
            at = end

    def next(self):
        """(what, bytes, bodies_only)."""
        b = bytearray(self.original)
        if self.random.randrange(4) == 0:
            return self.change_body(b), bytes(b), True
        what = "".join(self.damage(b) for _ in range(1 + self.random.randrange(3)))
        return what, bytes(b), False

    def change_body(self, b):
        r = self.random
        while True:
            offset, channel_len, data_len, channel = r.choice(self.events)
            if (channel in COMPARED or channel.startswith("SENSOR_")) and data_len > 40:
                at = offset + HEADER + channel_len + 40 + r.randrange(data_len - 40)
                b[at] ^= 1 + r.randrange(255)
                return "body byte %d of %s; " % (at, channel)

    def damage(self, b):
        r = self.random
        if len(b) < 2 * HEADER:
            return ""
        offset, channel_len, data_len, _ = r.choice(self.events)
        kind = r.randrange(7)
        if kind == 0:
            k = 1 + r.randrange(16)
            for _ in range(k):
                b[r.randrange(len(b))] = r.randrange(256)
            return "%d random bytes; " % k
        if kind == 1:
            field = offset + (20 if r.randrange(2) == 0 else 24)
            if field + 4 > len(b):
                return ""
            rest = len(b) - min(len(b), offset + HEADER)
            v = r.choice([0x7fffffff, 0x80000000, 0xffffffff, 0, 1, rest + 1, rest, r.randrange(1 << 31)])
            b[field:field + 4] = struct.pack(">I", v & 0xffffffff)
            return "length at %d = 0x%x; " % (field, v)
        if kind == 2:
            bounds = [0, 4, 12, 20, 24, 28, 28 + channel_len, 28 + channel_len + data_len]
            f = r.randrange(7)
            at = offset + bounds[f] + r.randrange(max(1, bounds[f + 1] - bounds[f]))
            if at < len(b):
                del b[at:]
            return "cut at %d; " % at
        if kind == 3:
            if data_len < 8:
                return ""
            at = offset + HEADER + channel_len + r.randrange(data_len - 4)
            if at + 4 > len(b):
                return ""
            b[at:at + 4] = SYNC
            if r.randrange(2) == 0 and at + HEADER <= len(b):
                b[at + 20:at + 28] = struct.pack(">II", 1 + r.randrange(63), r.randrange(400))
            return "false sync word at %d; " % at
        if kind == 4:
            at = offset if r.randrange(2) == 0 else r.randrange(len(b))
            garbage = bytes(r.randrange(256) for _ in range(1 + r.randrange(64)))
            b[at:at] = garbage
            return "%d bytes inserted at %d; " % (len(garbage), at)
        if kind == 5:
            at = r.randrange(len(b))
            n = min(len(b) - at, 1 + r.randrange(200))
            del b[at:at + n]
            return "%d bytes deleted at %d; " % (n, at)
        to = r.choice(self.events)[0]
        end = offset + HEADER + channel_len + data_len
        if end > len(b) or to > len(b):
            return ""
        b[to:to] = self.original[offset:end]
        return "event at %d copied to %d; " % (offset, to)


def accounted(path, blob):
    """Reads the copy with spans() and returns (events, problems): each gap between the events
    (and before the first, after the last) must have been named by a warning."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        events = [(offset, end) for offset, _, _, _, _, end in log_file.spans(path, blob, strict=False)]
    said = [str(w.message) for w in caught
            if issubclass(w.category, (log_file.GarbageSkippedWarning, log_file.TruncatedLogWarning))]
    problems = []
    at = 0
    for offset, end in events + [(len(blob), len(blob))]:
        if offset < at:
            problems.append("events overlap at %d" % offset)
        elif offset > at and not any("offset %d " % at in s for s in said):
            problems.append("bytes %d..%d skipped without a warning naming offset %d (warnings: %s)" % (
                at, offset, at, said))
        at = max(at, end)
    if at > len(blob):
        problems.append("an event past the end of the file")
    return events, said, problems


class PythonReaderOnDamagedCopies(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.work = tempfile.mkdtemp(prefix="aerocosim-pyfuzz-")
        cls.runs = []
        for name, seconds in (("rc_tracking", "0.1"), ("omni_pjd2", "0.05")):
            out = os.path.join(cls.work, name)
            subprocess.run([AEROCOSIM, "run", name, "--inprocess", "--no-progress", "--set", "duration_s=" + seconds,
                            "--out", out], check=True, capture_output=True)
            with open(os.path.join(out, "log.lcm"), "rb") as f:
                cls.runs.append(f.read())

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.work, ignore_errors=True)

    def test_every_reader_reads_or_says_what_it_skipped(self):
        mutations = [Mutations(original, 20261224 + i) for i, original in enumerate(self.runs)]
        path = os.path.join(self.work, "copy.lcm")
        counts = {"read": 0, "refused": 0}
        for k in range(COPIES):
            i = k % len(mutations)
            what, blob, bodies_only = mutations[i].next()
            with open(path, "wb") as f:
                f.write(blob)
            context = "copy %d of run %d: %s (kept as %s)" % (k, i, what, path)
            events, said, problems = accounted(path, blob)
            self.assertEqual(problems, [], context)
            if bodies_only:
                self.assertEqual(said, [], context)
                self.assertEqual(len(events), len(mutations[i].events), context)
            # Strict reading: the damage raises LogFormatError, a whole file reads.
            try:
                n = sum(1 for _ in al.read_events(path, strict=True))
                self.assertEqual(n, len(events), context)
                self.assertEqual(said, [], context)
            except al.LogFormatError as e:
                self.assertIn(path, str(e), context)
                # Refused for what the lenient reading warned of, or a damaged channel name.
                self.assertTrue(said or "not UTF-8" in str(e), context + ": strict reading refused a whole file: %s" % e)
            # The run readers: messages decoded, and arrays; only the documented errors.
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                try:
                    messages = list(al.read_log(path))
                    self.assertTrue(messages, context)
                    counts["read"] += 1
                except al.LogFormatError as e:
                    self.assertIn(path, str(e), context)
                    counts["refused"] += 1
                if np is not None:
                    for channel in ("PLANT_STATE", "RUN_META"):
                        try:
                            table = al.arrays(path, channel)
                            self.assertEqual(len(table["tick"]), len(table["timestamp_us"]), context)
                        except ValueError as e:  # LogFormatError is one
                            self.assertIn(path, str(e), context)
        # The damages are neither all fatal nor all harmless.
        self.assertGreater(counts["read"], COPIES // 10, counts)
        self.assertGreater(counts["refused"], 0, counts)


if __name__ == "__main__":
    unittest.main()
