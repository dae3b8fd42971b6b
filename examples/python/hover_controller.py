#!/usr/bin/env python3
"""A controller process in Python that takes aerocosim-controller's place (docs/python.md):

    PYTHONPATH=build/python build/bin/aerocosim run rc_hover --netns \\
        --controller-cmd 'python3 examples/python/hover_controller.py'

It reads SENSOR_POSITION (30 Hz), SENSOR_ATTITUDE and SENSOR_JOINT (500 Hz), and at each of its
ticks (the plant's TICK, every plant_hz / controller_hz ticks) publishes ACTUATOR_CMD (hover_law
on the newest samples) and REFERENCE (its set-point, so `aerocosim analyze` gives the tracking
error). `aerocosim run` tells it the bus, the run and the rates by environment variables; it
speaks the bus through aerocosim_bus (pure Python, no LCM bindings needed). In lockstep two runs
give identical payloads; in real time (`--realtime`) it keeps up at 500 Hz.

Prints what it did on stderr at the end.
"""

import argparse
import os
import sys

try:
    from aerocosim import actuator_cmd_t, reference_t, sensor_attitude_t, sensor_joint_t, sensor_position_t
    from aerocosim_bus import Participant, RunEnvironmentError, run_environment
except ImportError as e:
    sys.exit("hover_controller.py: %s: put the build's python directory on PYTHONPATH "
             "(PYTHONPATH=build/python, or <prefix>/share/aerocosim/python when installed)" % e)

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from hover_law import HoverLaw  # noqa: E402 (beside this file)

INPUTS = ("SENSOR_POSITION", "SENSOR_ATTITUDE", "SENSOR_JOINT")
DECODERS = {"SENSOR_POSITION": sensor_position_t, "SENSOR_ATTITUDE": sensor_attitude_t,
            "SENSOR_JOINT": sensor_joint_t}


class HoverController:
    """The component: the newest sample of each sensor, a command and the set-point at each tick."""

    def __init__(self, law, step_s, skip_one_in=0):
        self.law, self.step_s, self.skip_one_in = law, step_s, skip_one_in
        self.bus = None  # the Participant, set once it exists
        self.latest = {}
        self.last_act_tick = -1
        self.commands = self.skipped = self.ticks = 0

    def on_message(self, channel, data, seq):
        self.latest[channel] = DECODERS[channel].decode(data)

    def on_tick(self, tick):
        self.ticks += 1
        if len(self.latest) < len(INPUTS):
            return  # nothing measured yet: the plant holds
        position, attitude, joint = (self.latest[ch] for ch in INPUTS)
        k, t_ns = tick.header.tick, tick.header.sim_time_ns
        dt = 0.0 if self.last_act_tick < 0 else (k - self.last_act_tick) * self.step_s
        self.last_act_tick = k
        u = self.law.inputs(position.p, position.v, attitude.theta1, attitude.theta1_dot, joint.theta2,
                            joint.theta2_dot, dt)
        if self.skip_one_in > 0 and self.ticks % self.skip_one_in == 0 and tick.final_tick == 0:
            self.skipped += 1  # this tick's command is never sent
        else:
            cmd = actuator_cmd_t()
            cmd.header = self.bus.stamp("ACTUATOR_CMD", k, t_ns)
            cmd.nu = 3
            cmd.u = u
            self.bus.publish("ACTUATOR_CMD", cmd)
            self.commands += 1
        ref = reference_t()
        ref.header = self.bus.stamp("REFERENCE", k, t_ns)
        ref.center_of_mass = 0  # y is P_M
        ref.y = [self.law.x_ref, self.law.z_ref, self.law.theta12_ref]
        ref.y_d1 = ref.y_d2 = ref.y_d3 = ref.y_d4 = [0.0, 0.0, 0.0]
        self.bus.publish("REFERENCE", ref)


def main():
    parser = argparse.ArgumentParser(
        description="A PVTOL (case RC) hover controller over aerocosim's messages, started by "
        "aerocosim run SCENARIO [--realtime] --controller-cmd 'python3 examples/python/hover_controller.py ...'.")
    parser.add_argument("--x", type=float, default=0.0, help="set-point of P_M, x [m] (default 0)")
    parser.add_argument("--z", type=float, default=-1.0, help="set-point of P_M, z [m], NED (default -1)")
    parser.add_argument("--theta12", type=float, default=0.0, help="set-point of the link angle [rad] (default 0)")
    parser.add_argument("--skip-one-in", type=int, default=0, metavar="N",
                        help="send no command at one tick in N: the plant holds the last one and counts a "
                        "deadline miss (for tests)")
    args = parser.parse_args()
    try:
        run_env = run_environment()
        controller = HoverController(HoverLaw(args.x, args.z, args.theta12), 1.0 / run_env["plant_hz"],
                                     args.skip_one_in)
        controller.bus = Participant.from_environment("controller", INPUTS, controller, run_env)
    except (RunEnvironmentError, OSError, ValueError) as e:
        print("hover_controller.py: %s" % e, file=sys.stderr)
        return 2
    controller.bus.run()
    print("hover_controller.py: %d commands sent, %d skipped (--skip-one-in), %s" %
          (controller.commands, controller.skipped, "lockstep" if controller.bus.lockstep else "real time"),
          file=sys.stderr)
    print(controller.bus.report(), file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
