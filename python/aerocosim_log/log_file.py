"""The LCM log file format, read without LCM's own bindings (Debian ships none for Python).

A log is a sequence of events, each a 28-byte big-endian header followed by the channel name
and the message bytes (https://lcm-proj.github.io/lcm/content/log-file-format.html):

    uint32 sync word 0xEDA1DA01, int64 event number, int64 timestamp [us since the epoch],
    int32 channel length, int32 data length, channel (UTF-8, no terminator), data.
"""

import collections
import os
import mmap
import struct
import warnings

SYNC_WORD = 0xEDA1DA01
_SYNC_BYTES = struct.pack(">I", SYNC_WORD)
_HEADER = struct.Struct(">IqqII")
# liblcm refuses longer channel names (LCM_MAX_CHANNEL_NAME_LENGTH); a larger length is garbage.
MAX_CHANNEL_LENGTH = 63

#: One event of a log: where it starts in the file, its number, its timestamp [us since the
#: epoch, the logger's wall clock], its channel and its message bytes.
Event = collections.namedtuple("Event", "offset eventnum timestamp_us channel data")


class LogFormatError(ValueError):
    """The file is not an LCM log where it should be one (the message names the file and offset)."""


class TruncatedLogWarning(UserWarning):
    """The log ends inside an event (a run stopped mid-write, a partial copy): that event is left out."""


class GarbageSkippedWarning(UserWarning):
    """Bytes that are no event were skipped up to the next sync word."""


def _truncated(path, offset, size, strict):
    what = "%s: the log ends inside the event at byte offset %d (file size %d); that last partial event is left out" % (
        path, offset, size)
    if strict:
        raise LogFormatError(what)
    warnings.warn(what, TruncatedLogWarning, stacklevel=3)


def read_events(path, strict=False):
    """Yields every Event of the LCM log at `path`, in file order.

    A last event cut short (a truncated log) is left out with a TruncatedLogWarning. Bytes
    without a sync word where an event should start are skipped up to the next sync word with
    a GarbageSkippedWarning naming the offsets, as liblcm's own reader resynchronizes. With
    strict=True both raise LogFormatError instead.
    """
    with open(path, "rb") as f:
        size = os.fstat(f.fileno()).st_size
        if size == 0:
            return
        # Mapped, not read: a long run's log can be hundreds of MB.
        with mmap.mmap(f.fileno(), 0, access=mmap.ACCESS_READ) as blob:
            yield from _events(path, blob, size, strict)


def _events(path, blob, size, strict):
    offset = 0
    while offset < size:
        if size - offset < _HEADER.size:
            if blob[offset:offset + 4] == _SYNC_BYTES or size - offset < len(_SYNC_BYTES):
                _truncated(path, offset, size, strict)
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
            warnings.warn(what, GarbageSkippedWarning, stacklevel=2)
            if found < 0:
                return
            offset = found
            continue
        _, eventnum, timestamp_us, channel_len, data_len = _HEADER.unpack_from(blob, offset)
        body = offset + _HEADER.size
        if channel_len > MAX_CHANNEL_LENGTH:
            # A sync word inside some message's bytes, or a damaged header: look further on.
            what = "%s: the event at byte offset %d has a channel length of %d (at most %d): damaged" % (
                path, offset, channel_len, MAX_CHANNEL_LENGTH)
            if strict:
                raise LogFormatError(what)
            warnings.warn(what, GarbageSkippedWarning, stacklevel=2)
            found = blob.find(_SYNC_BYTES, offset + 1)
            if found < 0:
                return
            offset = found
            continue
        end = body + channel_len + data_len
        if end > size:
            _truncated(path, offset, size, strict)
            return
        try:
            channel = blob[body:body + channel_len].decode("utf-8")
        except UnicodeDecodeError:
            raise LogFormatError("%s: the channel name of the event at byte offset %d is not UTF-8" % (path, offset))
        yield Event(offset, eventnum, timestamp_us, channel, blob[body + channel_len:end])
        offset = end
