# The zero dynamics of the omni MAV (paper 001, Sec. V, Fig. 4): the base held at the identity
# pose while the passive joints start at -30 deg with 0.1 rad/s each; nominal parameters, no
# noise. The joints must converge to their equilibrium (vertical pendula).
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
    q5_rad: 0
    thrust_scale: 1.0
  phases:
    - {t0_s: 0, p: [0, 0, 0], rpy_deg: [0, 0, 0]}
