# Case RC (rigid joint at the PVTOL CoM) under ideal conditions: the nominal model known to the controller, no noise.
# Sensors at the plant rate. The linearization is exact: errors come only from sampling and delay.
name: rc_nominal
seed: 7
duration_s: 10
rates:
  plant_hz: 1000
  controller_hz: 500
vehicle:
  type: pvtol_arm
  case: RC
  deviations:
    enabled: false
  noise:
    enabled: false
  sensor_rates:
    position_hz: 1000
    attitude_hz: 1000
    joint_hz: 1000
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
