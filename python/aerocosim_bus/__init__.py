"""aerocosim_bus: a component of an aerocosim run written in Python (docs/python.md).

``UdpmBus`` speaks LCM's UDP multicast datagrams (udpm://) in pure Python, ``Participant``
keeps aerocosim's message contract on it (docs/messages.md): headers, hellos, the TICK clock,
resends, the lockstep barrier. The messages are the classes ``lcm-gen --python`` makes from
lcmtypes/ (package ``aerocosim``), built and installed beside this package.
"""

from .participant import Participant, RunEnvironmentError, peek_header, run_environment
from .udpm import UdpmBus, UdpmUrlError, parse_udpm_url

__all__ = ["Participant", "RunEnvironmentError", "UdpmBus", "UdpmUrlError", "parse_udpm_url", "peek_header",
           "run_environment"]
