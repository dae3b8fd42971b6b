"""The byte layout of each aerocosim message type, from its LCM definition (lcmtypes/*.lcm, kept
next to this module), as a numpy structured dtype: arrays() decodes a channel whose messages
all have one layout with a single numpy.frombuffer instead of one Python object per message.

LCM encodes a message as its 8-byte fingerprint, then each field in declaration order,
big-endian, a nested struct inline, an array's elements after the field that gives its length.
A layout is fixed when no field is a string (their lengths vary) and every array length is
taken from the message's first instance (checked on every message by the caller).
"""

import os
import re

import numpy as np

_LCM_DIR = os.path.join(os.path.dirname(os.path.abspath(__file__)), "lcmtypes")

# LCM's primitive types: numpy's big-endian code, and the dtype the decoded Python values take
# (the generated code yields Python ints and floats: int64 and float64 once in an array).
_PRIMITIVES = {
    "int8_t": (">i1", np.int64),
    "int16_t": (">i2", np.int64),
    "int32_t": (">i4", np.int64),
    "int64_t": (">i8", np.int64),
    "float": (">f4", np.float64),
    "double": (">f8", np.float64),
    "boolean": (">i1", np.bool_),
}

_FIELD = re.compile(r"^\s*([A-Za-z_][\w.]*)\s+([A-Za-z_]\w*)\s*((?:\[\s*\w+\s*\])*)\s*;")
_STRUCT = re.compile(r"\bstruct\s+([A-Za-z_]\w*)\s*\{(.*?)\}", re.S)
_cache = {}


def _definitions():
    """{struct name: [(type, field name, [dimension, ...]), ...]} of every .lcm file."""
    if "all" not in _cache:
        found = {}
        if os.path.isdir(_LCM_DIR):
            for name in sorted(os.listdir(_LCM_DIR)):
                if not name.endswith(".lcm"):
                    continue
                with open(os.path.join(_LCM_DIR, name), encoding="utf-8") as f:
                    text = re.sub(r"//[^\n]*|/\*.*?\*/", "", f.read(), flags=re.S)
                for struct_name, body in _STRUCT.findall(text):
                    fields = []
                    for line in body.split(";"):
                        m = _FIELD.match(line + ";")
                        if m:
                            dims = re.findall(r"\[\s*(\w+)\s*\]", m.group(3))
                            fields.append((m.group(1).split(".")[-1], m.group(2), dims))
                    found[struct_name] = fields
        _cache["all"] = found
    return _cache["all"]


def fixed_layout(type_name, first):
    """(dtype, columns, dimension fields) for messages of `type_name` shaped like `first` (a
    decoded instance), or None when the type has a variable layout (strings, arrays of arrays)
    or no definition here. `columns` lists (output name, dtype field, Python dtype, count: None
    for a scalar); `dimension fields` the dtype fields that give an array's length."""
    definitions = _definitions()
    fields, columns, dimension_fields = [("fingerprint", "V8")], [], []

    def walk(struct_name, message, prefix):
        for type_, name, dims in definitions[struct_name]:
            key = prefix + name
            if type_ in definitions:
                if dims:
                    return False
                if not walk(type_, getattr(message, name), key + "."):
                    return False
                continue
            if type_ not in _PRIMITIVES or len(dims) > 1:
                return False  # a string or byte array, or an array of arrays
            code, python_dtype = _PRIMITIVES[type_]
            if not dims:
                fields.append((key, code))
                columns.append((key, key, python_dtype, None))
                continue
            count = int(dims[0]) if dims[0].isdigit() else getattr(message, dims[0])
            if not dims[0].isdigit():
                dimension_fields.append((prefix + dims[0], count))
            fields.append((key, code, (count,)))
            columns.append((key, key, python_dtype, count))
        return True

    if type_name not in definitions or not walk(type_name, first, ""):
        return None
    return np.dtype(fields), columns, dimension_fields
