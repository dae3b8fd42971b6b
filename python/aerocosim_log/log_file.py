"""The LCM log file format, read without LCM's own bindings (Debian ships none for Python).

A log is a sequence of events, each a 28-byte big-endian header followed by the channel name
and the message bytes (https://lcm-proj.github.io/lcm/content/log-file-format.html):

    uint32 sync word 0xEDA1DA01, int64 event number, int64 timestamp [us since the epoch],
    int32 channel length, int32 data length, channel (UTF-8, no terminator), data.
"""

import collections
import contextlib
import mmap
import os
import struct
import warnings

SYNC_WORD = 0xEDA1DA01
_SYNC_BYTES = struct.pack(">I", SYNC_WORD)
_HEADER = struct.Struct(">IqqII")
# liblcm refuses longer channel names (LCM_MAX_CHANNEL_NAME_LENGTH); a larger length is garbage.
MAX_CHANNEL_LENGTH = 63
# The lengths are int32 in the format: one past this is negative for every other reader.
_MAX_INT32 = 2 ** 31 - 1

#: One event of a log: where it starts in the file, its number, its timestamp [us; the aerocosim
#: logger writes the message's sim time there], its channel and its message bytes.
Event = collections.namedtuple("Event", "offset eventnum timestamp_us channel data")


class LogFormatError(ValueError):
    """The file is not an LCM log where it should be one (the message names the file and offset)."""


class TruncatedLogWarning(UserWarning):
    """The log ends inside an event (a run stopped mid-write, a partial copy): that event is left out."""


class GarbageSkippedWarning(UserWarning):
    """Bytes that are no event were skipped up to the next sync word."""


class DamagedChannelNameWarning(UserWarning):
    """An event whose channel name is not UTF-8 was read with the bad bytes replaced."""


def _truncated(path, offset, size, strict, quiet=False, stacklevel=3):
    what = "%s: the log ends inside the event at byte offset %d (file size %d); that last partial event is left out" % (
        path, offset, size)
    if strict:
        raise LogFormatError(what)
    if not quiet:
        warnings.warn(what, TruncatedLogWarning, stacklevel=stacklevel + 1)  # + this function's frame


@contextlib.contextmanager
def mapped(path):
    """The bytes of the file at `path`, mapped (b"" for an empty file, which mmap refuses)."""
    with open(path, "rb") as f:
        if os.fstat(f.fileno()).st_size == 0:
            yield b""
            return
        # Mapped, not read: a long run's log can be hundreds of MB.
        with mmap.mmap(f.fileno(), 0, access=mmap.ACCESS_READ) as blob:
            yield blob


def read_events(path, strict=False):
    """Yields every Event of the LCM log at `path`, in file order.

    A last event cut short (a truncated log) is left out with a TruncatedLogWarning. Bytes
    without a sync word where an event should start are skipped up to the next sync word with
    a GarbageSkippedWarning naming the offsets, as liblcm's own reader resynchronizes. With
    strict=True both raise LogFormatError instead.
    """
    with mapped(path) as blob:
        for offset, eventnum, timestamp_us, channel, data_start, end in spans(path, blob, strict):
            yield Event(offset, eventnum, timestamp_us, channel_name(path, blob, offset, channel, data_start, strict),
                        blob[data_start:end])


def channel_name(path, blob, offset, channel_start, data_start, strict=True, stacklevel=3):
    """The channel of the event at `offset` as a str. A name that is not UTF-8 (a damaged byte)
    raises LogFormatError with strict=True; otherwise its bad bytes read as U+FFFD, a name no
    channel has, with a DamagedChannelNameWarning (the C++ readers keep the bytes as they are:
    either way the event is on no channel a tool looks for)."""
    raw = blob[channel_start:data_start]
    try:
        return raw.decode("utf-8")
    except UnicodeDecodeError:
        what = "%s: the channel name of the event at byte offset %d is not UTF-8" % (path, offset)
        if strict:
            raise LogFormatError(what)
        warnings.warn(what + " (damaged; read with its bad bytes replaced)", DamagedChannelNameWarning,
                      stacklevel=stacklevel)
        return raw.decode("utf-8", errors="replace")


def spans(path, blob, strict, quiet=False, stacklevel=3):
    """Where the events of the mapped log `blob` are, without copying their bytes: yields
    (offset, eventnum, timestamp_us, channel_start, data_start, end) per event, the channel in
    blob[channel_start:data_start], the message in blob[data_start:end].

    Damage is handled as read_events() says; quiet=True leaves out the warnings (strict=True
    still raises), for a first pass over a log that is read again after it. `stacklevel` is the
    warnings' (3: the code that iterates the generator that iterates this one).
    """
    size = len(blob)
    offset = 0
    unpack, header_size = _HEADER.unpack_from, _HEADER.size
    while offset < size:
        # The common case first, one unpack per event: a whole, well-formed event.
        if size - offset >= header_size:
            sync, eventnum, timestamp_us, channel_len, data_len = unpack(blob, offset)
            data_start = offset + header_size + channel_len
            end = data_start + data_len
            if sync == SYNC_WORD and 0 < channel_len <= MAX_CHANNEL_LENGTH and end <= size:
                yield offset, eventnum, timestamp_us, offset + header_size, data_start, end
                offset = end
                continue
        # Anything else (a cut, garbage, a damaged length), as described above.
        if size - offset < _HEADER.size:
            tail = blob[offset:offset + 4]
            if tail == _SYNC_BYTES[:len(tail)]:  # a cut event, maybe inside its sync word
                _truncated(path, offset, size, strict, quiet, stacklevel)
                return
            # A short tail without a sync word is garbage, handled below.
        if blob[offset:offset + 4] != _SYNC_BYTES:
            found = blob.find(_SYNC_BYTES, offset + 1)
            end = size if found < 0 else found
            what = "%s: no LCM sync word 0x%08X at byte offset %d (%d bytes that are no event%s)" % (
                path, SYNC_WORD, offset, end - offset,
                ", up to the end of the file" if found < 0 else ", skipped up to the next sync word at %d" % found)
            if strict:
                raise LogFormatError(what)
            if not quiet:
                warnings.warn(what, GarbageSkippedWarning, stacklevel=stacklevel)
            if found < 0:
                return
            offset = found
            continue
        _, eventnum, timestamp_us, channel_len, data_len = _HEADER.unpack_from(blob, offset)
        body = offset + _HEADER.size
        if not 0 < channel_len <= MAX_CHANNEL_LENGTH or data_len > _MAX_INT32:
            # A sync word inside some message's bytes, or a damaged header (a length the C++
            # readers read as negative): look further on, as they do.
            what = "%s: the event at byte offset %d has a channel length of %d (1 to %d) and a data length of %d " \
                   "(at most %d): damaged" % (path, offset, channel_len, MAX_CHANNEL_LENGTH, data_len, _MAX_INT32)
            if strict:
                raise LogFormatError(what)
            if not quiet:
                warnings.warn(what, GarbageSkippedWarning, stacklevel=stacklevel)
            found = blob.find(_SYNC_BYTES, offset + 1)
            if found < 0:
                return
            offset = found
            continue
        data_start = body + channel_len
        end = data_start + data_len
        if end > size:
            # Lengths past the end: a damaged length when another event follows (skipped up to
            # it, as the C++ reader does), else a cut file.
            found = blob.find(_SYNC_BYTES, offset + 1)
            if found < 0:
                _truncated(path, offset, size, strict, quiet, stacklevel)
                return
            what = "%s: the event at byte offset %d claims %d bytes, past the end of the file: damaged" % (
                path, offset, channel_len + data_len)
            if strict:
                raise LogFormatError(what)
            if not quiet:
                warnings.warn(what, GarbageSkippedWarning, stacklevel=stacklevel)
            offset = found
            continue
        yield offset, eventnum, timestamp_us, body, data_start, end
        offset = end
