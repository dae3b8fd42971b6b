"""Decoded messages of one run of a log: read_log(), run_meta(), run_ids() and RunSelection.

A log may hold more than one run (two logs concatenated, events of two runs interleaved, every
event written twice). Every aerocosim message starts with its 8-byte type fingerprint and a
header_t {int64 sim_time_ns, tick, seq, run_id} (big-endian), seq counting the publisher's
messages on the channel from 0, run_id unique per launch; each run's log starts with a
RUN_META message. The reader takes one run by its id and leaves out everything else.
"""

import collections
import operator
import os
import re
import struct
import warnings

from . import log_file
from . import message_types

#: One decoded message: its channel, the log's timestamp [us, the sim time] and the message
#: (an instance of a generated aerocosim type, or the raw bytes of a message of another type).
Message = collections.namedtuple("Message", "channel timestamp_us message")

RUN_META_CHANNEL = "RUN_META"
_RUN_META_BYTES = RUN_META_CHANNEL.encode("ascii")
_RUN_META_LENGTH = len(_RUN_META_BYTES)
# header_t after the 8-byte fingerprint: sim_time_ns, tick, seq, run_id.
_FINGERPRINT_BYTES = 8
_HEADER_T = struct.Struct(">qqqq")
_HEADER_END = _FINGERPRINT_BYTES + _HEADER_T.size  # 40: a message shorter than this has no header
_RUN_ID_AT = _FINGERPRINT_BYTES + 3 * 8


class OtherRunsSkippedWarning(UserWarning):
    """Events of the log were left out of the run read: events of other runs, duplicates
    (a seq not above the last one taken on its channel) or events too short for a header."""


def log_path(run_dir_or_log_path):
    """DIR/log.lcm for a run directory, the path itself for a log file."""
    path = os.fspath(run_dir_or_log_path)
    if os.path.isdir(path):
        path = os.path.join(path, "log.lcm")
    if not os.path.isfile(path):
        raise FileNotFoundError("%s: no such log (give a run directory holding log.lcm, or a .lcm file)" % path)
    return path


class _RunMetas:
    """The runs of a log as its RUN_META events show them: `ids` (each RUN_META's run_id,
    distinct, in order of first appearance), `first` {run_id: byte offset of its first
    RUN_META}, `clash` {run_id: (offset, offset) of a later RUN_META of that run whose bytes
    differ from the first one's}."""

    def __init__(self):
        self.ids, self.first, self.clash, self._first_bytes = [], {}, {}, {}

    def see(self, blob, offset, channel_start, data_start, end):
        """Takes the event at `offset` into account if it is a RUN_META with a header."""
        if (data_start - channel_start != len(_RUN_META_BYTES) or end - data_start < _HEADER_END
                or blob[channel_start:data_start] != _RUN_META_BYTES):
            return
        (run_id,) = struct.unpack_from(">q", blob, data_start + _RUN_ID_AT)
        data = blob[data_start:end]
        if run_id not in self.first:
            self.ids.append(run_id)
            self.first[run_id] = offset
            self._first_bytes[run_id] = data
        elif data != self._first_bytes[run_id] and run_id not in self.clash:
            self.clash[run_id] = (self.first[run_id], offset)


def _scan_runs(path, strict):
    """The runs of the log at `path` (_RunMetas' ids, first, clash).

    One pass over the event headers, no message copied but the RUN_META ones; no warning
    (the pass that reads the messages gives them), but strict=True raises on damage."""
    runs = _RunMetas()
    with log_file.mapped(path) as blob:
        for offset, _, _, channel_start, data_start, end in log_file.spans(path, blob, strict, quiet=True):
            runs.see(blob, offset, channel_start, data_start, end)
    return runs.ids, runs.first, runs.clash


def run_ids(run_dir_or_log_path):
    """The run ids of the log: the header run_id of each RUN_META event, distinct, in order of
    first appearance ([] for a log without RUN_META)."""
    return _scan_runs(log_path(run_dir_or_log_path), strict=False)[0]


class Skipped:
    """What a RunSelection left out: `other_runs` {run_id: events} in order of first appearance,
    `duplicates` {channel: events whose seq was not above the last one taken on the channel},
    `unreadable` (events too short for a header_t)."""

    __slots__ = ("other_runs", "duplicates", "unreadable")

    def __init__(self):
        self.other_runs = {}
        self.duplicates = {}
        self.unreadable = 0

    @property
    def total(self):
        return sum(self.other_runs.values()) + sum(self.duplicates.values()) + self.unreadable

    def __bool__(self):
        return self.total > 0

    def __repr__(self):
        return "Skipped(other_runs=%r, duplicates=%r, unreadable=%d)" % (self.other_runs, self.duplicates,
                                                                           self.unreadable)


def _count(n, what):
    return "%d %s%s" % (n, what, "" if n == 1 else "s")


class RunSelection:
    """One run of a log, to iterate: yields Message(channel, timestamp_us, message) as read_log().

    run_id None takes the run of the first RUN_META. Made, it has read the log's RUN_META
    events (one pass over the event headers) and knows `path`, `run_ids` (every run of the log)
    and `run_id` (the one taken); it raises LogFormatError for a log without RUN_META, a run_id
    the log does not hold, or two launches of the chosen run id whose RUN_META differ.

    Iterated, it yields the events on `channels` (a regular expression the whole channel name
    must match; None: every channel; events on other channels are neither taken nor counted)
    whose header reads and whose run_id is the chosen one,
    leaving out, and counting in `skipped` (a Skipped, set anew by each iteration): events of
    other runs, duplicates (an event whose seq is not above the last one taken on its channel)
    and events too short for a header. Events before the first RUN_META are yielded when they
    are of the chosen run. When the iteration ends and anything was left out, an
    OtherRunsSkippedWarning says what; with strict=True a duplicate or an unreadable event
    raises LogFormatError instead (events of other runs do not: taking one run is the point).
    """

    def __init__(self, run_dir_or_log_path, run_id=None, channels=None, strict=False, decode=True, _scan=True):
        self.path = log_path(run_dir_or_log_path)
        self.channels = channels
        self.strict = strict
        self.decode = decode  # False: each message as its raw bytes (arrays() decodes them at once)
        self.skipped = Skipped()
        self._requested_run_id = run_id
        self._stacklevel = 2  # the warning's, pointing at the code that iterates
        if _scan:  # else collect() learns the runs in its one pass
            self._choose_run(*_scan_runs(self.path, strict))

    def _choose_run(self, ids, first, clash):
        self.run_ids = ids
        if not ids:
            raise log_file.LogFormatError("%s: no RUN_META message (not an aerocosim log, or cut before tick 0)" %
                                          self.path)
        run_id = self._requested_run_id
        if run_id is None:
            run_id = ids[0]
        else:
            run_id = operator.index(run_id)
            if run_id not in first:
                raise log_file.LogFormatError("%s: no run %d in this log; it holds runs [%s]" % (
                    self.path, run_id, ", ".join(str(r) for r in ids)))
        if run_id in clash:
            raise log_file.LogFormatError(
                "%s: two launches share run id %d in this log; cannot tell them apart "
                "(the RUN_META events at byte offsets %d and %d differ)" % ((self.path, run_id) + clash[run_id]))
        self.run_id = run_id

    def _candidates(self, blob, stacklevel, runs=None):
        """(offset, channel, timestamp_us, data_start, end) of every event on the wanted channels,
        in file order; each event seen by `runs` (a _RunMetas) too when given. `stacklevel`: the
        log's damage warnings', counted from the spans generator."""
        path, strict = self.path, self.strict
        wanted = re.compile(self.channels) if self.channels is not None else None
        names = {}  # channel bytes -> (name, wanted)
        for offset, _, timestamp_us, channel_start, data_start, end in log_file.spans(path, blob, strict,
                                                                                      stacklevel=stacklevel):
            if runs is not None and data_start - channel_start == _RUN_META_LENGTH:  # (the cheap test first)
                runs.see(blob, offset, channel_start, data_start, end)
            raw = blob[channel_start:data_start]
            known = names.get(raw)
            if known is None:
                name = log_file.channel_name(path, blob, offset, channel_start, data_start, strict, stacklevel)
                known = names[raw] = (name, wanted is None or wanted.fullmatch(name) is not None)
            channel, take = known
            if take:
                yield offset, channel, timestamp_us, data_start, end

    def _select(self, blob, candidates):
        """The candidates of the chosen run, each once, as Messages; what is left out counted in
        `skipped` (a new Skipped) and said in a warning at the end."""
        path, strict, chosen = self.path, self.strict, self.run_id
        skipped = self.skipped = Skipped()
        other_runs, duplicates = skipped.other_runs, skipped.duplicates
        last_seq = {}  # channel -> the seq of the last message taken on it
        unpack_header = _HEADER_T.unpack_from
        for offset, channel, timestamp_us, data_start, end in candidates:
            if end - data_start < _HEADER_END:
                if strict:
                    raise log_file.LogFormatError(
                        "%s: the event at byte offset %d on %s has %d bytes, too few for a message header "
                        "(%d)" % (path, offset, channel, end - data_start, _HEADER_END))
                skipped.unreadable += 1
                continue
            _, _, seq, run_id = unpack_header(blob, data_start + _FINGERPRINT_BYTES)
            if run_id != chosen:
                other_runs[run_id] = other_runs.get(run_id, 0) + 1
                continue
            last = last_seq.get(channel)
            if last is not None and seq <= last:
                if strict:
                    raise log_file.LogFormatError(
                        "%s: the event at byte offset %d on %s has seq %d, the last one taken on %s had %d: "
                        "a duplicate" % (path, offset, channel, seq, channel, last))
                duplicates[channel] = duplicates.get(channel, 0) + 1
                continue
            last_seq[channel] = seq
            data = blob[data_start:end]
            if not self.decode:
                yield Message(channel, timestamp_us, data)
                continue
            try:
                message = message_types.decode(data)
            except ValueError as e:
                raise log_file.LogFormatError("%s: the event at byte offset %d on %s: %s" % (
                    path, offset, channel, e)) from e
            yield Message(channel, timestamp_us, message if message is not None else data)
        if skipped:
            warnings.warn(self.describe_skipped(), OtherRunsSkippedWarning, stacklevel=self._stacklevel + 1)

    def __iter__(self):
        with log_file.mapped(self.path) as blob:
            # spans, _candidates, _select, this generator, then the code that iterates it
            yield from self._select(blob, self._candidates(blob, self._stacklevel + 3))

    def collect(self):
        """Every Message of the selection as a list, in one pass over the log (the runs are learnt
        from it too): what iterating gives, the same errors and warnings, for a caller that
        wants them all before anything else (arrays())."""
        with log_file.mapped(self.path) as blob:
            runs = _RunMetas()
            # spans, _candidates, this method, then the code that called it
            candidates = list(self._candidates(blob, self._stacklevel + 2, runs))
            self._choose_run(runs.ids, runs.first, runs.clash)
            return list(self._select(blob, candidates))

    def describe_skipped(self):
        """What the last iteration left out, in words (the OtherRunsSkippedWarning's text)."""
        s = self.skipped
        parts = ["%s of run %d" % (_count(n, "event"), r) for r, n in s.other_runs.items()]
        if s.duplicates:
            parts.append("%s (%s)" % (_count(sum(s.duplicates.values()), "duplicate"),
                                      ", ".join("%s: %d" % kv for kv in sorted(s.duplicates.items()))))
        if s.unreadable:
            parts.append("%d unreadable" % s.unreadable)
        return "%s holds runs [%s]: took run %d; skipped %s" % (
            self.path, ", ".join(str(r) for r in self.run_ids), self.run_id, ", ".join(parts) if parts else "nothing")


def read_log(run_dir_or_log_path, channels=None, strict=False, run_id=None):
    """Yields Message(channel, timestamp_us, message) for every event of one run of the log, in order.

    `channels` is a regular expression the whole channel name must match (e.g.
    "PLANT_STATE|ACTUATOR_CMD"); None reads every channel. Messages of no aerocosim type are
    yielded as their raw bytes. A truncated last event or garbage between events is left out
    with a warning (see log_file.read_events), or raises LogFormatError with strict=True; a
    message of a known type that does not decode raises LogFormatError naming the offset.

    `run_id` says which run of a log that holds several (see run_ids()); None takes the first
    RUN_META's. Events of other runs, duplicates and events too short for a header are left
    out with an OtherRunsSkippedWarning at the end (RunSelection has the counts); with
    strict=True duplicates and unreadable events raise LogFormatError. A log without RUN_META,
    a run_id it does not hold, or two launches sharing the chosen run id raise LogFormatError.
    """
    selection = RunSelection(run_dir_or_log_path, run_id=run_id, channels=channels, strict=strict)
    selection._stacklevel = 3
    yield from selection


def run_meta(run_dir_or_log_path, run_id=None):
    """The run's RUN_META message (run_meta_t: vehicle, case, step, names of q, v, inputs...):
    the chosen run's (`run_id`, or the first RUN_META's) in a log holding several."""
    for m in read_log(run_dir_or_log_path, channels=re.escape(RUN_META_CHANNEL), run_id=run_id):
        return m.message
    raise log_file.LogFormatError("%s: no RUN_META message (not an aerocosim log, or cut before tick 0)" %
                                  log_path(run_dir_or_log_path))
