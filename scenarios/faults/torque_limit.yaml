# Fault scenario (issue 11, docs/FAULTS.md): torque_limit on the blind trot.
# the drives limited to 45 N m: the safety layer cuts the feed-forward (/control/safety).
# A short golden (golden/fault_torque_limit.mcap: the supervisor state, fault events and
# safety layer in full, the rest as digests) keeps the state trace bit for bit;
#   terrace run scenarios/faults/torque_limit.yaml --record out.mcap && terrace check out.mcap --requirements scenarios/requirements.yaml
name: fault_torque_limit
description: Trot at 0.5 m/s on flat ground; torque_limit from 1.5 s.
robot: ../robots/quadruped.urdf
duration: 3.5
seed: 321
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
  - {type: torque_limit, target: all, start: 1.5, duration: 1.2, parameters: {limit: 45}}
criteria:
  - {type: no_trunk_contact}
