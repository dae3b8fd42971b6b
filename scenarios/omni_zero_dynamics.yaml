# The zero dynamics of the omni MAV (paper 001, Sec. V, Fig. 4): the base held at the identity
# pose while the passive joints start at -30 deg with 0.1 rad/s each; nominal parameters, no
# noise, starting on the zero-dynamics manifold (V_1 = 0, Vdot_1 = 0). The joints must converge
# to their equilibrium (vertical pendula) while the base stays at rest.
name: omni_zero_dynamics
seed: 7
duration_s: 30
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
    on_zero_dynamics: true   # thrusts and servo angles that hold the base at rest (Theorem 1's zero dynamics)
  sensor_rates:
    position_hz: 500         # the zero dynamics are watched with the whole state at the IMU rate
  phases:
    - {t0_s: 0, p: [0, 0, 0], rpy_deg: [0, 0, 0]}
