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
# Pass/fail (docs/CAMPAIGNS.md); 1 s to settle after each step (the run is 5 s); measured
# 2026-12-16: velocity rms 0.071 m/s, gait-averaged 0.022 m/s, height 1.8 cm.
criteria:
  - {type: no_trunk_contact}
  - {type: max_velocity_rms_error, settle: 1.0, limit: 0.12}
  - {type: max_velocity_error, settle: 1.0, limit: 0.06}
  - {type: max_base_height_error, settle: 1.0, limit: 0.04}
