# Stand up from a crouch on flat ground and hold the nominal height for 10 s.
name: stand
description: Stand up from a crouch (2 s quintic blend) and hold 0.48 m for 10 s on flat ground.
robot: robots/quadruped.urdf
duration: 12.0
seed: 1
terrain:
  friction: 0.8
  features:
    - {type: plane, height: 0.0}
initial:
  base_position: [0.0, 0.0, 0.252]
  base_rpy_deg: [0, 0, 0]
  posture: crouch
commands:
  - {t: 0.0, base_height: 0.48}
controller:
  type: stand
  kp: 300
  kd: 8
  stand_up_duration: 2.0
faults: []
recording:
  ground_truth_rate_hz: 50   # the robot is still after 2 s; keeps the golden log under 2 MB
# Pass/fail (docs/CAMPAIGNS.md); measured 2026-12-16: height error 0.3 mm, velocity 0.3 mm/s.
criteria:
  - {type: no_trunk_contact}
  - {type: max_base_height_error, limit: 0.01}
  - {type: max_velocity_error, limit: 0.02}
