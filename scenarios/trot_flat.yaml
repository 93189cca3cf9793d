# Trot in place with the blind MPC stack (estimator → NMPC → MRT + WBC).
name: trot_flat
description: Trot forward at 0.5 m/s for 20 s on flat ground.
robot: robots/quadruped.urdf
duration: 20.0
seed: 12
terrain:
  friction: 0.8
  features:
    - {type: plane, height: 0.0}
initial:
  base_position: [0.0, 0.0, 0.48]
  posture: stand
commands:
  - {t: 0.0, base_height: 0.48}
  - {t: 1.0, base_height: 0.48, vx: 0.5}
controller:
  type: mpc
  gait: trot
  gait_cycle: 0.8
  kp: 20
  kd: 1.5
  friction: 0.6
faults: []
# Pass/fail (docs/CAMPAIGNS.md): the blind-locomotion targets (velocity rms < 0.1 m/s);
# measured 2026-12-16 (20 s): x = 6 m at 14.2 s, velocity rms 0.070 m/s, height 2.5 cm, yaw rate 0.009 rad/s.
criteria:
  - {type: goal, x_min: 6.0, max_time: 18.0}
  - {type: no_trunk_contact}
  - {type: max_velocity_rms_error, limit: 0.1}
  - {type: max_yaw_rate_error, limit: 0.05}
  - {type: max_base_height_error, limit: 0.05}
