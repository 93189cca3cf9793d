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
