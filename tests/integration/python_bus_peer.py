#!/usr/bin/env python3
"""python_bus_peer.py: aerocosim_bus.UdpmBus (pure Python) on a udpm URL, for the interop test
(python_bus_speaks_lcm.sh) with liblcm's own programs.

  python_bus_peer.py with-long-message IN.lcm OUT.lcm   IN's events, then two long messages (LC03)
  python_bus_peer.py publish URL LOG.lcm                publish every event of LOG, in order
  python_bus_peer.py listen URL OUT.lcm SECONDS         record what is heard until SECONDS of quiet
"""
import struct
import sys
import time

import aerocosim_log as al
from aerocosim_bus import UdpmBus

SYNC = 0xEDA1DA01


def write_log(path, events):
    """An LCM log of (channel, data, timestamp_us) events, numbered from 0."""
    with open(path, "wb") as f:
        for n, (channel, data, timestamp_us) in enumerate(events):
            name = channel.encode()
            f.write(struct.pack(">IqqII", SYNC, n, timestamp_us, len(name), len(data)) + name + bytes(data))


def main(argv):
    mode = argv[1]
    if mode == "with-long-message":
        events = [(e.channel, e.data, e.timestamp_us) for e in al.read_events(argv[2], strict=True)]
        # Longer than one datagram: in 2 and in 4 LC03 fragments, the last one partly filled.
        middle = len(events) // 2
        events.insert(middle, ("LONG_A", bytes(i % 251 for i in range(100_000)), events[middle][2]))
        events.append(("LONG_B", bytes((7 * i) % 256 for i in range(200_003)), events[-1][2]))
        write_log(argv[3], events)
    elif mode == "publish":
        bus = UdpmBus(argv[2])
        for e in al.read_events(argv[3], strict=True):
            bus.publish(e.channel, e.data)
            time.sleep(0.0002)  # a liblcm listener's queue drains between messages
        bus.close()
    elif mode == "listen":
        bus = UdpmBus(argv[2])
        quiet_s = float(argv[4])
        heard = []
        print("listening", flush=True)
        last = time.monotonic()
        while time.monotonic() - last < quiet_s or not heard:
            got = bus.receive(0.05)
            if got:
                heard.extend(got)
                last = time.monotonic()
        write_log(argv[3], [(c, d, 0) for c, d in heard if c != "LCM_SELF_TEST"])
        print("heard %d messages, %d malformed datagrams" % (len(heard), bus.malformed))
    else:
        sys.exit("unknown mode %s" % mode)


if __name__ == "__main__":
    main(sys.argv)
