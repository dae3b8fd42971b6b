"""One channel of a run as a pandas DataFrame whose columns carry the vehicle's names.

arrays() gives q, v, u... as 2-D arrays; a DataFrame wants one column per entry, named as the
run names it: RUN_META holds the names (with units) of plant_state_t.q, .v, .extra and of the
inputs, so PLANT_STATE's q becomes columns x_m, z_m, theta1, ... and ACTUATOR_CMD's u becomes
u_t, u_r, tau. The units go to DataFrame.attrs["units"] (column -> unit).
"""

import re

from . import reader
from .arrays import arrays

_NAME_AND_UNIT = re.compile(r"^\s*([^\[]+?)\s*(?:\[(.*)\])?\s*$")

# Which RUN_META list names the entries of an array field, per channel ("q" of PLANT_STATE is
# named by q_names, ...). A field named by the inputs gets the field as a prefix where a
# channel has several of them ("u_applied.u_t"); ACTUATOR_CMD's one input array does not.
_NAMED_BY = {
    "PLANT_STATE": {"q": "q_names", "v": "v_names", "extra": "extra_names", "u_cmd": "input_names",
                    "u_applied": "input_names", "saturated": "input_names", "input_power": "input_names",
                    "work": "input_names"},
    "ACTUATOR_CMD": {"u": "input_names"},
}
_UNPREFIXED = {("ACTUATOR_CMD", "u"), ("PLANT_STATE", "q"), ("PLANT_STATE", "v"), ("PLANT_STATE", "extra")}
# Units of a per-input array that is not the input itself.
_INPUT_ARRAY_UNITS = {"saturated": "", "input_power": "W", "work": "J"}


def _split(name):
    """("x_m", "m") from "x_m[m]"; (name, "") without a unit."""
    match = _NAME_AND_UNIT.match(name)
    return (match.group(1), match.group(2) or "") if match else (name, "")


def to_dataframe(run_dir_or_log_path, channel, run_id=None, strict=False):
    """The messages on `channel` as a pandas DataFrame indexed by sim time `t_s`.

    Columns: tick, seq, run_id, timestamp_us, then every field of arrays(); an array field
    becomes one column per entry, named from RUN_META where the run names it (PLANT_STATE q,
    v, extra and the per-input arrays; ACTUATOR_CMD u), else `field[i]`. attrs["units"] maps
    each named column to its unit; attrs["vehicle"], attrs["case"] and attrs["run_id"] say
    whose run it is. Needs pandas (Debian: python3-pandas); errors are arrays()'s.
    """
    try:
        import pandas as pd
    except ImportError:
        raise ImportError("aerocosim_log.to_dataframe needs pandas (Debian: apt-get install python3-pandas); "
                          "arrays() gives the same data as numpy arrays") from None
    table = arrays(run_dir_or_log_path, channel, strict=strict, run_id=run_id)
    meta = reader.run_meta(run_dir_or_log_path, run_id=run_id)
    named_by = _NAMED_BY.get(channel, {})
    columns, units = {}, {}
    for key, values in table.items():
        if key == "t_s":
            continue
        if getattr(values, "ndim", 1) == 2:
            names = list(getattr(meta, named_by[key])) if key in named_by else []
            width = values.shape[1]
            for i in range(width):
                if len(names) == width:
                    name, unit = _split(names[i])
                    if (channel, key) not in _UNPREFIXED:
                        unit = _INPUT_ARRAY_UNITS.get(key, unit)
                        name = "%s.%s" % (key, name)
                    units[name] = unit
                else:
                    name = "%s[%d]" % (key, i)
                columns[name] = values[:, i]
        else:
            columns[key] = values
    frame = pd.DataFrame(columns, index=pd.Index(table["t_s"], name="t_s"))
    frame.attrs["units"] = units
    frame.attrs["vehicle"] = meta.vehicle
    frame.attrs["case"] = meta.case_name
    frame.attrs["run_id"] = int(table["run_id"][0]) if len(table["run_id"]) else None
    return frame
