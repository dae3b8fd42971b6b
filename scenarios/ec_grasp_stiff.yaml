# Aerial grasping (the PVTOL paper, Sec. VIII-C, Fig. 7), Case EC with the stiff spring k_e = 30 Nm/rad:
# the rc_grasp run (a 0.5 kg object taken at t_g = 2.67 s, Table IV conditions) with the elastic
# joint; the controller knows the mass from t_g on. ec_grasp_soft and ec_grasp_stiff differ only in
# k_e. The theta12 channel's poles are at 4 rad/s, not the tracking runs' 10: from 5 rad/s on, the
# soft spring's law asks for motor torques far beyond +-5 Nm after the grasp (and the PVTOL's u_r
# beyond +-3 Nm) and loses the vehicle 0.2 s later, while the stiff spring keeps it. 4 rad/s is the
# fastest pole at which both springs keep it, and there the stiff spring tracks worse than the soft
# one (why, by runs: docs/reproduction.md). With the mass unknown
#   aerocosim run ec_grasp_stiff --set vehicle.grasp.controller_knows_mass=false
# the run diverges for both springs (the law's link inertia about the joint is 6x too small).
name: ec_grasp_stiff
seed: 7
duration_s: 10
rates:
  plant_hz: 1000
  controller_hz: 500
vehicle:
  type: pvtol_arm
  case: EC
  params:
    ke: 30.0             # the stiff spring of Fig. 7 (Table III range 3..30)
  deviations:
    enabled: true        # Table IV: masses 2 %, inertias 10 %, d2 and dG 1 cm
  noise:
    enabled: true        # Table IV 3-sigma values
  sensor_rates:
    position_hz: 30
    attitude_hz: 500
    joint_hz: 500
  controller:
    type: ec_dfl
    x_m: {pole_radps: 5.0, integral: true}
    z_m: {pole_radps: 5.0, integral: true}
    theta12: {pole_radps: 4.0, integral: true}   # the soft spring is lost after the grasp from 5 rad/s on (see above)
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
