# Aerial grasping (the PVTOL paper, Sec. VIII-C, Figs. 6-7), Case RC: a 0.5 kg object taken at t_g = 2.67 s.
#
# The composite trajectory and non-ideal conditions of the tracking runs (Table IV). At t_g the
# arm's reference swings through theta12 = 0 at its fastest (-0.75 rad/s) while the joint moves
# at 0.91 m/s in +x (the paper says the arm is at its maximum orientation at t_g: here it is
# not), and the end effector takes a resting object:
# the plant switches to the link carrying it and applies the impact force for 10 ms (events
# grasp, impact_end). The controller knows the mass from t_g on; the unknown-mass run is
#   aerocosim run rc_grasp --set vehicle.grasp.controller_knows_mass=false
name: rc_grasp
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
    moves:
      - {output: x_m, t0_s: 1.0, t1_s: 4.0, delta: 1.0}
      - {output: z_m, t0_s: 2.0, t1_s: 4.5, delta: -0.5}
      - {output: z_m, t0_s: 5.5, t1_s: 8.0, delta: 0.5}
      - {output: x_m, t0_s: 6.0, t1_s: 9.0, delta: -1.0}
    sines:
      - {output: theta12, t0_s: 1.0, t1_s: 8.0, amplitude: 0.4, frequency_hz: 0.3, fade_s: 1.0}
  grasp:
    enabled: true
    t_g_s: 2.67
    object_mass_kg: 0.5
    impact_time_s: 0.01
    controller_knows_mass: true
