# Fault scenario (issue 11, docs/FAULTS.md): push on the blind trot.
# An 80 N side push for 0.3 s: pushed 0.2 s after the onset (the observer reads 69 N of it), recovered.
# A short golden (golden/fault_push.mcap: the supervisor state, fault events and
# safety layer in full, the rest as digests) keeps the state trace bit for bit;
#   terrace run scenarios/faults/push.yaml --record out.mcap && terrace check out.mcap --requirements scenarios/requirements.yaml
name: fault_push
description: Trot at 0.5 m/s on flat ground; push from 1.5 s.
robot: ../robots/quadruped.urdf
duration: 3.5
seed: 300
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
  - {type: push, start: 1.5, duration: 0.3, parameters: {force: [0, 80, 0]}}
criteria:
  - {type: no_trunk_contact}
