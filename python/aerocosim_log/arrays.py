"""A channel's messages as numpy arrays, one per field (numpy is imported only here)."""

import re

from . import reader

from . import message_types

try:
    import numpy as np

    from . import layouts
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
    selection = reader.RunSelection(run_dir_or_log_path, run_id=run_id, channels=re.escape(channel),
                                    strict=strict, decode=False, _scan=False)
    selection._stacklevel = 3
    raw = selection.collect()
    if not raw:
        raise ValueError("%s: no message on channel %s" % (reader.log_path(run_dir_or_log_path), channel))
    fast = _fixed_layout_arrays(raw)
    if fast is not None:
        return fast
    # One object per message: a type with strings, or messages whose layouts differ.
    rows = []
    for m in raw:
        try:
            message = message_types.decode(m.message)
        except ValueError as e:
            raise reader.log_file.LogFormatError("%s: a message on %s: %s" % (selection.path, channel, e)) from e
        rows.append(reader.Message(m.channel, m.timestamp_us, message if message is not None else m.message))
    if isinstance(rows[0].message, bytes):
        raise ValueError("%s: channel %s holds messages of no aerocosim type" % (
            reader.log_path(run_dir_or_log_path), channel))
    for i, m in enumerate(rows):
        if type(m.message) is not type(rows[0].message):  # a damaged fingerprint, or another program's
            raise reader.log_file.LogFormatError("%s: message %d on %s is not a %s like the first (damaged?)" % (
                selection.path, i, channel, type(rows[0].message).__name__))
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


def _fixed_layout_arrays(raw):
    """arrays()'s result from one numpy.frombuffer over the messages' bytes, when they are all of
    one aerocosim type with one fixed layout (layouts.py); None otherwise (the caller decodes
    them one by one). The keys, dtypes and values are those of the one-by-one decoding."""
    first_bytes = raw[0].message
    cls = message_types.message_type(first_bytes)
    if cls is None:
        return None
    try:
        first = message_types.decode(first_bytes)
    except ValueError:
        return None  # the one-by-one path names the damage
    layout = layouts.fixed_layout(cls.__name__, first)
    if layout is None:
        return None
    dtype, columns, dimension_fields = layout
    fingerprint = bytes(first_bytes[:8])
    if any(len(m.message) != dtype.itemsize or m.message[:8] != fingerprint for m in raw):
        return None
    records = np.frombuffer(b"".join(m.message for m in raw), dtype=dtype)
    if any((records[name] != count).any() for name, count in dimension_fields):
        return None  # an array's length changes along the channel
    out = {}
    if "header.sim_time_ns" in records.dtype.names:
        out["t_s"] = records["header.sim_time_ns"].astype(np.int64) / 1e9
        for f in _HEADER_FIELDS:
            out[f] = records["header." + f].astype(np.int64)
    out["timestamp_us"] = np.fromiter((m.timestamp_us for m in raw), dtype=np.int64, count=len(raw))
    for name, field, python_dtype, count in columns:
        if name.startswith("header.") and name[len("header."):] in _HEADER_FIELDS + ("sim_time_ns",):
            continue
        # An empty array decodes to empty tuples, which numpy makes float64 (n, 0).
        out[name] = np.zeros((len(raw), 0)) if count == 0 else records[field].astype(python_dtype)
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
