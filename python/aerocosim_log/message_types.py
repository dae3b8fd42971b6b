"""Decodes message bytes with the Python classes `lcm-gen --python` makes from lcmtypes/*.lcm.

Each LCM message starts with its type's 8-byte fingerprint, so the type is found from the
bytes alone, whatever the channel. The generated package (`aerocosim`) needs only the
standard library's struct and io to decode; it is built into <build>/python and installed
next to this reader.
"""

import importlib

try:
    import aerocosim as _types
except ImportError as e:  # pragma: no cover - a set-up problem, said plainly
    raise ImportError(
        "aerocosim_log needs the generated message types (package 'aerocosim', made by lcm-gen --python "
        "at build time): put <build>/python (or <prefix>/share/aerocosim/python) on PYTHONPATH (%s)" % e) from e


def _generated_types():
    by_fingerprint = {}
    for name in dir(_types):
        cls = getattr(_types, name)
        if isinstance(cls, type) and hasattr(cls, "_get_packed_fingerprint") and hasattr(cls, "decode"):
            by_fingerprint[cls._get_packed_fingerprint()] = cls
    return by_fingerprint


_BY_FINGERPRINT = _generated_types()


def message_type(data):
    """The generated class whose fingerprint starts `data`, or None (not an aerocosim message)."""
    return _BY_FINGERPRINT.get(bytes(data[:8]))


def type_by_name(name):
    """The generated class called `name` (e.g. "plant_state_t")."""
    module = importlib.import_module("aerocosim." + name)
    return getattr(module, name)


def decode(data):
    """The decoded message, or None when `data` is of no aerocosim type.

    Raises ValueError when the fingerprint is known but the bytes do not decode (short or
    damaged)."""
    cls = message_type(data)
    if cls is None:
        return None
    try:
        return cls.decode(bytes(data))
    except Exception as e:  # struct.error, ValueError from the generated code
        raise ValueError("a %s that does not decode (%d bytes): %s" % (cls.__name__, len(data), e)) from e
