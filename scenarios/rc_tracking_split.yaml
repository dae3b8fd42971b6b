# rc_tracking with its controller in two processes (docs/controller_processes.md): the reference
# process (aerocosim-reference) publishes the trajectory's flat outputs and their first four
# derivatives at rates.reference_hz; the DFL law (aerocosim-controller) carries the newest one to
# the middle of its hold interval by Taylor's series. At the law's own rate, as here, it tracks as
# the single process does; `aerocosim sweep` over rates.reference_hz shows where that ends.
name: rc_tracking_split
seed: 7
duration_s: 10
rates:
  plant_hz: 1000
  controller_hz: 500
  reference_hz: 500
controller:
  processes: split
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
