# Fault scenario (issue 11, docs/FAULTS.md): weak_joint on the blind trot.
# the LF knee at half torque.
# A short golden (golden/fault_weak_joint.mcap: the supervisor state, fault events and
# safety layer in full, the rest as digests) keeps the state trace bit for bit;
#   terrace run scenarios/faults/weak_joint.yaml --record out.mcap && terrace check out.mcap --requirements scenarios/requirements.yaml
name: fault_weak_joint
description: Trot at 0.5 m/s on flat ground; weak_joint from 1.5 s.
robot: ../robots/quadruped.urdf
duration: 3.5
seed: 322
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
  - {type: weak_joint, target: LF_KFE, start: 1.5, duration: 1.2, parameters: {gain: 0.5}}
criteria:
  - {type: no_trunk_contact}
