"""The vehicles' named state on the bus (PVTOL_STATE, OMNI_STATE; cosim/named_state.h): what
lcm-spy shows with names. Each field is the truth of its tick (PLANT_STATE) or the export's
column of that name, at --named-hz; none in a sweep's runs or with --named-hz 0; multi-process
and in-process runs carry the same messages.

Run by ctest as `python3 -m unittest` with PYTHONPATH=<build>/python and AEROCOSIM_BIN.
"""

import csv
import math
import os
import shutil
import subprocess
import tempfile
import unittest

import aerocosim_log as al

AEROCOSIM = os.environ["AEROCOSIM_BIN"]


def aerocosim(*args):
    return subprocess.run([AEROCOSIM, *args], check=True, capture_output=True, text=True).stdout


class NamedState(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.work = tempfile.mkdtemp(prefix="aerocosim-named-")

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.work, ignore_errors=True)

    def run_dir(self, name, *args):
        out = os.path.join(self.work, name)
        aerocosim("-q", "run", *args, "--no-progress", "--out", out)
        return out

    def export_rows(self, run):
        path = run + ".csv"
        aerocosim("export", run, "--out", path)
        with open(path, newline="") as f:
            return {int(r["tick[-]"]): r for r in csv.DictReader(f)}

    def check_against_export(self, run, channel, fields):
        named = al.arrays(run, channel)
        rows = self.export_rows(run)
        for i, tick in enumerate(named["tick"]):
            row = rows[int(tick)]
            for field in fields:
                column = next(k for k in row if k.split("[")[0] == field)
                want = float(row[column]) if row[column] != "" else math.nan
                got = named[field][i]
                if math.isnan(want):
                    self.assertTrue(math.isnan(got), "%s at tick %d: %r, the export has none" % (field, tick, got))
                else:
                    self.assertAlmostEqual(got, want, delta=1e-12 * max(1.0, abs(want)), msg="%s, tick %d" % (field, tick))
        return named

    def test_the_pvtol_state_is_the_truth_and_the_export_by_name_at_50_hz(self):
        run = self.run_dir("ec", "ec_tracking", "--inprocess", "--set", "duration_s=1")
        named = self.check_against_export(run, "PVTOL_STATE", ["x_m", "z_m", "theta1", "theta12", "theta1m",
                                                               "x_m_dot", "spring_deflection", "u_t", "tau", "x_ref",
                                                               "e_x", "e_z", "e_theta12", "e_p", "energy"])
        self.assertEqual(list(named["tick"]), list(range(0, 1001, 20)), "every 20 ticks at 50 Hz of a 1 kHz plant")
        meta = al.run_meta(run)
        self.assertEqual(named["run_id"][0], meta.header.run_id)

    def test_a_thrown_objects_flight_is_followed_between_the_published_states(self):
        # The release falls between two published states: the flight is known all the same.
        run = self.run_dir("throw", "rc_throw", "--inprocess", "--named-hz", "7")
        named = self.check_against_export(run, "PVTOL_STATE", ["x_o", "z_o", "x_e", "z_e"])
        self.assertGreater(abs(named["x_o"][-1] - named["x_e"][-1]), 0.3, "the object flew away from the end effector")

    def test_the_omni_state_is_named_too(self):
        run = self.run_dir("omni", "omni_pjd2", "--inprocess", "--set", "duration_s=1", "--named-hz", "25")
        named = self.check_against_export(run, "OMNI_STATE", ["x", "y", "z", "roll", "pitch", "yaw", "q21", "q52",
                                                              "f2", "u_v2", "thrust_ratio", "e_p", "e_att"])
        self.assertEqual(len(named["tick"]), 26)

    def test_the_third_vehicle_has_one_of_a_type_of_its_own(self):
        run = self.run_dir("pq", "pq_tracking", "--inprocess", "--named-hz", "10")  # its trajectory needs its 10 s
        self.check_against_export(run, "PQ_STATE", ["x", "z", "theta", "x_dot", "theta_dot", "u_t", "u_r", "x_ref",
                                                    "theta_ref", "e_x", "e_z", "e_p", "e_theta", "energy"])

    def test_off_when_asked_and_in_sweeps_the_same_across_processes(self):
        off = self.run_dir("off", "rc_tracking", "--inprocess", "--set", "duration_s=0.2", "--named-hz", "0")
        self.assertNotIn("PVTOL_STATE", {c for c, _, _ in al.read_log(off)})
        sweep = os.path.join(self.work, "sweep")
        aerocosim("sweep", "rc_tracking", "--seeds", "1", "--set", "duration_s=0.2", "--keep-logs", "--no-progress",
                  "--out", sweep)
        self.assertNotIn("PVTOL_STATE", {c for c, _, _ in al.read_log(os.path.join(sweep, "point-000", "run"))})
        a = self.run_dir("a", "rc_tracking", "--inprocess", "--set", "duration_s=0.3")
        b = self.run_dir("b", "rc_tracking", "--netns", "--set", "duration_s=0.3")
        self.assertIn("identical", aerocosim("diff", a, b))
        self.assertEqual(len(al.arrays(b, "PVTOL_STATE")["tick"]), 16)


if __name__ == "__main__":
    unittest.main()
