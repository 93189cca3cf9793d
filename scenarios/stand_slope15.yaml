# Stand for 10 s on a 15 degree ramp, trunk parallel to the slope.
name: stand_slope15
description: Start in the nominal stance on a 15° ramp and hold 0.48 m for 10 s.
robot: robots/quadruped.urdf
duration: 10.0
seed: 2
terrain:
  friction: 0.8
  features:
    - {type: plane, height: -2.0}
    - {type: ramp, origin: [0, 0, 0], slope_deg: 15, direction_deg: 0, length: 6, width: 4}
initial:
  base_position: [0.0, 0.0, 0.50]
  base_rpy_deg: [0, -15, 0]
  posture: stand
commands:
  - {t: 0.0, base_height: 0.48}
controller:
  type: stand
  kp: 300
  kd: 8
  stand_up_duration: 0.5
limits:
  max_tilt_deg: 30
faults: []
# Pass/fail (docs/CAMPAIGNS.md); measured 2026-12-16: height error 1.7 cm, velocity 1.4 mm/s.
criteria:
  - {type: no_trunk_contact}
  - {type: max_base_height_error, limit: 0.03}
  - {type: max_velocity_error, limit: 0.02}
