# Omni MAV zero dynamics (the omni MAV paper, Sec. V, Fig. 4): base held still, pendula swing back from -30 deg.
#
# The zero dynamics of the omni MAV (the omni MAV paper, Sec. V, Fig. 4): the base held at the identity
# pose while the passive joints start at -30 deg with 0.1 rad/s each; nominal parameters, no
# noise. The controller holds the base (its output V_1 -> 0) while the pendula swing back: the
# joints must converge to their equilibrium (vertical pendula) with the base at rest.
# Holding the base against three pendula at -30 deg takes large internal forces (the yaw
# torque of their tilted thrusts is balanced by drag differences, k = 0.01 m): the thrusts
# reach far beyond the Sec. V ones, so the limits here are wide (the paper bounds nothing);
# with the default +-60 N the thrusts saturate and the vehicle tumbles.
name: omni_zero_dynamics
seed: 7
duration_s: 30
integrator:
  method: erk4         # the omni dynamics are slow against 1 ms: within 2e-6 of erk8 at the end (docs/vehicles.md)
rates:
  plant_hz: 1000
  controller_hz: 500
vehicle:
  type: omni_mav
  design: PJD2
  initial:
    p: [0, 0, 0]
    rpy_deg: [0, 0, 0]
    q_t_rad: -0.5235987755982988   # -30 deg
    q_t_dot_radps: 0.1
    thrust_scale: 1.0
  sensor_rates:
    position_hz: 500         # the whole state at the IMU rate, as the paper's full-state feedback
  limits: {thrust_min_n: -300, thrust_max_n: 300, servo_rate_max_radps: 2000}
  phases:
    - {t0_s: 0, p: [0, 0, 0], rpy_deg: [0, 0, 0]}
