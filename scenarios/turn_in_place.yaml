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
