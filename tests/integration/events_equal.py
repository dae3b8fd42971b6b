#!/usr/bin/env python3
"""events_equal.py EXPECTED.lcm HEARD.lcm [CHANNEL_REGEX]: exit 0 when HEARD holds exactly the
events of EXPECTED on channels matching the pattern (default: all), in order, byte for byte
(channel and data; time stamps aside). liblcm's own LCM_SELF_TEST in HEARD is left out."""
import re
import sys

import aerocosim_log as al

expected_path, heard_path = sys.argv[1], sys.argv[2]
wanted = re.compile(sys.argv[3] if len(sys.argv) > 3 else ".*")
expected = [(e.channel, e.data) for e in al.read_events(expected_path, strict=True) if wanted.fullmatch(e.channel)]
heard = [(e.channel, e.data) for e in al.read_events(heard_path, strict=True) if e.channel != "LCM_SELF_TEST"]
if heard == expected:
    print("identical: %d events" % len(heard))
    sys.exit(0)
print("expected %d events, heard %d" % (len(expected), len(heard)))
for i, (a, b) in enumerate(zip(expected, heard)):
    if a != b:
        print("first difference at event %d: expected %s (%d bytes), heard %s (%d bytes)" % (i, a[0], len(a[1]), b[0], len(b[1])))
        break
sys.exit(1)
