# Trot in place with the blind MPC stack (estimator → NMPC → MRT + WBC).
name: push_recovery
description: A 100 N lateral push for 0.2 s while trotting in place.
robot: robots/quadruped.urdf
duration: 10.0
seed: 15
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
faults:
  - {type: push, target: base, start: 3.0, duration: 0.2, parameters: {force: [0, 100, 0]}}
# Pass/fail (docs/CAMPAIGNS.md): back within 0.05 m/s of the command 2 s after the push
# (gait-averaged); measured 2026-12-16: 0.022 m/s.
criteria:
  - {type: no_trunk_contact}
  - {type: max_velocity_error, name: recovered, from: 5.2, limit: 0.05}
