# Fault scenario (issue 11, docs/FAULTS.md): estimator_drift on the blind trot.
# the IMU heading drifts 5°/s: the estimate turns, the robot walks on.
# A short golden (golden/fault_estimator_drift.mcap: the supervisor state, fault events and
# safety layer in full, the rest as digests) keeps the state trace bit for bit;
#   terrace run scenarios/faults/estimator_drift.yaml --record out.mcap && terrace check out.mcap --requirements scenarios/requirements.yaml
name: fault_estimator_drift
description: Trot at 0.5 m/s on flat ground; estimator_drift from 1.5 s.
robot: ../robots/quadruped.urdf
duration: 3.5
seed: 315
terrain:
  friction: 0.8
  features:
    - {type: plane, height: 0.0}
initial:
  base_position: [0.0, 0.0, 0.48]
  posture: stand
commands:
  - {t: 0.0, base_height: 0.48}
  - {t: 0.5, base_height: 0.48, vx: 0.5}
controller:
  type: mpc
  gait: trot
  gait_cycle: 0.8
  kp: 20
  kd: 1.5
  friction: 0.6
faults:
  - {type: estimator_drift, start: 1.5, duration: 1.2, parameters: {yaw_rate_deg_s: 5}}
criteria:
  - {type: no_trunk_contact}
