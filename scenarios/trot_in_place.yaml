# Trot in place with the blind MPC stack (estimator → NMPC → MRT + WBC).
name: trot_in_place
description: Trot (0.8 s cycle) in place for 10 s on flat ground.
robot: robots/quadruped.urdf
duration: 10.0
seed: 11
terrain:
  friction: 0.8
  features:
    - {type: plane, height: 0.0}
initial:
  base_position: [0.0, 0.0, 0.48]
  posture: stand
commands:
  - {t: 0.0, base_height: 0.48}
controller:
  type: mpc
  gait: trot
  gait_cycle: 0.8
  kp: 20
  kd: 1.5
  friction: 0.6
faults: []
# Pass/fail (docs/CAMPAIGNS.md); measured 2026-12-16 (20 s): velocity rms 0.027 m/s,
# yaw rate 0.012 rad/s, height 1.4 cm.
criteria:
  - {type: no_trunk_contact}
  - {type: max_velocity_rms_error, limit: 0.05}
  - {type: max_yaw_rate_error, limit: 0.05}
  - {type: max_base_height_error, limit: 0.03}
