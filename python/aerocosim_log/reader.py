"""Decoded messages of a run's log: read_log() and run_meta()."""

import collections
import os
import re

from . import log_file
from . import message_types

#: One decoded message: its channel, the log's timestamp [us since the epoch] and the message
#: (an instance of a generated aerocosim type, or the raw bytes of a message of another type).
Message = collections.namedtuple("Message", "channel timestamp_us message")


def log_path(run_dir_or_log_path):
    """DIR/log.lcm for a run directory, the path itself for a log file."""
    path = os.fspath(run_dir_or_log_path)
    if os.path.isdir(path):
        path = os.path.join(path, "log.lcm")
    if not os.path.isfile(path):
        raise FileNotFoundError("%s: no such log (give a run directory holding log.lcm, or a .lcm file)" % path)
    return path


def read_log(run_dir_or_log_path, channels=None, strict=False):
    """Yields Message(channel, timestamp_us, message) for every event of the log, in order.

    `channels` is a regular expression the whole channel name must match (e.g.
    "PLANT_STATE|ACTUATOR_CMD"); None reads every channel. Messages of no aerocosim type are
    yielded as their raw bytes. A truncated last event or garbage between events is left out
    with a warning (see log_file.read_events), or raises LogFormatError with strict=True; a
    message of a known type that does not decode raises LogFormatError naming the offset.
    """
    path = log_path(run_dir_or_log_path)
    wanted = re.compile(channels) if channels is not None else None
    for event in log_file.read_events(path, strict=strict):
        if wanted is not None and not wanted.fullmatch(event.channel):
            continue
        try:
            message = message_types.decode(event.data)
        except ValueError as e:
            raise log_file.LogFormatError("%s: the event at byte offset %d on %s: %s" % (
                path, event.offset, event.channel, e)) from e
        yield Message(event.channel, event.timestamp_us, message if message is not None else event.data)


def run_meta(run_dir_or_log_path):
    """The run's RUN_META message (run_meta_t: vehicle, case, step, names of q, v, inputs...)."""
    for m in read_log(run_dir_or_log_path, channels="RUN_META"):
        return m.message
    raise log_file.LogFormatError("%s: no RUN_META message (not an aerocosim log, or cut before tick 0)" %
                                  log_path(run_dir_or_log_path))
