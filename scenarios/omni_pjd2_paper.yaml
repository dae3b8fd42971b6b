# Omni MAV, design PJD2, with the paper's own controller (the omni MAV paper, Sec. V, Fig. 3): K_I = 60
# and no disturbance observer, everything else as omni_pjd2.
#
# omni_pjd2 departs from Sec. V in two places: K_I = 15 instead of 60, and a disturbance observer the
# paper does not have (docs/omni_controller.md). This scenario keeps the paper's choices, so both
# can be run side by side. Here the vehicle is lost: at seed 7 the position error passes 0.5 m at
# 4.8 s (summary.json's verdict) and the vehicle flies off until the plant stops the run at 46 s
# (exit 1; `--set duration_s=10` ends before, exit 3). docs/omni_controller.md says why.
name: omni_pjd2_paper
seed: 7
duration_s: 130
integrator:
  method: erk4         # the omni dynamics are slow against 1 ms: within 2e-6 of erk8 at the end (docs/vehicles.md)
rates:
  plant_hz: 1000
  controller_hz: 500
vehicle:
  type: omni_mav
  design: PJD2
  deviations:
    enabled: true        # every Table II parameter +5 %
    pct: 5
  actuator_noise:
    enabled: true        # (27): l = 0.1, k = 45
    mu: per_step         # a fresh N(0, l^2) sample each 1 ms step (see docs/omni_controller.md)
  initial:
    p: [1, -1, -1]
    rpy_deg: [-60, -30, 60]
    q_t_rad: 0.1
    q5_rad: 0.1
    thrust_scale: 1.05
  sensor_rates:
    position_hz: 30
    attitude_hz: 500
    joints_hz: 500
  controller:
    kp: 0.1
    kd: 5.5576
    ka: 14.9433
    ki: 60               # Sec. V as printed
    disturbance_observer: false   # the paper's law has none
  phases:
    - {t0_s: 0, p: [0, 1, 0], rpy_deg: [0, 0, 0]}
    - {t0_s: 60, p: [0, 1, 0], rpy_deg: [0, 60, 0]}
