# The planar quadrotor (a PVTOL without the arm) tracking rest-to-rest moves of its flat outputs
# (x, z): 1 m along x while climbing 0.5 m, a hover, and back, under the PVTOL paper's non-ideal
# conditions: true mass and inertia off the nominal ones by up to 2 % and 10 % (seeded), noisy
# sensors at 30 Hz (position) and 500 Hz (attitude) with Table IV's 3-sigma values.
name: pq_tracking
seed: 7
duration_s: 10
rates:
  plant_hz: 1000
  controller_hz: 500
vehicle:
  type: planar_quadrotor
  deviations:
    enabled: true        # mass 2 %, inertia 10 %
  noise:
    enabled: true
  sensor_rates:
    position_hz: 30
    attitude_hz: 500
  controller:
    x: {pole_radps: 5.0, integral: true}
    z: {pole_radps: 5.0, integral: true}
  trajectory:
    start: [0.0, -1.0]
    moves:
      - {output: x, t0_s: 1.0, t1_s: 4.0, delta: 1.0}
      - {output: z, t0_s: 1.5, t1_s: 4.5, delta: -0.5}   # z down: -0.5 climbs
      - {output: x, t0_s: 6.0, t1_s: 9.0, delta: -1.0}
      - {output: z, t0_s: 6.0, t1_s: 9.0, delta: 0.5}
