"""A channel's messages as numpy arrays, one per field (numpy is imported only here)."""

import re

from . import reader

try:
    import numpy as np
except ImportError:  # the reader works without numpy; only arrays() needs it
    np = None

# The time header's fields by the names the arrays get (header.sim_time_ns becomes t_s).
_HEADER_FIELDS = ("tick", "seq", "run_id")


def _columns(message, prefix=""):
    """(name, value) for every field, nested structs flattened as "outer.inner"."""
    for field in message.__slots__:
        value = getattr(message, field)
        if hasattr(value, "__slots__"):
            yield from _columns(value, prefix + field + ".")
        else:
            yield prefix + field, value


def arrays(run_dir_or_log_path, channel, strict=False, run_id=None):
    """The messages on `channel` (a channel name, not a pattern) as a dict of numpy arrays.

    Keys: "t_s" (header.sim_time_ns / 1e9), "tick", "seq", "run_id", "timestamp_us" (the
    log's), then every other field by its name: numbers as 1-D arrays (one entry a message),
    arrays of a fixed length over the channel (q, v, u...) as 2-D arrays (one row a message),
    strings and arrays whose length changes as lists. Raises ValueError when the channel has no
    message or its messages are of no aerocosim type. A log holding several runs gives the run
    `run_id` (None: the first RUN_META's), as read_log() says.
    """
    if np is None:
        raise ImportError("aerocosim_log.arrays needs numpy (Debian: apt-get install python3-numpy); "
                          "read_log() works without it")
    rows = list(reader.read_log(run_dir_or_log_path, channels=re.escape(channel), strict=strict, run_id=run_id))
    if not rows:
        raise ValueError("%s: no message on channel %s" % (reader.log_path(run_dir_or_log_path), channel))
    if isinstance(rows[0].message, bytes):
        raise ValueError("%s: channel %s holds messages of no aerocosim type" % (
            reader.log_path(run_dir_or_log_path), channel))
    values = {}
    for m in rows:
        for name, value in _columns(m.message):
            values.setdefault(name, []).append(value)
    out = {}
    if "header.sim_time_ns" in values:
        out["t_s"] = np.asarray(values.pop("header.sim_time_ns"), dtype=np.int64) / 1e9
        for f in _HEADER_FIELDS:
            out[f] = np.asarray(values.pop("header." + f), dtype=np.int64)
    out["timestamp_us"] = np.asarray([m.timestamp_us for m in rows], dtype=np.int64)
    for name, column in values.items():
        out[name] = _as_array(column)
    return out


def _as_array(column):
    first = column[0]
    if isinstance(first, (str, bytes)):
        return list(column)
    if isinstance(first, (tuple, list)):
        if len({len(c) for c in column}) != 1 or any(isinstance(x, (str, bytes)) for x in first):
            return list(column)
        return np.asarray(column).reshape(len(column), len(first))
    return np.asarray(column)
