# Released 10 cm above the ground in the nominal stance; lands and settles.
name: drop_settle
description: Released with the feet 10 cm above flat ground; lands and settles at 0.48 m.
robot: robots/quadruped.urdf
duration: 4.0
seed: 3
terrain:
  friction: 0.8
  features:
    - {type: plane, height: 0.0}
initial:
  base_position: [0.0, 0.0, 0.58]
  posture: stand
commands:
  - {t: 0.0, base_height: 0.48}
controller:
  type: stand
  kp: 300
  kd: 8
  stand_up_duration: 0.5
faults: []
# Pass/fail (docs/CAMPAIGNS.md); measured 2026-12-16: height error 2.1 mm, velocity 1.6 mm/s.
criteria:
  - {type: no_trunk_contact}
  - {type: max_base_height_error, limit: 0.01}
  - {type: max_velocity_error, limit: 0.02}
