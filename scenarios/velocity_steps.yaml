# Velocity steps with the blind MPC stack (estimator → NMPC → MRT + WBC):
# stand, accelerate to 0.8 m/s, stop, all in 5 s so the golden log stays small.
name: velocity_steps
description: Trot with forward velocity steps 0 → 0.8 → 0 m/s.
robot: robots/quadruped.urdf
duration: 5.0
seed: 14
terrain:
  friction: 0.8
  features:
    - {type: plane, height: 0.0}
initial:
  base_position: [0.0, 0.0, 0.48]
  posture: stand
commands:
  - {t: 0.0, base_height: 0.48}
  - {t: 1.0, base_height: 0.48, vx: 0.8}
  - {t: 3.0, base_height: 0.48, vx: 0.0}
controller:
  type: mpc
  gait: trot
  gait_cycle: 0.8
  kp: 20
  kd: 1.5
  friction: 0.6
faults: []
