# omni_pjd2 with its controller as a cascade of two processes (docs/controller_processes.md): the
# kinematic pose loop (92) in aerocosim-outer at rates.outer_hz publishes the twist the base should
# have and its derivatives (OMNI_TWIST_COMMAND); the dynamic loop (17), (108) in
# aerocosim-controller linearizes them at controller_hz. At equal rates, as here, it flies as the
# single process does; `aerocosim sweep` over rates.outer_hz shows how slow the outer loop may be.
#
# The omnidirectional MAV, design PJD2 (the omni MAV paper, Sec. V, Fig. 3): from an initial pose off
# the set-point and not an equilibrium (R = Rx(-60) Ry(-30) Rz(60) deg, p = (1, -1, -1) m,
# joints and servos at 0.1 rad, f(0) = 1.05 f_e), a position step to (0, 1, 0) m at identity
# attitude for 60 s, then a 60 deg rotation about y_w holding the position, until 130 s.
# True parameters +5 %, low-pass Gaussian actuator noise (27); DFL + backstepping with the
# integral term (108) and the gains of Sec. V.
name: omni_pjd2_cascade
seed: 7
duration_s: 130
integrator:
  method: erk4         # the omni dynamics are slow against 1 ms: within 2e-6 of erk8 at the end (docs/vehicles.md)
rates:
  plant_hz: 1000
  controller_hz: 500
  outer_hz: 500
controller:
  processes: split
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
    ki: 15               # the paper's 60 destabilizes the +5 % plant here (see docs/omni_mav.md)
  phases:
    - {t0_s: 0, p: [0, 1, 0], rpy_deg: [0, 0, 0]}
    - {t0_s: 60, p: [0, 1, 0], rpy_deg: [0, 60, 0]}
