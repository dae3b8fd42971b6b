# Robustness (Sec. VIII-B, Fig. 4 left): the EC controller on the generic EG plant, over a d1 grid.
#
# Robustness (Sec. VIII-B, Fig. 4 left): the EC controller, which assumes the joint at the
# PVTOL CoM, on the generic EG plant (k_e = 8 Nm/rad). Sweep d1 with
#   aerocosim sweep scenarios/ec_on_eg_tracking.yaml --vary "vehicle.params.d1[0]=-0.08,-0.04,0,0.04,0.08" \
#     --vary "vehicle.params.d1[1]=-0.08,-0.04,0,0.04,0.08" --out runs/ec_on_eg_grid
# It tracks a composite trajectory of its flat outputs
# (x_m, z_m, theta12) under the paper's non-ideal conditions (Sec. VIII-B): true parameters
# off by Table IV, noisy sensors at 30 Hz (position) and 500 Hz (attitude, joint).
name: ec_on_eg_tracking
seed: 7
duration_s: 10
rates:
  plant_hz: 1000
  controller_hz: 500
vehicle:
  type: pvtol_arm
  case: EG
  params:
    d1: [0.04, 0.04]     # the joint is 4 cm off the PVTOL CoM in x and z; the controller assumes 0
  deviations:
    enabled: true        # Table IV: masses 2 %, inertias 10 %, d2 and dG 1 cm, k_e 5 %
    stiffness_pct: 5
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
  trajectory:
    start: [0.0, -1.0, 0.0]
    moves:
      - {output: x_m, t0_s: 1.0, t1_s: 4.0, delta: 1.0}
      - {output: z_m, t0_s: 2.0, t1_s: 4.5, delta: -0.5}
      - {output: z_m, t0_s: 5.5, t1_s: 8.0, delta: 0.5}
      - {output: x_m, t0_s: 6.0, t1_s: 9.0, delta: -1.0}
    sines:
      - {output: theta12, t0_s: 1.0, t1_s: 8.0, amplitude: 0.4, frequency_hz: 0.3, fade_s: 1.0}
