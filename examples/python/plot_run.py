#!/usr/bin/env python3
"""A run's log in Python, cell by cell (each "# %%" runs on its own in an editor that knows cells).

    PYTHONPATH=build/python python3 examples/python/plot_run.py runs/a [--out runs/a/plot.png]

Prints what the run holds and, where matplotlib is installed (Debian python3-matplotlib),
saves a plot of the configuration and the inputs. Needs numpy (Debian python3-numpy).
"""

# %% Where the log is, and the reader
import argparse
import os
import sys

import numpy as np

import aerocosim_log as al

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("run_dir", help="a run directory (holding log.lcm) or a .lcm file")
parser.add_argument("--out", help="PNG to write (default: RUN_DIR/plot.png)")
args = parser.parse_args()
out_png = args.out or os.path.join(args.run_dir if os.path.isdir(args.run_dir) else ".", "plot.png")

# %% What was run: RUN_META names every entry of q, v and the inputs, with its unit
meta = al.run_meta(args.run_dir)
print("vehicle %s, case %s, seed %d, %d ticks of %g s" % (meta.vehicle, meta.case_name, meta.seed, meta.n_ticks,
                                                          meta.step_s))

# %% Every channel: how many messages, of which type (read_log decodes each by its fingerprint)
counts = {}
for channel, timestamp_us, message in al.read_log(args.run_dir):
    name = type(message).__name__ if not isinstance(message, bytes) else "(not an aerocosim type)"
    counts.setdefault(channel, [0, name])[0] += 1
for channel, (n, name) in sorted(counts.items()):
    print("  %-20s %-20s %7d" % (channel, name, n))

# %% The truth as arrays: one row per plant tick; q[:, i] is meta.q_names[i]
state = al.arrays(args.run_dir, "PLANT_STATE")
t = state["t_s"]
for i, name in enumerate(meta.q_names):
    print("  %-16s from %10.4f to %10.4f (min %10.4f, max %10.4f)" % (
        name, state["q"][0, i], state["q"][-1, i], state["q"][:, i].min(), state["q"][:, i].max()))

# %% Energy bookkeeping: energy - energy(0) = sum of the inputs' work + internal work
balance = state["energy"] - state["energy"][0] - state["work"].sum(axis=1) - state["internal_work"]
print("energy balance: largest residual %.3g J over %.3f s" % (np.abs(balance).max(), t[-1]))

# %% The controller's commands (their own rate) against the inputs the plant applied
cmd = al.arrays(args.run_dir, "ACTUATOR_CMD")
print("ACTUATOR_CMD: %d commands, %.1f Hz" % (len(cmd["t_s"]), (len(cmd["t_s"]) - 1) / (cmd["t_s"][-1] - cmd["t_s"][0])))
saturated = state["saturated"].any(axis=0)
for i, name in enumerate(meta.input_names):
    print("  %-16s %s" % (name, "saturated at times" if saturated[i] else "within its limits"))

# %% A plot, if matplotlib is there
try:
    import matplotlib
    matplotlib.use("Agg")  # no display needed
    import matplotlib.pyplot as plt
except ImportError:
    print("no matplotlib (Debian python3-matplotlib): no plot")
    sys.exit(0)
fig, (ax_q, ax_u) = plt.subplots(2, 1, sharex=True, figsize=(8, 6))
for i, name in enumerate(meta.q_names):
    ax_q.plot(t, state["q"][:, i], label=name)
ax_q.set_ylabel("q")
ax_q.legend(fontsize="small")
for i, name in enumerate(meta.input_names):
    ax_u.step(cmd["t_s"], cmd["u"][:, i], where="post", label=name + " (command)")
ax_u.set_xlabel("t [s]")
ax_u.set_ylabel("u")
ax_u.legend(fontsize="small")
fig.suptitle("%s %s, seed %d" % (meta.vehicle, meta.case_name, meta.seed))
fig.savefig(out_png, dpi=100)
print("plot: %s" % out_png)
