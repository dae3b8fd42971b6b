# Aerial throwing (the PVTOL paper, Sec. VIII-D, Fig. 9), Case EC: the optimal throw of
#   aerocosim plan throw --case EC --ke 8 --hold-altitude --out DIR   (DIR/trajectory.json is plans/ke_curve/ec_ke8.json)
# flown under Table IV conditions. The end effector holds the plan's object (0.1 kg) from the
# start and lets it go at t_L = 1 s; the plant flies it on to the ground z_g = 0 (NED: 1 m below
# the hovering height) and the landing is an event; `aerocosim analyze` gives throw_distance_m
# (past the end effector at the release, the paper's d_f) next to the planned one.
name: ec_throw
seed: 7
duration_s: 3
rates:
  plant_hz: 1000
  controller_hz: 500
vehicle:
  type: pvtol_arm
  case: EC
  params:
    ke: 8.0              # the plan's spring (Table III range 3..30)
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
    theta12: {pole_radps: 10.0, integral: true}
  throw:
    enabled: true
    plan: plans/ke_curve/ec_ke8.json
    controller_knows_mass: true
