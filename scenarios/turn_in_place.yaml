# Trot in place with the blind MPC stack (estimator → NMPC → MRT + WBC).
name: turn_in_place
description: Trot while turning in place at 0.5 rad/s for 10 s.
robot: robots/quadruped.urdf
duration: 10.0
seed: 13
terrain:
  friction: 0.8
  features:
    - {type: plane, height: 0.0}
initial:
  base_position: [0.0, 0.0, 0.48]
  posture: stand
commands:
  - {t: 0.0, base_height: 0.48}
  - {t: 1.0, base_height: 0.48, yaw_rate: 0.5}
controller:
  type: mpc
  gait: trot
  gait_cycle: 0.8
  kp: 20
  kd: 1.5
  friction: 0.6
faults: []
# Pass/fail (docs/CAMPAIGNS.md); measured 2026-12-16 (20 s): velocity rms 0.041 m/s,
# yaw rate 0.015 rad/s (gait-averaged), height 1.5 cm.
criteria:
  - {type: no_trunk_contact}
  - {type: max_velocity_rms_error, limit: 0.08}
  - {type: max_yaw_rate_error, limit: 0.05}
  - {type: max_base_height_error, limit: 0.03}
