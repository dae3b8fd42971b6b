# Case RC hovering at P_M = (0, -1) m with the link hanging (theta12 = 0), under the paper's
# non-ideal conditions (Table IV deviations, noisy 30 Hz / 500 Hz sensors): the task of the
# Java controller example (examples/java, docs/messages.md), which holds it with a PID/PD
# cascade in place of the DFL law; the C++ controller holds it too.
name: rc_hover
seed: 7
duration_s: 10
rates:
  plant_hz: 1000
  controller_hz: 500
vehicle:
  type: pvtol_arm
  case: RC
  deviations:
    enabled: true        # Table IV: masses 2 %, inertias 10 %, d2 and dG 1 cm
  noise:
    enabled: true        # Table IV 3-sigma values
  sensor_rates:
    position_hz: 30
    attitude_hz: 500
    joint_hz: 500
  controller:
    type: rc_dfl
    x_m: {pole_radps: 5.0, integral: true}
    z_m: {pole_radps: 5.0, integral: true}
    theta12: {pole_radps: 10.0, integral: true}
  trajectory:
    start: [0.0, -1.0, 0.0]
