# High-speed arm swing (Table VI, Sec. VIII-D), elastic joint: hovering, the link swings 0.03 rad at 3 Hz.
#
# High-speed arm swinging (Table VI, third column; Sec. VIII-D): hovering, the link swings by
# 0.03 rad at 3.0 Hz, below the joint's natural frequency sqrt(k_e (1/J_link + 1/J_m)) / 2 pi = 3.6 Hz
# for k_e = 8 Nm/rad. The spring stores and returns the energy, so the link outruns its motor.
# Compare with scenarios/rc_swing.yaml: the same reference and motor-torque limit, rigid joint.
# The largest swing each arm makes within the actuator limits of Table III:
#   aerocosim sweep scenarios/ec_swing.yaml --vary "vehicle.trajectory.sines[0].amplitude=0.01,0.02,0.03,0.04" --out runs/swing
# (a point is within the limits when its summary shows no saturation).
name: ec_swing
seed: 7
duration_s: 5
rates:
  plant_hz: 1000
  controller_hz: 500
vehicle:
  type: pvtol_arm
  case: EC
  sensor_rates:
    position_hz: 1000
    attitude_hz: 1000
    joint_hz: 1000
  controller:
    x_m: {pole_radps: 5.0, integral: true}
    z_m: {pole_radps: 5.0, integral: true}
    theta12: {pole_radps: 10.0, integral: true}
  trajectory:
    start: [0.0, -1.0, 0.0]
    sines:
      - {output: theta12, t0_s: 0.5, t1_s: 4.5, amplitude: 0.03, frequency_hz: 3.0, fade_s: 1.0}
